#include "sweep_mpi.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>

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

std::string MpiContext::broadcast(const std::string& from_root) const {
  if (size_ == 1) return from_root;
  long len = rank_ == 0 ? static_cast<long>(from_root.size()) : 0;
  MPI_Bcast(&len, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  std::string out = rank_ == 0 ? from_root : std::string(static_cast<std::size_t>(len), '\0');
  MPI_Bcast(out.data(), static_cast<int>(len), MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

void MpiContext::send_to_root(int tag, const std::string& text) const {
  if (text.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::runtime_error("MPI message of " + std::to_string(text.size()) + " bytes is too long");
  }
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
}

std::optional<RankTransport::Message> MpiContext::try_receive() const {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag) return std::nullopt;
  int len = 0;
  MPI_Get_count(&status, MPI_CHAR, &len);
  Message m;
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  m.text.resize(static_cast<std::size_t>(len));
  MPI_Recv(m.text.data(), len, MPI_CHAR, m.source, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
}

void MpiContext::abort(int code) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else

MpiContext::MpiContext() = default;
MpiContext::~MpiContext() = default;
std::string MpiContext::broadcast(const std::string& from_root) const { return from_root; }
void MpiContext::send_to_root(int, const std::string&) const {}
std::optional<RankTransport::Message> MpiContext::try_receive() const { return std::nullopt; }
void MpiContext::abort(int code) const { std::exit(code); }

#endif

}  // namespace plinth::cli
