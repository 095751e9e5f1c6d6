// libFuzzer target: the readers of streamed sweep/fragility CSVs (scripts/fuzz.sh), i.e. what
// --resume keeps (resumed_rows) and what `plinth merge` joins (merge_sweep_csv, then
// sweep_json), and the sidecar reader (identity_from_meta_json). An input holding "\n}\n" is a
// sidecar (up to and with that "}") followed by its header-first CSV, as plinth writes them; any
// other input is a CSV in the earlier one-file layout (identity line first). The contract: the
// input is either accepted or refused with SpecError (exit 2); any other exception, a crash, a
// sanitizer report or a hang is a finding. A kept row must be one of the input's lines, and a
// merged CSV must read back as JSON.
#include <cstddef>
#include <cstdint>
#include <string>

#include "plinth/spec/spec.hpp"
#include "plinth/spec/sweep_run.hpp"

namespace {

// A 3-point x 2-motion sweep with one parameter column, as sweep_job lays it out.
plinth::cli::RowJob small_job() {
  plinth::cli::RowJob job;
  job.kind = "sweep";
  job.hash = "0123456789abcdef";
  job.points = 3;
  job.row_offset = {0, 2, 4, 6};
  // One output with a unit: the corpus's old-layout seed names it without ("max_abs_slide"),
  // which resume and merge accept (sweep_units.hpp).
  job.header = "point,surface.mu_s,motion_index,motion,first_mode,max_theta_over_alpha,overturned,max_abs_slide_m,message";
  job.parameter_columns = 1;
  return job;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  static const plinth::cli::RowJob job = small_job();
  std::string text = input;
  std::size_t shift = 0;
  if (const std::size_t end = input.find("\n}\n"); end != std::string::npos) {
    try {
      text = plinth::cli::identity_from_meta_json(input.substr(0, end + 2), "fuzz.csv.meta.json") + "\n" +
             input.substr(end + 3);
      shift = 1;
    } catch (const plinth::SpecError&) {
      return 0;  // the documented refusal of a sidecar plinth cannot have written
    }
  }
  for (const plinth::Shard shard : {plinth::Shard{}, plinth::Shard{1, 2}}) {
    try {
      for (const std::string& row : plinth::cli::resumed_rows(text, "fuzz.csv", job, shard, shift)) {
        if (!row.empty() && text.find(row) == std::string::npos) __builtin_trap();  // a row it made up
      }
    } catch (const plinth::SpecError&) {
      // The documented refusal.
    }
  }
  try {
    const std::string merged = plinth::cli::merge_sweep_csv({{"a.csv", text}}, {shift});
    (void)plinth::cli::sweep_json(merged);  // a merged CSV must read back
  } catch (const plinth::SpecError&) {
  }
  return 0;
}
