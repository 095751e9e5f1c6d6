#pragma once
// The MPI rank transport of `plinth sweep` and `plinth fragility` (CMake option PLINTH_MPI):
// ranks split the rows, every rank sends its finished rows to rank 0 as it goes (point to
// point messages, polled by rank 0's main thread), and rank 0 streams them to the CSV and
// writes every output. Without MPI (or outside mpirun) this is a single rank and the calls are
// no-ops.
#include <optional>
#include <string>

#include "plinth/runs/transport.hpp"

namespace plinth::cli {

class MpiContext final : public RankTransport {
 public:
  MpiContext();  // MPI_Init_thread when built with MPI and not yet initialised
  ~MpiContext() override;  // MPI_Finalize when this object initialised MPI
  MpiContext(const MpiContext&) = delete;
  MpiContext& operator=(const MpiContext&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string broadcast(const std::string& from_root) const override;
  // Only the thread that initialised MPI calls these (MPI_THREAD_FUNNELED).
  void send_to_root(int tag, const std::string& text) const override;
  std::optional<Message> try_receive() const override;
  [[noreturn]] void abort(int code) const override;

 private:
  int rank_ = 0, size_ = 1;
  bool owner_ = false;
};

}  // namespace plinth::cli
