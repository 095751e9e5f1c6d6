#include "sweep_mpi.hpp"

#include <cstdlib>

#ifdef PLINTH_HAVE_MPI
#include <mpi.h>
#endif

namespace plinth::cli {

#ifdef PLINTH_HAVE_MPI

MpiContext::MpiContext() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    int provided = 0;
    // Only the main thread calls MPI; the worker threads only simulate.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    owner_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiContext::~MpiContext() {
  if (owner_) MPI_Finalize();
}

std::vector<std::string> MpiContext::gather(const std::string& mine) const {
  if (size_ == 1) return {mine};
  int len = static_cast<int>(mine.size());
  std::vector<int> lens(rank_ == 0 ? size_ : 0), offsets;
  MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::string all;
  if (rank_ == 0) {
    long total = 0;
    for (int l : lens) {
      offsets.push_back(static_cast<int>(total));
      total += l;
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  if (rank_ == 0) {
    for (int r = 0; r < size_; ++r) out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lens[r])));
  }
  return out;
}

std::string MpiContext::broadcast(const std::string& from_root) const {
  if (size_ == 1) return from_root;
  long len = rank_ == 0 ? static_cast<long>(from_root.size()) : 0;
  MPI_Bcast(&len, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  std::string out = rank_ == 0 ? from_root : std::string(static_cast<std::size_t>(len), '\0');
  MPI_Bcast(out.data(), static_cast<int>(len), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

void MpiContext::abort(int code) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else

MpiContext::MpiContext() = default;
MpiContext::~MpiContext() = default;
std::vector<std::string> MpiContext::gather(const std::string& mine) const { return {mine}; }
std::string MpiContext::broadcast(const std::string& from_root) const { return from_root; }
void MpiContext::abort(int code) const { std::exit(code); }

#endif

}  // namespace plinth::cli
