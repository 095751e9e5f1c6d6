// plinth::runs: the ordered row writer, the task assignment of shards and ranks, and the row
// stream over threads and a rank transport. Rows here are opaque strings; no physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "plinth/runs/row_stream.hpp"
#include "plinth/runs/row_writer.hpp"
#include "plinth/runs/shard.hpp"

namespace plinth {
namespace {

TEST(OrderedRowWriter, CompleteBatchesGoOutInTaskOrder) {
  std::vector<std::size_t> out;
  OrderedRowWriter w({0, 1, 2, 3, 4}, 0, [&](std::size_t t) { out.push_back(t); });
  w.write_batch({1, 0});  // both complete from the start: written in task order
  w.write_batch({3, 2, 4});
  EXPECT_EQ(out, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(w.in_order());
}

TEST(OrderedRowWriter, ARowWaitsOneBatchForAnEarlierOneThenGoesOut) {
  std::vector<std::size_t> out;
  OrderedRowWriter w({10, 11, 12, 13}, 0, [&](std::size_t t) { out.push_back(t); });
  w.write_batch({2});  // task 0 not done: 2 is held
  EXPECT_TRUE(out.empty());
  w.write_batch({3});  // 2 has waited a whole batch: out, out of order; 3 now held
  EXPECT_EQ(out, (std::vector<std::size_t>{2}));
  w.write_batch({0, 1});  // 0 and 1 complete the head; 3 held long enough
  EXPECT_EQ(out, (std::vector<std::size_t>{2, 0, 1, 3}));
  EXPECT_FALSE(w.in_order());  // the file must be sorted at the end
}

TEST(OrderedRowWriter, RowsAfterTheKeptOnesAreInOrderAndBeforeThemNot) {
  OrderedRowWriter after({5, 6}, 5, [](std::size_t) {});
  after.write_batch({0, 1});
  EXPECT_TRUE(after.in_order());
  OrderedRowWriter before({2, 6}, 5, [](std::size_t) {});  // a resumed file already holds row 4
  before.write_batch({0, 1});
  EXPECT_FALSE(before.in_order());
  OrderedRowWriter received({0, 1}, 0, [](std::size_t) {});
  received.note_written(7);  // another rank's row came first
  received.write_batch({0, 1});
  EXPECT_FALSE(received.in_order());
}

// Points 0..5 with 1..3 rows each.
RowGrid small_grid(bool split_by_motion) { return {{0, 1, 3, 6, 7, 9, 12}, split_by_motion}; }

TEST(AssignTasks, ShardsAndRanksCoverEveryMissingRowExactlyOnce) {
  for (bool by_motion : {false, true}) {
    const RowGrid grid = small_grid(by_motion);
    std::vector<char> done(grid.rows(), 0);
    done[2] = done[7] = 1;  // kept on resume
    for (int shards : {1, 2, 3}) {
      for (int ranks : {1, 2, 4}) {
        std::vector<int> owners(grid.rows(), 0);
        std::size_t missing = 0;
        for (int i = 0; i < shards; ++i) {
          for (int r = 0; r < ranks; ++r) {
            const TaskAssignment a = assign_tasks(grid, Shard{i, shards}, done, r, ranks);
            if (r == 0) missing += a.missing;
            for (const auto& [p, k] : a.tasks) {
              ++owners[grid.row_id(p, k)];
              EXPECT_TRUE(in_shard(grid.unit_of(p, k), Shard{i, shards}));
            }
            EXPECT_TRUE(std::is_sorted(a.tasks.begin(), a.tasks.end()));
          }
        }
        for (std::size_t id = 0; id < grid.rows(); ++id) EXPECT_EQ(owners[id], done[id] ? 0 : 1) << id;
        EXPECT_EQ(missing, grid.rows() - 2);
      }
    }
  }
}

TEST(AssignTasks, RanksNestInsideShards) {
  // Shard 1/2 on 2 ranks splits its units as shards 1/4 and 3/4 do.
  const RowGrid grid = small_grid(false);
  const std::vector<char> none(grid.rows(), 0);
  EXPECT_EQ(assign_tasks(grid, Shard{1, 2}, none, 0, 2).tasks, assign_tasks(grid, Shard{1, 4}, none, 0, 1).tasks);
  EXPECT_EQ(assign_tasks(grid, Shard{1, 2}, none, 1, 2).tasks, assign_tasks(grid, Shard{3, 4}, none, 0, 1).tasks);
}

// Rank 0 of two, the other rank's messages given up front.
class ScriptedTransport final : public RankTransport {
 public:
  explicit ScriptedTransport(std::deque<Message> inbox) : inbox_(std::move(inbox)) {}
  int rank() const override { return 0; }
  int size() const override { return 2; }
  std::string broadcast(const std::string& s) const override { return s; }
  void send_to_root(int, const std::string&) const override { ADD_FAILURE() << "rank 0 sends nothing"; }
  std::optional<Message> try_receive() const override {
    if (inbox_.empty()) return std::nullopt;
    Message m = inbox_.front();
    inbox_.pop_front();
    return m;
  }
  [[noreturn]] void abort(int) const override { std::abort(); }

 private:
  mutable std::deque<Message> inbox_;
};


TEST(RowStream, EveryRowIsWrittenOnceAndInOrderOnOneThread) {
  for (int threads : {1, 3}) {
    const std::size_t n = 200;
    std::vector<std::string> rows(n);
    std::vector<std::string> out;
    int flushes = 0;
    RowStream s;
    for (std::size_t t = 0; t < n; ++t) s.task_rows.push_back(t);
    s.threads = threads;
    s.compute = [&](std::size_t t) { rows[t] = "row " + std::to_string(t * t); };
    s.row = [&](std::size_t t) -> const std::string& { return rows[t]; };
    s.write = [&](const std::string& r) { out.push_back(r); };
    s.flush = [&] { ++flushes; };
    s.receive = [](const std::string&) -> std::size_t { throw std::logic_error("one rank receives nothing"); };
    const RowStreamSummary summary = stream_rows(s, LocalTransport{});
    EXPECT_EQ(summary.computed, n);
    EXPECT_EQ(summary.received, 0u);
    EXPECT_GE(flushes, 1);
    std::vector<std::string> sorted = out;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::string> expected = rows;
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(sorted, expected) << threads;  // each row once
    if (threads == 1) {
      EXPECT_TRUE(summary.in_order);
      EXPECT_EQ(out, rows);
    }
  }
}

TEST(RowStream, RankZeroWritesTheOtherRanksRowsAndWaitsForThemToFinish) {
  // Rank 0 computes rows 0 and 2; rank 1 sends rows 1 and 3, then "finished" (tag 2).
  ScriptedTransport transport({{1, 1, "r1\nr3\n"}, {1, 2, ""}});
  std::vector<std::string> rows(4);
  std::vector<std::string> out;
  RowStream s;
  s.task_rows = {0, 2};
  s.flush_interval = std::chrono::milliseconds(5);
  s.compute = [&](std::size_t t) { rows[s.task_rows[t]] = "r" + std::to_string(s.task_rows[t]); };
  s.row = [&](std::size_t t) -> const std::string& { return rows[s.task_rows[t]]; };
  s.write = [&](const std::string& r) { out.push_back(r); };
  s.flush = [] {};
  s.receive = [&](const std::string& line) {
    const std::size_t id = static_cast<std::size_t>(line[1] - '0');
    rows[id] = line;
    return id;
  };
  const RowStreamSummary summary = stream_rows(s, transport);
  EXPECT_EQ(summary.computed, 2u);
  EXPECT_EQ(summary.received, 2u);
  std::vector<std::string> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<std::string>{"r0", "r1", "r2", "r3"}));
  EXPECT_EQ(rows, (std::vector<std::string>{"r0", "r1", "r2", "r3"}));
}

TEST(RowStream, AFailingRowIsRethrown) {
  std::vector<std::string> rows(50);
  RowStream s;
  for (std::size_t t = 0; t < rows.size(); ++t) s.task_rows.push_back(t);
  s.threads = 2;
  s.compute = [&](std::size_t t) {
    if (t == 7) throw std::runtime_error("row 7 failed");
    rows[t] = "x";
  };
  s.row = [&](std::size_t t) -> const std::string& { return rows[t]; };
  s.write = [](const std::string&) {};
  s.flush = [] {};
  EXPECT_THROW(stream_rows(s, LocalTransport{}), std::runtime_error);
}

}  // namespace
}  // namespace plinth
