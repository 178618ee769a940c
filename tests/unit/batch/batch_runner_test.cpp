// The generic batch runner: tasks per shard and variant, table in task order,
// earlier rows, errors counted, one worker function per thread.
#include "lagat/batch/batch_runner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "lagat/util/csv.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"
#include "unit/batch/batch_cases.hpp"

namespace lagat {
namespace {

using test::plan_for;
using test::write_index_of;

TEST(BatchRunner, RunsEveryTaskOfTheShardAndWritesTheTableInTaskOrder) {
  test::ScratchDir dir;
  BatchPlan p = plan_for(write_index_of(dir, 5), dir.path() + "/out");
  p.shard = Shard{1, 2};  // rows 1 and 3
  p.jobs = 2;
  BatchRunner runner(p);
  ASSERT_EQ(runner.tasks().size(), 4u);
  EXPECT_EQ(runner.tasks()[0].key, "i1\tx");
  EXPECT_EQ(runner.tasks()[3].key, "i3\ty");
  EXPECT_EQ(runner.tasks()[0].map_path, dir.path() + "/maps/m.map");
  std::atomic<int> workers{0};
  const BatchSummary s = runner.run([&] {
    ++workers;
    return [&runner](const BatchTask& t) {
      if (t.row->id == "i3" && t.variant == 1) throw Error("boom");
      runner.record(t, {t.row->id, runner.plan().variants[t.variant], std::to_string(t.row->seed)});
      return t.variant == 0 ? TaskOutcome::kSolved : TaskOutcome::kUnsolved;
    };
  });
  EXPECT_EQ(workers.load(), 2);
  EXPECT_EQ(s.tasks, 4);
  EXPECT_EQ(s.solved, 2);
  EXPECT_EQ(s.unsolved, 1);
  EXPECT_EQ(s.errors, 1);
  EXPECT_EQ(runner.table_path(), dir.path() + "/out/table.shard-1-of-2.csv");
  const CsvTable t = read_csv(runner.table_path());
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"i1", "x", "1"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"i1", "y", "1"}));
  EXPECT_EQ(t.rows[2], (std::vector<std::string>{"i3", "x", "3"}));
}

TEST(BatchRunner, EarlierRowsComeFromItsOwnTableOrFromEveryShardTable) {
  test::ScratchDir dir;
  const std::string index = write_index_of(dir, 3);
  dir.file("out/table.csv", "id,variant,value\ni0,x,old\n");
  dir.file("out/table.shard-0-of-2.csv", "id,variant,value\ni1,y,shard\n");
  {
    BatchRunner own(plan_for(index, dir.path() + "/out"));
    ASSERT_NE(own.previous(own.tasks()[0]), nullptr);  // i0 x
    EXPECT_EQ((*own.previous(own.tasks()[0]))[2], "old");
    EXPECT_EQ(own.previous(own.tasks()[3]), nullptr);  // i1 y: another table
  }
  BatchPlan p = plan_for(index, dir.path() + "/out");
  p.previous_from_all_tables = true;
  BatchRunner all(p);
  ASSERT_NE(all.previous(all.tasks()[3]), nullptr);
  EXPECT_EQ((*all.previous(all.tasks()[3]))[2], "shard");
}

// A run with other variants (solve with another --mode) into the same folder keeps the
// table's rows it does not redo.
TEST(BatchRunner, RowsOfOtherVariantsStayInTheTable) {
  test::ScratchDir dir;
  const std::string index = write_index_of(dir, 2);
  dir.file("out/table.csv", "id,variant,value\ni0,z,kept\ni0,x,old\n");
  BatchPlan p = plan_for(index, dir.path() + "/out");
  p.variants = {"x"};
  p.variant_column = 1;
  BatchRunner runner(p);
  runner.run([&runner] {
    return [&runner](const BatchTask& t) {
      runner.record(t, {t.row->id, "x", "new"});
      return TaskOutcome::kSolved;
    };
  });
  const CsvTable t = read_csv(runner.table_path());
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"i0", "x", "new"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"i1", "x", "new"}));
  EXPECT_EQ(t.rows[2], (std::vector<std::string>{"i0", "z", "kept"}));
}

TEST(BatchRunner, ABadIndexOrRowIsAClearError) {
  test::ScratchDir dir;
  const std::string bad = dir.file("index.csv", "id,map,scen,agents\na,m.map,a.scen,0\n");
  try {
    BatchRunner r(plan_for(bad, dir.path() + "/out"));
    FAIL() << "accepted agents 0";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  BatchRunner r(plan_for(write_index_of(dir, 1), dir.path() + "/out"));
  EXPECT_THROW(r.record(r.tasks()[0], {"too", "short"}), Error);
}

}  // namespace
}  // namespace lagat
