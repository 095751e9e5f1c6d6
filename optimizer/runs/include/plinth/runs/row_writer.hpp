#pragma once
// The ordered row writer: finished rows go out in task order as far as they are complete, so
// that a run without resume or other ranks writes a file that needs no sorting rewrite at the
// end; a row that has waited a whole batch for an earlier one is written anyway (the file is
// then sorted at the end, in_order() says so), so nothing finished waits more than about two
// batches. Rows are opaque: the writer sees task numbers and row ids only.

#include <cstddef>
#include <functional>
#include <vector>

namespace plinth {

class OrderedRowWriter {
 public:
  // task_rows[t]: the row id of task t, increasing with t. rows_before: one past the largest
  // row id already in the output (rows kept on resume; 0 for none). write(t) puts task t's row
  // into the output.
  OrderedRowWriter(std::vector<std::size_t> task_rows, std::size_t rows_before,
                   std::function<void(std::size_t task)> write);

  // One batch: the tasks finished since the previous batch, in any order.
  void write_batch(const std::vector<std::size_t>& finished);
  // A row that reached the output another way (another rank's), in the order written.
  void note_written(std::size_t row);
  // Whether the output holds its rows in increasing row order.
  bool in_order() const { return in_order_; }

 private:
  void write_task(std::size_t t);

  std::vector<std::size_t> task_rows_;
  std::function<void(std::size_t)> write_;
  std::vector<char> done_, written_;
  std::size_t next_task_ = 0;  // the first task not yet done: all before it are written
  std::vector<std::size_t> held_, still_held_;
  std::size_t next_in_order_ = 0;
  bool in_order_ = true;
};

}  // namespace plinth
