// DAgger (docs/design.md §6): a bad policy's failed rollouts get expert episodes from
// where they stopped; a good one's do not; the training loop appends them to
// out_dir/dagger.h5, trains on them, logs the counts and resumes consistently.
// Also: a real `train` process killed mid-run resumes from its last epoch.
#include "lagat/training/dagger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "lagat/dataset/store.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/obs/obs_spec.hpp"
#include "lagat/training/train_log.hpp"
#include "lagat/training/trainer.hpp"
#include "lagat/util/error.hpp"
#include "test_util.hpp"
#include "training_cases.hpp"

namespace lagat {
namespace {

// Always "stay": never reaches a goal it does not start on.
class StayModel : public ActionModel {
 public:
  const ObsSpec& observation_spec() const override { return spec_; }
  std::vector<ActionScores> action_probabilities(int n, const float*,
                                                 const CommGraph&) const override {
    return std::vector<ActionScores>(n, ActionScores{1, 0, 0, 0, 0});
  }

 private:
  ObsSpec spec_;
};

// Greedy on the observation's cost-to-go channel: the move to the free
// neighbour with the lowest cost-to-go, "stay" when none is lower.
class CostToGoModel : public ActionModel {
 public:
  const ObsSpec& observation_spec() const override { return spec_; }
  std::vector<ActionScores> action_probabilities(int n, const float* obs,
                                                 const CommGraph&) const override {
    const int r = spec_.fov_radius, s = spec_.side(), cells = spec_.cells();
    std::vector<ActionScores> out(n);
    for (int i = 0; i < n; ++i) {
      const float* o = obs + static_cast<size_t>(i) * spec_.floats_per_agent();
      for (int a = 0; a < kNumActions; ++a) {
        const int k = (r + kActionDy[a]) * s + (r + kActionDx[a]);
        const bool blocked = o[ObsSpec::kObstacles * cells + k] > 0.5f;
        out[i][a] = blocked ? -1e9f : -o[ObsSpec::kCostToGo * cells + k] + (a == 0 ? 1e-3f : 0.0f);
      }
    }
    return out;
  }

 private:
  ObsSpec spec_;
};

class DaggerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = row_walkers(12, 3);
    index_ = write_instances(data_, dir_.path());
    options_.index_path = index_;
    options_.instances = 5;
    options_.expert_timeouts_s = {1};
    options_.progress = false;
  }
  // One round over all instances, rng seeded with 1.
  DaggerReport round(const ActionModel& model, TrajectoryData* added) {
    std::mt19937_64 rng(1);
    return run_dagger_round(model, dagger_pool(index_, data_), options_, rng, added);
  }
  test::ScratchDir dir_;
  TrajectoryData data_;
  std::string index_;
  DaggerOptions options_;
};

TEST_F(DaggerTest, PoolHoldsTheInstancesWithExpertEpisodes) {
  const auto pool = dagger_pool(index_, data_);
  ASSERT_EQ(pool.size(), data_.episodes.size());
  for (const DaggerInstance& d : pool) {
    const auto it = std::find_if(data_.episodes.begin(), data_.episodes.end(),
                                 [&](const Episode& e) { return e.instance_id == d.id; });
    ASSERT_NE(it, data_.episodes.end()) << d.id;
    EXPECT_EQ(d.expert_makespan, it->makespan());
    EXPECT_EQ(d.agents, it->num_agents());
    EXPECT_TRUE(std::filesystem::exists(d.scen_path)) << d.scen_path;
  }
  TrajectoryData fewer = data_;
  fewer.episodes.resize(4);  // e.g. the training split
  EXPECT_EQ(dagger_pool(index_, fewer).size(), 4u);
}

TEST_F(DaggerTest, AddsExpertEpisodesWhereABadModelFails) {
  TrajectoryData added;
  const DaggerReport r = round(StayModel(), &added);
  EXPECT_EQ(r.sampled, 5);
  EXPECT_EQ(r.failed, 5);
  EXPECT_EQ(r.added, 5);
  EXPECT_EQ(r.errors, 0);
  ASSERT_EQ(added.episodes.size(), 5u);
  for (const Episode& e : added.episodes) {
    EXPECT_EQ(e.source, EpisodeSource::kDagger);
    // The stay model never moved, so the expert planned from the instance's starts.
    const auto it = std::find_if(data_.episodes.begin(), data_.episodes.end(),
                                 [&](const Episode& x) { return x.instance_id == e.instance_id; });
    ASSERT_NE(it, data_.episodes.end());
    EXPECT_EQ(e.config(0), it->config(0));
    Instance ins;
    ins.grid = added.maps.at(e.map_id).to_grid();
    ins.starts = e.config(0);
    ins.goals = e.goal_config();
    Solution sol;
    for (int t = 0; t <= e.makespan(); ++t) sol.push_back(e.config(t));
    EXPECT_FALSE(find_violation(ins, sol).has_value());
    EXPECT_EQ(e.soc, compute_metrics(ins, sol).soc);
  }
  // The store accepts them (append_store validates every episode).
  const std::string h5 = dir_.path() + "/dagger.h5";
  create_store_if_absent(h5);
  append_store(h5, added);
  const TrajectoryData back = read_store(h5);
  ASSERT_EQ(back.episodes.size(), 5u);
  EXPECT_EQ(back.episodes[0].source, EpisodeSource::kDagger);
}

