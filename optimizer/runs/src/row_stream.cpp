#include "plinth/runs/row_stream.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "plinth/runs/parallel.hpp"
#include "plinth/runs/row_writer.hpp"

namespace plinth {
namespace {

// Tags of the messages to rank 0: finished rows ("line\n..."), and "this rank is done".
constexpr int kRowsTag = 1, kFinishedTag = 2;

}  // namespace

RowStreamSummary stream_rows(const RowStream& s, const RankTransport& transport) {
  const int rank = transport.rank(), ranks = transport.size();
  const std::size_t tasks = s.task_rows.size();
  std::mutex mutex;  // guards queued, finished, failure and the progress bar
  std::condition_variable wake;
  std::vector<std::size_t> queued;
  bool finished = false;
  std::exception_ptr failure;
  std::atomic<bool> cancel{false};
  std::jthread compute([&] {
    try {
      parallel_for(tasks, ParallelOptions{s.threads}, [&](std::size_t t) {
        if (cancel.load(std::memory_order_relaxed)) return;
        s.compute(t);
        std::lock_guard lock(mutex);
        queued.push_back(t);
        if (s.progress) s.progress->tick();
      });
    } catch (...) {
      std::lock_guard lock(mutex);
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    finished = true;
    wake.notify_all();
  });
  struct Canceller {  // an exception below must not wait for the whole computation
    std::atomic<bool>& flag;
    ~Canceller() { flag = true; }
  } canceller{cancel};

  std::string batch;  // other ranks: the rows to send
  OrderedRowWriter writer(s.task_rows, s.rows_before, [&](std::size_t t) {
    if (rank == 0) {
      s.write(s.row(t));
    } else {
      batch += s.row(t);
      batch += '\n';
    }
  });
  std::vector<std::size_t> ids;
  int ranks_finished = 1;  // rank 0 counts itself once its own rows are done
  std::size_t received = 0;
  for (bool done = false; !done;) {
    bool local_finished = false;
    {
      std::unique_lock lock(mutex);
      // Rank 0 of several polls the others' messages more often than it flushes.
      wake.wait_for(lock, ranks > 1 && rank == 0 ? s.flush_interval / 5 : s.flush_interval, [&] { return finished; });
      local_finished = finished;
      ids.swap(queued);
      if (failure) std::rethrow_exception(failure);
    }
    batch.clear();
    writer.write_batch(ids);
    ids.clear();
    if (rank == 0) {
      s.flush();
      bool got = false;
      while (ranks > 1) {
        auto message = transport.try_receive();
        if (!message) break;
        if (message->tag == kFinishedTag) {
          ++ranks_finished;
          continue;
        }
        const std::string& text = message->text;  // "line\n" per row
        for (std::size_t i = 0, nl = 0; i < text.size(); i = nl + 1) {
          nl = std::min(text.find('\n', i), text.size());
          const std::string line = text.substr(i, nl - i);
          writer.note_written(s.receive(line));
          s.write(line);
          got = true;
          ++received;
          std::lock_guard lock(mutex);
          if (s.progress) s.progress->tick();
        }
      }
      if (got) s.flush();
      done = local_finished && ranks_finished == ranks;
    } else {
      if (!batch.empty()) transport.send_to_root(kRowsTag, batch);
      if (local_finished) transport.send_to_root(kFinishedTag, "");
      done = local_finished;
    }
  }
  compute.join();
  return {tasks, received, writer.in_order()};
}

}  // namespace plinth
