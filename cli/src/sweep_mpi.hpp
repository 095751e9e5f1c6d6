#pragma once
// The optional MPI layer of `plinth sweep` (CMake option PLINTH_MPI): ranks split the grid
// points, rank 0 gathers the rows and writes every output. Without MPI (or outside mpirun)
// this is a single rank and every call is a no-op copy.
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
  // Rank 0 receives every rank's text, in rank order; other ranks get an empty list.
  std::vector<std::string> gather(const std::string& mine) const;
  // Rank 0's text on every rank.
  std::string broadcast(const std::string& from_root) const;
  // Ends every rank (a failure on one rank must not leave the others waiting in a gather).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool owner_ = false;
};

}  // namespace plinth::cli