TEST_F(DaggerTest, AGoodModelNeedsNoHelp) {
  TrajectoryData added;
  const DaggerReport r = round(CostToGoModel(), &added);
  EXPECT_EQ(r.sampled, 5);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(r.added, 0);
  EXPECT_TRUE(added.episodes.empty());
}

TEST_F(DaggerTest, SamplingFollowsTheRng) {
  const auto pool = dagger_pool(index_, data_);
  auto ids = [&](uint64_t seed) {
    std::mt19937_64 rng(seed);
    TrajectoryData added;
    run_dagger_round(StayModel(), pool, options_, rng, &added);
    std::vector<std::string> out;
    for (const Episode& e : added.episodes) out.push_back(e.instance_id);
    return out;
  };
  EXPECT_EQ(ids(4), ids(4));
  options_.instances = 100;  // more than the pool: every instance once
  EXPECT_EQ(ids(4).size(), pool.size());
}

// Rollouts on several threads give the round one thread gives: the same failures,
// the same episodes in the sampled order.
TEST_F(DaggerTest, ParallelRolloutsGiveTheSameRound) {
  options_.instances = 12;
  auto episodes = [&](int jobs, DaggerReport* r) {
    options_.jobs = jobs;
    TrajectoryData added;
    *r = round(StayModel(), &added);
    std::vector<std::pair<std::string, Config>> out;
    for (const Episode& e : added.episodes) out.emplace_back(e.instance_id, e.config(0));
    return out;
  };
  DaggerReport one, three;
  const auto sequential = episodes(1, &one), parallel = episodes(3, &three);
  EXPECT_EQ(parallel, sequential);
  EXPECT_EQ(three.failed, one.failed);
  EXPECT_EQ(three.added, 12);
  EXPECT_LE(three.rollout_seconds, three.seconds);
}

class DaggerTrainingTest : public DaggerTest {
 protected:
  void SetUp() override {
    DaggerTest::SetUp();
    h5_ = dir_.path() + "/data.h5";
    write_store(h5_, data_);
  }
  // A model that hardly learns (lr ~ 0): its rollouts fail, so DAgger has work.
  TrainOptions bad_model_options(const std::string& out) {
    TrainOptions o;
    o.data_path = h5_;
    o.out_dir = out;
    o.epochs = 3;
    o.batch_size = 8;
    o.lr_max = o.lr_min = 1e-9;
    o.validation_fraction = 0.2;
    o.seed = 5;
    o.progress = false;
    o.architecture = small_model();
    o.dagger = options_;
    o.dagger.every = 1;
    o.dagger.instances = 4;
    return o;
  }
  std::string h5_;
};

TEST_F(DaggerTrainingTest, RoundsAddEpisodesThatTheNextEpochTrainsOn) {
  const std::string out = dir_.path() + "/run";
  const TrainSummary s = train_policy(bad_model_options(out));
  ASSERT_EQ(s.history.size(), 3u);
  // Rounds after epochs 1 and 2, none after the last.
  long long added = 0;
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(s.history[k].dagger_failed, 4) << "epoch " << k + 1;
    EXPECT_EQ(s.history[k].dagger_added, 4) << "epoch " << k + 1;
    added += s.history[k].dagger_added;
  }
  EXPECT_EQ(s.history[2].dagger_added, -1);
  EXPECT_GT(s.history[1].samples, s.history[0].samples);
  EXPECT_GT(s.history[2].samples, s.history[1].samples);
  const TrajectoryData d = read_store(out + "/dagger.h5");
  EXPECT_EQ(static_cast<long long>(d.episodes.size()), added);
  for (const Episode& e : d.episodes) EXPECT_EQ(e.source, EpisodeSource::kDagger);
  const auto csv = read_train_csv(out + "/train.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0].dagger_added, 4);
  std::ifstream meta(out + "/model.json");
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_EQ(j["training_data"]["dagger"]["episodes_added"].get<long long>(), added);
  EXPECT_EQ(j["training_data"]["dagger"]["rounds"].get<long long>(), 2);
}

