#include "lagat/dataset/store.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "dataset_fixtures.hpp"
#include "lagat/h5/h5_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

void expect_same_episode(const Episode& a, const Episode& b) {
  EXPECT_EQ(a.instance_id, b.instance_id);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.soc, b.soc);
  EXPECT_EQ(a.soc_lb, b.soc_lb);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.goals, b.goals);
  EXPECT_EQ(a.positions, b.positions);
  if (std::isnan(a.timeout_s)) {
    EXPECT_TRUE(std::isnan(b.timeout_s));
  } else {
    EXPECT_EQ(a.timeout_s, b.timeout_s);
  }
}

TEST(Store, WriteReadRoundTrip) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/sub/data.h5";
  TrajectoryData d = test::small_data();
  d.episodes[2].source = EpisodeSource::kDagger;
  d.episodes[2].timeout_s = std::numeric_limits<double>::quiet_NaN();
  write_store(path, d);
  const TrajectoryData r = read_store(path);
  ASSERT_EQ(r.maps.size(), 2u);
  EXPECT_EQ(r.maps[0], d.maps[0]);
  EXPECT_EQ(r.maps[1], d.maps[1]);
  ASSERT_EQ(r.episodes.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    expect_same_episode(d.episodes[k], r.episodes[k]);
    EXPECT_EQ(r.episodes[k].map_id, d.episodes[k].map_id);
  }
  EXPECT_EQ(r.episodes[1].makespan(), 3);
  EXPECT_EQ(r.episodes[1].num_agents(), 3);
  EXPECT_EQ(r.num_agent_steps(), 2 * 2 + 3 * 3 + 2 * 2);
  const StoreInfo info = read_store_info(path);
  EXPECT_EQ(info.format_version, kStoreFormatVersion);
  EXPECT_EQ(info.created_by, store_created_by());
  EXPECT_FALSE(info.source_commit.empty());
  EXPECT_EQ(info.committed[kEpisodes], 3);
  EXPECT_EQ(info.committed[kPositions], 6 + 12 + 6);
  EXPECT_EQ(info.committed, info.allocated);
  EXPECT_GT(info.file_bytes, 0);
  for (const auto& e : std::filesystem::directory_iterator(dir.path() + "/sub"))
    EXPECT_EQ(e.path().filename(), "data.h5") << "temporary left behind";
}

TEST(Store, AppendInPlaceReusesMaps) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/data.h5";
  const TrajectoryData d = test::small_data();
  TrajectoryData first;
  first.maps = {d.maps[1]};
  first.episodes = {d.episodes[1]};
  first.episodes[0].map_id = 0;
  write_store(path, first);
  append_store(path, d);  // maps a (new) and b (already there)
  const TrajectoryData r = read_store(path);
  ASSERT_EQ(r.maps.size(), 2u);
  EXPECT_EQ(r.maps[0].name, "b.map");
  EXPECT_EQ(r.maps[1].name, "a.map");
  ASSERT_EQ(r.episodes.size(), 4u);
  EXPECT_EQ(r.episodes[0].map_id, 0);
  EXPECT_EQ(r.episodes[1].map_id, 1);  // ep-a on a.map, now id 1
  EXPECT_EQ(r.episodes[2].map_id, 0);  // ep-b on b.map
  EXPECT_EQ(r.episodes[3].map_id, 1);
  expect_same_episode(r.episodes[2], d.episodes[1]);
  expect_same_episode(r.episodes[3], d.episodes[2]);
}

TEST(Store, AppendRefusesInvalidTrajectories) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/data.h5";
  const TrajectoryData d = test::small_data();
  write_store(path, d);
  TrajectoryData bad = test::small_data();
  // episode a: agent 1 jumps to agent 0's cell at t = 1 -> vertex conflict
  bad.episodes[0].positions[2 + 1] = bad.episodes[0].positions[2 + 0];
  try {
    append_store(path, bad);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ep-a"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid trajectory"), std::string::npos) << e.what();
  }
  TrajectoryData off = test::small_data();
  off.episodes[1].goals[0] = 999;  // not a vertex of b.map
  EXPECT_THROW(append_store(path, off), Error);
  EXPECT_EQ(read_store(path).episodes.size(), 3u);  // untouched
}

