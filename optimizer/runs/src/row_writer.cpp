#include "plinth/runs/row_writer.hpp"

#include <utility>

namespace plinth {

OrderedRowWriter::OrderedRowWriter(std::vector<std::size_t> task_rows, std::size_t rows_before,
                                   std::function<void(std::size_t)> write)
    : task_rows_(std::move(task_rows)),
      write_(std::move(write)),
      done_(task_rows_.size(), 0),
      written_(task_rows_.size(), 0),
      next_in_order_(rows_before) {}

void OrderedRowWriter::note_written(std::size_t row) {
  in_order_ = in_order_ && row >= next_in_order_;
  next_in_order_ = row + 1;
}

void OrderedRowWriter::write_task(std::size_t t) {
  write_(t);
  note_written(task_rows_[t]);
  written_[t] = 1;
}

void OrderedRowWriter::write_batch(const std::vector<std::size_t>& finished) {
  for (std::size_t t : finished) done_[t] = 1;
  for (; next_task_ < task_rows_.size() && done_[next_task_]; ++next_task_) {
    if (!written_[next_task_]) write_task(next_task_);
  }
  // Held over from the previous batch: they have waited long enough.
  for (std::size_t t : held_) {
    if (!written_[t]) write_task(t);
  }
  still_held_.clear();
  for (std::size_t t : finished) {
    if (!written_[t]) still_held_.push_back(t);
  }
  held_.swap(still_held_);
}

}  // namespace plinth