TEST_F(DaggerTrainingTest, ResumeDropsEpisodesWrittenAfterTheLastCheckpoint) {
  const std::string out = dir_.path() + "/run";
  TrainOptions o = bad_model_options(out);
  o.after_checkpoint = [](int epoch) {
    if (epoch == 1) throw std::runtime_error("injected interruption");
  };
  EXPECT_THROW(train_policy(o), std::runtime_error);
  ASSERT_EQ(read_store(out + "/dagger.h5").episodes.size(), 4u);
  // A kill between a round's append and its checkpoint leaves extra rows behind.
  TrajectoryData extra = read_store(out + "/dagger.h5");
  extra.episodes.resize(1);
  append_store(out + "/dagger.h5", extra);
  ASSERT_EQ(read_store(out + "/dagger.h5").episodes.size(), 5u);
  o.after_checkpoint = nullptr;
  o.resume = true;
  const TrainSummary s = train_policy(o);
  EXPECT_EQ(s.epochs_this_run, 2);
  EXPECT_EQ(read_store(out + "/dagger.h5").episodes.size(), 8u);  // 4 kept + 4 of round 2
  // A resumed run must keep DAgger's settings.
  TrainOptions other = bad_model_options(dir_.path() + "/run2");
  other.stop_after = 1;
  train_policy(other);
  other.resume = true;
  other.stop_after = 0;
  other.dagger.index_path.clear();
  EXPECT_THROW(train_policy(other), Error);
}

TEST_F(DaggerTrainingTest, AnIndexWithoutTheDatasetsInstancesIsAClearError) {
  TrajectoryData other = row_walkers(3, 99);
  for (Episode& e : other.episodes) e.instance_id = "other-" + e.instance_id;
  const std::string elsewhere = dir_.path() + "/other";
  std::filesystem::create_directories(elsewhere);
  TrainOptions o = bad_model_options(dir_.path() + "/run");
  o.dagger.index_path = write_instances(other, elsewhere);
  try {
    train_policy(o);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none of its instances"), std::string::npos) << e.what();
  }
}

// The train binary, SIGKILLed after its first epoch's checkpoint, resumes
// from that epoch: the finished train.csv keeps the first run's rows.
TEST_F(DaggerTrainingTest, AKilledTrainProcessResumesFromItsLastEpoch) {
  const std::string train = test::bin_dir() + "/train";
  if (!std::filesystem::exists(train)) GTEST_SKIP() << "no train binary";
  const std::string out = dir_.path() + "/killed";
  const std::string args =
      " --data " + h5_ + " --out " + out + " --epochs 4 --batch-size 4 --threads 1 --no-progress";
  const std::string script = "(" + train + args + " -v 0 & pid=$!; while [ ! -s " + out +
                             "/train.csv ]; do sleep 0.02; done; kill -9 $pid; wait $pid; exit 0)";
  ASSERT_EQ(test::run_command(script), 0);
  const auto before = read_train_csv(out + "/train.csv");
  ASSERT_GE(before.size(), 1u);
  ASSERT_LT(before.size(), 4u) << "the run finished before it was killed: make it longer";
  EXPECT_FALSE(std::filesystem::exists(out + "/model.pt"));
  std::string log;
  ASSERT_EQ(test::run_command(train + args + " -v 1 --resume 2>&1", &log), 0) << log;
  EXPECT_NE(log.find("resuming"), std::string::npos) << log;
  const auto after = read_train_csv(out + "/train.csv");
  ASSERT_EQ(after.size(), 4u);
  for (size_t k = 0; k < before.size(); ++k) {
    EXPECT_EQ(after[k].epoch, before[k].epoch);
    EXPECT_EQ(after[k].train_loss, before[k].train_loss);
  }
  EXPECT_EQ(after[before.size()].epoch, static_cast<int>(before.size()) + 1);
  EXPECT_TRUE(std::filesystem::exists(out + "/model.pt"));
}

// What a Slurm time limit does (docs/cluster.md): SIGTERM stops the run at the next
// batch with exit status 75, the last epoch's checkpoint kept; --resume finishes it.
TEST_F(DaggerTrainingTest, SigtermStopsWithStatus75AndTheCheckpointResumes) {
  const std::string train = test::bin_dir() + "/train";
  if (!std::filesystem::exists(train)) GTEST_SKIP() << "no train binary";
  const std::string out = dir_.path() + "/stopped";
  const std::string args =
      " --data " + h5_ + " --out " + out + " --epochs 6 --batch-size 2 --threads 1 --no-progress";
  const std::string script = "(" + train + args + " -v 1 2>&1 & pid=$!; while [ ! -s " + out +
                             "/train.csv ]; do sleep 0.02; done; kill -TERM $pid; wait $pid)";
  std::string log;
  const int rc = test::run_command(script, &log);
  const auto before = read_train_csv(out + "/train.csv");
  ASSERT_LT(before.size(), 6u) << "the run finished before the signal: make it longer";
  EXPECT_EQ(rc, 75) << log;
  EXPECT_NE(log.find("stopped by signal 15 in epoch " + std::to_string(before.size() + 1)),
            std::string::npos)
      << log;
  EXPECT_FALSE(std::filesystem::exists(out + "/model.pt"));
  ASSERT_EQ(test::run_command(train + args + " -v 1 --resume 2>&1", &log), 0) << log;
  EXPECT_EQ(read_train_csv(out + "/train.csv").size(), 6u);
  EXPECT_TRUE(std::filesystem::exists(out + "/model.pt"));
}

}  // namespace
}  // namespace lagat