TEST(Store, KilledAppendLeavesCommittedContents) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/data.h5";
  const TrajectoryData d = test::small_data();
  write_store(path, d);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AppendOptions crash;
    crash.before_commit = [] { _exit(42); };  // dies with the rows written but not committed
    try {
      append_store(path, d, crash);
    } catch (...) {
    }
    _exit(1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 42);
  const StoreInfo info = read_store_info(path);
  EXPECT_EQ(info.committed[kEpisodes], 3);
  EXPECT_GT(info.allocated[kEpisodes], info.committed[kEpisodes]);  // the orphan rows are there
  const TrajectoryData r = read_store(path);
  ASSERT_EQ(r.episodes.size(), 3u);
  for (size_t k = 0; k < 3; ++k) expect_same_episode(r.episodes[k], d.episodes[k]);
  // the next append overwrites the orphans
  append_store(path, d);
  const TrajectoryData r2 = read_store(path);
  ASSERT_EQ(r2.episodes.size(), 6u);
  for (size_t k = 0; k < 3; ++k) expect_same_episode(r2.episodes[3 + k], d.episodes[k]);
  const StoreInfo info2 = read_store_info(path);
  EXPECT_EQ(info2.committed, info2.allocated);
}

TEST(Store, MergeConcatenatesAndDeduplicatesMaps) {
  test::ScratchDir dir;
  const TrajectoryData d = test::small_data();
  write_store(dir.path() + "/a.h5", d);
  TrajectoryData only_b;
  only_b.maps = {d.maps[1]};
  only_b.episodes = {d.episodes[1]};
  only_b.episodes[0].map_id = 0;
  write_store(dir.path() + "/b.h5", only_b);
  merge_stores({dir.path() + "/a.h5", dir.path() + "/b.h5"}, dir.path() + "/c.h5");
  const TrajectoryData c = read_store(dir.path() + "/c.h5");
  EXPECT_EQ(c.maps.size(), 2u);
  ASSERT_EQ(c.episodes.size(), 4u);
  EXPECT_EQ(c.episodes[3].map_id, 1);
  expect_same_episode(c.episodes[3], d.episodes[1]);
}

TEST(Store, EmptyStoreAndBadFiles) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/empty.h5";
  create_store_if_absent(path);
  EXPECT_EQ(read_store(path).episodes.size(), 0u);
  create_store_if_absent(path);  // no-op
  const std::string junk = dir.file("junk.h5", "this is not HDF5\n");
  try {
    read_store(junk);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.h5"), std::string::npos);
  }
  EXPECT_THROW(read_store(dir.path() + "/absent.h5"), Error);
  EXPECT_THROW(append_store(junk, test::small_data()), Error);
}

// One map reader for read and append: a stored map whose cell offset points past the
// cell table is refused by both, naming the file (append used to read it unchecked).
TEST(Store, ABadStoredMapOffsetIsRefusedByReadAndAppend) {
  test::ScratchDir dir;
  const std::string path = dir.path() + "/d.h5";
  write_store(path, test::small_data());
  {
    const size_t maps = read_store(path).maps.size();
    ASSERT_GT(maps, 0u);
    std::vector<int64_t> offsets(maps, 0);
    offsets[0] = 1'000'000;  // past the cell table
    h5::File f = h5::File::open(path, true);
    f.write_rows("maps/cell_offset", h5::Type::kI64, 0, maps, offsets.data());
    f.close();
  }
  for (int append = 0; append < 2; ++append) {
    try {
      if (append)
        append_store(path, test::small_data());
      else
        read_store(path);
      ADD_FAILURE() << (append ? "append" : "read") << " accepted a bad cell offset";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad size or cell offset"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("d.h5"), std::string::npos) << e.what();
    }
  }
}

TEST(Store, RefusesMapsTooLargeForInt16) {
  test::ScratchDir dir;
  TrajectoryData d;
  StoredMap big;
  big.name = "big.map";
  big.width = 200;
  big.height = 200;  // 40000 free cells
  big.blocked.assign(40000, 0);
  d.maps.push_back(big);
  Episode e;
  e.goals = {0};
  e.positions = {0};
  d.episodes.push_back(e);
  EXPECT_THROW(write_store(dir.path() + "/big.h5", d), Error);
  EXPECT_FALSE(std::filesystem::exists(dir.path() + "/big.h5"));
}

}  // namespace
}  // namespace lagat
