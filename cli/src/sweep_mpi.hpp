#pragma once
// The optional MPI layer of `plinth sweep` and `plinth fragility` (CMake option PLINTH_MPI):
// ranks split the rows, every rank sends its finished rows to rank 0 as it goes (point to
// point messages, polled by rank 0's main thread), and rank 0 streams them to the CSV and
// writes every output. Without MPI (or outside mpirun) this is a single rank and the calls are
// no-ops.
#include <optional>
#include <string>
#include <vector>

namespace plinth::cli {

class MpiContext {
 public:
  MpiContext();  // MPI_Init_thread when built with MPI and not yet initialised
  ~MpiContext();  // MPI_Finalize when this object initialised MPI
  MpiContext(const MpiContext&) = delete;
  MpiContext& operator=(const MpiContext&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // Rank 0's text on every rank.
  std::string broadcast(const std::string& from_root) const;

  // Point-to-point text messages to rank 0 (only the thread that initialised MPI calls these:
  // MPI_THREAD_FUNNELED). `tag` says what the text is (sweep_run.cpp: rows, or "finished").
  void send_to_root(int tag, const std::string& text) const;
  struct Message {
    int source = 0, tag = 0;
    std::string text;
  };
  // A pending message from any rank, without blocking; nullopt when there is none.
  std::optional<Message> try_receive() const;

  // Ends every rank (a failure on one rank must not leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool owner_ = false;
};

}  // namespace plinth::cli
