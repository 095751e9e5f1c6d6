#pragma once
// How the processes of one run talk: every rank sends its finished rows to rank 0, which
// writes them. One process is a transport of one rank (LocalTransport); the MPI one lives
// with the command line (cli/src/sweep_mpi.*, CMake option PLINTH_MPI), so that this library
// stays free of MPI.

#include <optional>
#include <string>

namespace plinth {

class RankTransport {
 public:
  virtual ~RankTransport() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Rank 0's text on every rank.
  virtual std::string broadcast(const std::string& from_root) const = 0;
  // A text message to rank 0; `tag` says what the text is (rows, or "finished"). Only the
  // thread that set up the transport calls these.
  virtual void send_to_root(int tag, const std::string& text) const = 0;
  struct Message {
    int source = 0, tag = 0;
    std::string text;
  };
  // A pending message from any rank, without blocking; nullopt when there is none.
  virtual std::optional<Message> try_receive() const = 0;
  // Ends every rank (a failure on one rank must not leave the others waiting).
  [[noreturn]] virtual void abort(int code) const = 0;
};

// One process: rank 0 of 1; nothing is ever sent or received.
class LocalTransport final : public RankTransport {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::string broadcast(const std::string& from_root) const override { return from_root; }
  void send_to_root(int, const std::string&) const override {}
  std::optional<Message> try_receive() const override { return std::nullopt; }
  [[noreturn]] void abort(int code) const override;
};

}  // namespace plinth
