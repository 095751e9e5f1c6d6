#include "provenance.hpp"

#include <charconv>
#include <cstdlib>
#include <ctime>
#include <string_view>

namespace plinth::cli {
namespace {

std::time_t run_time() {
  if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH")) {
    long long s = 0;
    const std::string_view text(epoch);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
    if (ec == std::errc{} && end == text.data() + text.size() && s >= 0) return static_cast<std::time_t>(s);
  }
  return std::time(nullptr);
}

}  // namespace

nlohmann::ordered_json provenance() {
  const std::time_t t = run_time();
  std::tm utc{};
  gmtime_r(&t, &utc);
  char day[16];
  std::strftime(day, sizeof day, "%Y-%m-%d", &utc);
  return {{"plinth_version", PLINTH_VERSION}, {"plinth_commit", PLINTH_COMMIT}, {"date", day}};
}

nlohmann::ordered_json with_provenance(nlohmann::ordered_json result) {
  const nlohmann::ordered_json p = provenance();
  for (const auto& [key, value] : p.items()) result[key] = value;
  return result;
}

}  // namespace plinth::cli
