#include "hrlnav/skills/skill_trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "hrlnav/learn/policy.hpp"
#include "hrlnav/learn/sac.hpp"
#include "support/expect_input_error.hpp"
#include "support/training_fixtures.hpp"

namespace hrlnav {
namespace {

using testing::small_room;

TrainingConfig tiny(int epochs) {
  TrainingConfig c = testing::tiny_training(epochs);
  c.save_replay = true;
  c.eval_every = 2;
  c.eval_episodes = 2;
  return c;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("hrlnav_trainer_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

/// The run's current checkpoint generation folder (OUT/checkpoint/NNNNNN).
std::filesystem::path generation(const std::filesystem::path& out, int n) {
  return out / "checkpoint" / (std::string(6 - std::to_string(n).size(), '0') + std::to_string(n));
}

int csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  int n = -1;  // header
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

TEST(SkillTrainer, WritesCheckpointPolicyMetricsAndCurves) {
  TrainOptions o;
  o.out = fresh_dir("outputs");
  o.progress = false;
  const TrainSummary s = train_skills(tiny(2), small_room(), o);
  EXPECT_EQ(s.epochs_done, 2);
  EXPECT_EQ(s.env_steps, 120);
  EXPECT_EQ(s.updates, 10);
  EXPECT_GE(s.last_eval_success, 0.0);
  for (const char* f : {"checkpoint/CURRENT", "checkpoint/000002/state.pt", "checkpoint/000002/replay.bin", "policy.pt",
                        "metrics.csv", "learning_curve.png", "learning_returns.png"}) {
    EXPECT_TRUE(std::filesystem::exists(o.out / f)) << f;
  }
  EXPECT_FALSE(std::filesystem::exists(generation(o.out, 1)))
      << "the previous generation goes once the new one is complete";
  EXPECT_EQ(csv_rows(o.out / "metrics.csv"), 2);
  const learn::Policy policy = learn::Policy::load(o.out / "policy.pt");
  EXPECT_EQ(policy.info().at("kind"), "skill-family");
  EXPECT_LT(std::filesystem::file_size(o.out / "policy.pt"),
            std::filesystem::file_size(generation(o.out, 2) / "state.pt"));
  std::filesystem::remove_all(o.out);
}

/// The metrics' rows (header dropped), each split at its commas, empty trailing fields kept.
std::vector<std::vector<std::string>> metrics_rows(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
      fields.push_back(line.substr(start, comma - start));
    }
    fields.push_back(line.substr(start));
    rows.push_back(fields);
  }
  return rows;
}

TEST(SkillTrainer, MetricsTimeEachEpochsUpdatesBesideTheRunsAverage) {
  TrainingConfig c = testing::tiny_training(4);
  c.updates_per_epoch = 20;
  c.warmup_steps = 90;  // the first epoch collects only
  TrainOptions o;
  o.out = fresh_dir("epoch_rates");
  o.progress = false;
  (void)train_skills(c, small_room(), o);
  const auto rows = metrics_rows(o.out / "metrics.csv");
  ASSERT_EQ(rows.size(), 4U);
  constexpr std::size_t updates = 2, run_rate = 12, epoch_rate = 20;
  double done = 0, seconds = 0;
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), epoch_rate + 1) << "one field per header column";
    const double in_epoch = std::stod(row[updates]) - done;
    if (in_epoch == 0) {  // warm-up only
      EXPECT_TRUE(row[epoch_rate].empty()) << "epoch " << row[0];
      continue;
    }
    const double rate = std::stod(row[epoch_rate]);
    ASSERT_GT(rate, 0) << "epoch " << row[0];
    done += in_epoch;
    seconds += in_epoch / rate;
    // The run's rate is the update-weighted harmonic mean of the epochs' (to the CSV's rounding).
    EXPECT_NEAR(std::stod(row[run_rate]), done / seconds, 0.01 * done / seconds + 0.01) << "epoch " << row[0];
  }
  EXPECT_EQ(done, 60) << "every update counted in one epoch";
  std::filesystem::remove_all(o.out);
}

/// Column `column` (0-based) of the metrics' first epoch.
double first_epoch_value(const std::filesystem::path& metrics, int column) {
  return std::stod(metrics_rows(metrics).at(0).at(static_cast<std::size_t>(column)));
}

/// Trains `c` on `scenario` in a fresh folder and returns the first epoch's metrics in
/// `columns` (0-based).
std::vector<double> first_epoch_of(const TrainingConfig& c, const Scenario& scenario, const std::string& name,
                                   const std::vector<int>& columns) {
  TrainOptions o;
  o.out = fresh_dir(name);
  o.progress = false;
  (void)train_skills(c, scenario, o);
  std::vector<double> values;
  for (const int column : columns) values.push_back(first_epoch_value(o.out / "metrics.csv", column));
  std::filesystem::remove_all(o.out);
  return values;
}

TEST(SkillTrainer, ArrivalCreditIsPaidWhenConfigured) {
  // Uniform random actions throughout (the same with and without the credit): the
  // mean return differs by exactly success rate * 15 * w_forward * v_max / (1 - gamma).
  double returns[2] = {0, 0}, success[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    TrainingConfig c = testing::tiny_training(1);
    c.steps_per_epoch = c.warmup_steps = 400;  // many 40-step episodes
    c.skill_low = c.skill_high = {0, 0.2, 0.2, 0, 0};
    c.arrival_credit = i == 1;
    Scenario near = small_room();  // goals close enough for random driving to reach some
    near.env.min_goal_distance = 0.6;
    near.env.max_goal_distance = 1.0;
    const std::vector<double> row = first_epoch_of(c, near, "arrival_credit", {4, 6});
    returns[i] = row[0];
    success[i] = row[1];
  }
  ASSERT_GT(success[0], 0.0) << "some random episodes must arrive for the test to mean anything";
  EXPECT_DOUBLE_EQ(success[1], success[0]);
  EXPECT_NEAR(returns[1] - returns[0], success[0] * 15 * 0.2 * 0.5 / (1 - 0.99), 1e-3 * returns[1]);
}

TEST(SkillTrainer, ACrashPaysThePenaltiesItEscapesWhenConfigured) {
  // Random driving with only a discomfort weight: the same episodes and crashes either
  // way, and every crash preceded by discomfort now costs its rate / (1 - gamma) more.
  double returns[2] = {0, 0}, crashes[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    TrainingConfig c = testing::tiny_training(1);
    c.steps_per_epoch = c.warmup_steps = 400;
    c.skill_low = c.skill_high = {0, 0, 0, 0, 0.2};
    c.crash_pays_penalties = i == 1;
    const std::vector<double> row = first_epoch_of(c, small_room(), "crash_price", {4, 7});
    returns[i] = row[0];
    crashes[i] = row[1];
  }
  ASSERT_GT(crashes[0], 0.0) << "random driving in the room must crash for the test to mean anything";
  EXPECT_DOUBLE_EQ(crashes[1], crashes[0]);
  // At least one crash came out of the discomfort zone, where the rate is at least
  // w_discomfort * a small depth; each such crash costs 15 * rate / 0.01.
  EXPECT_LT(returns[1], returns[0] - 1.0);
}

TEST(SkillTrainer, WithoutEndingEpisodesAtACrashTheRobotIsPutBackAndDrivesOn) {
  // Uniform random actions in a cluttered room: with the reference's rule some episodes
  // end at a crash before their 40 steps; without it, all run their 40 steps and the
  // crashes still count.
  double length[2] = {0, 0}, crashes[2] = {0, 0};
  for (int i = 0; i < 2; ++i) {
    TrainingConfig c = testing::tiny_training(1);
    c.steps_per_epoch = c.warmup_steps = 800;
    c.crash_ends_episode = i == 0;
    Scenario cluttered = small_room();
    cluttered.env.outdoor.obstacles = 8;
    cluttered.env.min_goal_distance = 6.0;  // far enough that random driving hardly arrives
    cluttered.env.max_goal_distance = 8.0;
    const std::vector<double> row = first_epoch_of(c, cluttered, "crash_ends_episode", {5, 7});
    length[i] = row[0];
    crashes[i] = row[1];
  }
  ASSERT_GT(crashes[0], 0.0) << "random driving must crash for the test to mean anything";
  EXPECT_LT(length[0], 40.0);
  EXPECT_GT(crashes[1], 0.0);
  EXPECT_GT(length[1], length[0]);
}

TEST(SkillTrainer, ResumeContinuesFromTheCheckpoint) {
  TrainOptions o;
  o.out = fresh_dir("resume");
  o.progress = false;
  TrainingConfig one = tiny(1);
  one.save_replay = TrainingConfig{}.save_replay;  // the default: the buffer goes with the checkpoint
  const TrainSummary before = train_skills(one, small_room(), o);
  EXPECT_GT(before.replay_transitions, 0);
  const std::string first = learn::Policy::load(o.out / "policy.pt").fingerprint();
  o.resume = true;
  const TrainSummary s = train_skills(tiny(3), small_room(), o);
  EXPECT_EQ(s.epochs_done, 3);
  EXPECT_EQ(s.env_steps, 180) << "counts continue from the checkpoint";
  EXPECT_EQ(s.updates, 15);
  EXPECT_EQ(csv_rows(o.out / "metrics.csv"), 3) << "earlier rows are kept";
  EXPECT_NE(learn::Policy::load(o.out / "policy.pt").fingerprint(), first);
  // The replay buffer carried on: it holds the first run's transitions too, as an
  // uninterrupted run's does.
  TrainOptions whole = o;
  whole.out = fresh_dir("resume_whole");
  whole.resume = false;
  const TrainSummary straight = train_skills(tiny(3), small_room(), whole);
  EXPECT_EQ(s.replay_transitions, straight.replay_transitions);
  EXPECT_GT(s.replay_transitions, 2 * before.replay_transitions);
  std::filesystem::remove_all(o.out);
  std::filesystem::remove_all(whole.out);
}

TEST(SkillTrainer, ResumeRefusesACheckpointWhoseReplayBufferIsMissing) {
  TrainOptions o;
  o.out = fresh_dir("resume_no_replay");
  o.progress = false;
  (void)train_skills(tiny(1), small_room(), o);
  const std::filesystem::path replay = generation(o.out, 1) / "replay.bin";
  std::filesystem::remove(replay);
  o.resume = true;
  testing::expect_input_error([&] { (void)train_skills(tiny(2), small_room(), o); }, replay.string(), "file",
                              "a checkpoint without its replay.bin");
  std::filesystem::remove_all(o.out);
}

TEST(SkillTrainer, StopRequestSavesAndReturns) {
  TrainOptions o;
  o.out = fresh_dir("stop");
  o.progress = false;
  std::atomic<bool> stop{true};
  o.stop = &stop;
  const TrainSummary s = train_skills(tiny(5), small_room(), o);
  EXPECT_TRUE(s.interrupted);
  EXPECT_LT(s.epochs_done, 5);
  EXPECT_EQ(csv_rows(o.out / "metrics.csv"), s.epochs_done) << "no row for the epoch the stop cut short";
  o.stop = nullptr;
  o.resume = true;
  EXPECT_EQ(train_skills(tiny(2), small_room(), o).epochs_done, 2);
  std::filesystem::remove_all(o.out);
}

TEST(SkillTrainer, AStopInsideAnEpochLeavesNoMetricsRowForIt) {
  TrainOptions o;
  o.out = fresh_dir("stop_inside");
  o.progress = false;
  TrainingConfig c = tiny(4);
  c.steps_per_epoch = 4000;  // long enough epochs that the stop lands inside the second
  std::atomic<bool> stop{false}, done{false};
  o.stop = &stop;
  std::thread watcher([&] {
    while (!done && csv_rows(o.out / "metrics.csv") < 1) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    stop = true;
  });
  const TrainSummary s = train_skills(c, small_room(), o);
  done = true;
  watcher.join();
  ASSERT_TRUE(s.interrupted);
  EXPECT_GE(s.epochs_done, 1);  // 1 unless the watcher slept through the whole second epoch
  EXPECT_EQ(csv_rows(o.out / "metrics.csv"), s.epochs_done) << "the rows match the checkpoint's complete epochs";
  std::filesystem::remove_all(o.out);
}

/// metrics.csv without the columns that time the run (rates and wall time differ run to run).
std::vector<std::string> learning_columns(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    // epoch ... alpha (0-11), eval_success and eval_crash (14, 15): not the rates (12, 13) nor wall_s (16).
    std::string kept;
    for (const std::size_t c : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 14, 15})
      kept += (c < fields.size() ? fields[c] : "") + ",";
    rows.push_back(kept);
  }
  return rows;
}

TEST(SkillTrainer, ARunStoppedAnywhereAndResumedIsTheRunThatWasNotStopped) {
  TrainingConfig c = tiny(4);
  c.crash_pays_penalties = true;  // its per-episode state must survive the stops too
  c.steps_per_epoch = 400;        // episodes of up to 40 steps run across the stop
  c.updates_per_epoch = 30;
  TrainOptions whole;
  whole.out = fresh_dir("exact_whole");
  whole.progress = false;
  const TrainSummary straight = train_skills(c, small_room(), whole);
  const std::vector<std::string> expected = learning_columns(whole.out / "metrics.csv");
  ASSERT_EQ(expected.size(), 5U);
  const std::string policy = learn::Policy::load(whole.out / "policy.pt").fingerprint();

  // Stops at steps, updates and epoch boundaries that a watcher thread happens to hit,
  // each followed by a resume, until the run is done.
  TrainOptions o;
  o.out = fresh_dir("exact_stopped");
  o.progress = false;
  int stops = 0;
  // The wait grows with each attempt, so that a slow build (the sanitizers) still gets
  // through the run, whatever a resume costs.
  for (int attempt = 0; attempt < 200; ++attempt) {
    std::atomic<bool> stop{false}, done{false};
    o.stop = &stop;
    std::thread watcher([&, attempt] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20 + 37 * (attempt % 5) + 10 * attempt));
      stop = true;
      done = true;
    });
    const TrainSummary s = train_skills(c, small_room(), o);
    watcher.join();
    o.resume = true;
    if (!s.interrupted) {
      EXPECT_EQ(s.env_steps, straight.env_steps);
      EXPECT_EQ(s.updates, straight.updates);
      break;
    }
    ++stops;
  }
  EXPECT_GE(stops, 2) << "the watcher should have stopped the run more than once";
  EXPECT_EQ(learning_columns(o.out / "metrics.csv"), expected);
  EXPECT_EQ(learn::Policy::load(o.out / "policy.pt").fingerprint(), policy);
  std::filesystem::remove_all(o.out);
  std::filesystem::remove_all(whole.out);
}

TEST(SkillTrainer, RelabellingFromALaterEpochLearnsAsWithoutItUntilThen) {
  // The same seeded run three ways: without relabelling, with it from the first epoch,
  // and with it only from an epoch after the last.
  const auto policy_of = [](std::optional<double> ratio, int from_epoch, const std::string& name) {
    TrainingConfig c = tiny(3);
    c.eval_every = 0;
    c.her_ratio = ratio;
    c.her_from_epoch = from_epoch;
    TrainOptions o;
    o.out = fresh_dir(name);
    o.progress = false;
    (void)train_skills(c, small_room(), o);
    std::string fingerprint = learn::Policy::load(o.out / "policy.pt").fingerprint();
    std::filesystem::remove_all(o.out);
    return fingerprint;
  };
  const std::string without = policy_of(std::nullopt, 1, "her_never");
  EXPECT_EQ(policy_of(0.5, 4, "her_after_the_run"), without) << "no update may relabel before its epoch";
  EXPECT_NE(policy_of(0.5, 1, "her_from_the_start"), without) << "relabelling changes what is learned";
}

TEST(SkillTrainer, AKilledSaveLeavesTheLastCompleteGenerationAndIsCleanedUp) {
  TrainOptions o;
  o.out = fresh_dir("killed_save");
  o.progress = false;
  (void)train_skills(tiny(1), small_room(), o);
  // What a kill -9 during the second save leaves: a staging folder and temporary files.
  std::filesystem::create_directories(o.out / "checkpoint" / "000002.tmp");
  std::ofstream(o.out / "checkpoint" / "000002.tmp" / "replay.bin") << "half";
  std::ofstream(o.out / "policy.pt.tmp.12345") << "half";
  o.resume = true;
  const TrainSummary s = train_skills(tiny(2), small_room(), o);
  EXPECT_EQ(s.epochs_done, 2);
  EXPECT_EQ(s.env_steps, 120);
  EXPECT_FALSE(std::filesystem::exists(o.out / "checkpoint" / "000002.tmp"));
  EXPECT_FALSE(std::filesystem::exists(o.out / "policy.pt.tmp.12345"));
  // A generation whose file no longer has the size CURRENT recorded is refused by name.
  const std::filesystem::path state = generation(o.out, 2) / "state.pt";
  std::filesystem::resize_file(state, std::filesystem::file_size(state) - 1);
  testing::expect_input_error([&] { (void)train_skills(tiny(3), small_room(), o); }, state.string(), "file",
                              "a shortened state.pt");
  std::filesystem::remove_all(o.out);
}

TEST(SkillTrainer, AGarbledMetricsFileOrBestPolicyDoesNotBlockOrCorruptAResume) {
  TrainOptions o;
  o.out = fresh_dir("garbled_outputs");
  o.progress = false;
  (void)train_skills(tiny(2), small_room(), o);  // evaluates at epoch 2: policy_best.pt
  ASSERT_TRUE(std::filesystem::exists(o.out / "policy_best.pt"));
  const std::vector<std::string> rows = learning_columns(o.out / "metrics.csv");
  std::ofstream(o.out / "metrics.csv") << "garbage\n\x01\x02,,\n";
  std::filesystem::resize_file(o.out / "policy_best.pt", 100);
  o.resume = true;
  const TrainSummary s = train_skills(tiny(3), small_room(), o);
  EXPECT_EQ(s.epochs_done, 3);
  const std::vector<std::string> after = learning_columns(o.out / "metrics.csv");
  ASSERT_EQ(after.size(), 4U);
  EXPECT_EQ(std::vector<std::string>(after.begin(), after.begin() + 3), rows) << "the rows come from the checkpoint";
  std::filesystem::remove_all(o.out);
}

TEST(SkillTrainer, FineTuningStartsFromAPolicyAndTrainsItsCriticsFirst) {
  TrainOptions source;
  source.out = fresh_dir("init_source");
  source.progress = false;
  (void)train_skills(testing::tiny_training(1), small_room(), source);
  const std::filesystem::path policy_file = source.out / "policy.pt";
  const learn::Policy trained = learn::Policy::load(policy_file);

  TrainingConfig c = testing::tiny_training(1);
  c.critic_warmup_updates = 8;  // more than this epoch's 5 updates
  TrainOptions o;
  o.out = fresh_dir("init_run");
  o.progress = false;
  o.init_policy = policy_file;
  EXPECT_EQ(train_skills(c, small_room(), o).updates, 5);
  EXPECT_EQ(learn::Policy::load(o.out / "policy.pt").fingerprint(), trained.fingerprint())
      << "while the critics warm up the loaded actor is held";
  // Resumed (the run remembers it was initialised): 3 more critic-only updates, then the actor learns.
  c.epochs = 2;
  o.resume = true;
  EXPECT_EQ(train_skills(c, small_room(), o).updates, 10);
  EXPECT_NE(learn::Policy::load(o.out / "policy.pt").fingerprint(), trained.fingerprint());

  // A policy of the same shape trained for something else is refused, naming the file.
  learn::Sac other(trained.observation(), 2, c.sac, 1);
  other.save_policy(source.out / "other.pt", {{"kind", "not-a-skill-family"}});
  TrainOptions bad;
  bad.out = fresh_dir("init_bad");
  bad.progress = false;
  bad.init_policy = source.out / "other.pt";
  testing::expect_input_error([&] { (void)train_skills(c, small_room(), bad); }, bad.init_policy.string(), "info",
                              "another task");
  // A family saved before the goal-distance clip (its info has none) fine-tunes where the
  // run's goals never exceed the clip, and is refused where farther goals would read differently.
  nlohmann::json pre_clip = trained.info();
  ASSERT_EQ(pre_clip.erase("goal_distance_clip"), 1U);
  other.save_policy(source.out / "pre_clip.pt", pre_clip);
  TrainOptions pre = bad;
  pre.init_policy = source.out / "pre_clip.pt";
  pre.out = fresh_dir("init_pre_clip");
  EXPECT_EQ(train_skills(c, small_room(), pre).updates, 10);
  EXPECT_TRUE(learn::Policy::load(pre.out / "policy.pt").info().contains("goal_distance_clip"));
  Scenario far = small_room();
  far.env.max_goal_distance = 30.0;
  std::filesystem::remove_all(pre.out);
  testing::expect_input_error([&] { (void)train_skills(c, far, pre); }, pre.init_policy.string(), "info",
                              "a pre-clip family where goals exceed the clip");
  std::filesystem::remove_all(pre.out);
  TrainingConfig wider = c;
  wider.sac.network.hidden = 32;
  bad.init_policy = policy_file;
  testing::expect_input_error([&] { (void)train_skills(wider, small_room(), bad); }, policy_file.string(), "hidden",
                              "another architecture");
  for (const auto& dir : {source.out, o.out, bad.out}) std::filesystem::remove_all(dir);
}

/// The evaluation rows of a metrics file: (epoch, success, collision).
std::vector<std::array<double, 3>> evaluations(const std::filesystem::path& metrics) {
  std::ifstream in(metrics);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream header(line); std::getline(header, line, ',');) names.push_back(line);
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  std::vector<std::array<double, 3>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    for (std::stringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    cells.resize(names.size());
    if (cells[column("eval_success")].empty()) continue;
    rows.push_back(
        {std::stod(cells[0]), std::stod(cells[column("eval_success")]), std::stod(cells[column("eval_crash")])});
  }
  return rows;
}

/// What policy_best.pt must hold for these evaluations: the most successful, then the
/// fewest collisions, then the earliest.
std::array<double, 3> best_of(const std::vector<std::array<double, 3>>& rows) {
  std::array<double, 3> best = rows.at(0);
  for (const auto& r : rows) {
    if (r[1] > best[1] || (r[1] == best[1] && r[2] < best[2])) best = r;
  }
  return best;
}

TEST(SkillTrainer, KeepsThePolicyOfItsBestEvaluationAcrossResumes) {
  TrainOptions o;
  o.out = fresh_dir("best");
  o.progress = false;
  TrainingConfig c = tiny(4);
  c.eval_every = 1;
  c.eval_episodes = 4;
  const TrainSummary s = train_skills(c, small_room(), o);
  const std::filesystem::path best_file = o.out / "policy_best.pt";
  const auto check = [&](const TrainSummary& summary, std::size_t evaluations_expected) {
    const auto rows = evaluations(o.out / "metrics.csv");
    ASSERT_EQ(rows.size(), evaluations_expected);
    const std::array<double, 3> expected = best_of(rows);
    const nlohmann::json e = learn::Policy::load(best_file).info().at("evaluation");
    EXPECT_EQ(e.at("epoch").get<int>(), static_cast<int>(expected[0]));
    EXPECT_DOUBLE_EQ(e.at("success").get<double>(), expected[1]);
    EXPECT_DOUBLE_EQ(e.at("collision").get<double>(), expected[2]);
    EXPECT_EQ(e.at("episodes").get<int>(), 4);
    EXPECT_EQ(summary.best_eval_epoch, static_cast<int>(expected[0]));
  };
  check(s, 4);
  if (s.best_eval_epoch == 4) {
    EXPECT_EQ(learn::Policy::load(best_file).fingerprint(), learn::Policy::load(o.out / "policy.pt").fingerprint());
  }
  // Resumed, the comparison goes on from the file's evaluation, over all eight epochs.
  o.resume = true;
  c.epochs = 8;
  check(train_skills(c, small_room(), o), 8);

  // A damaged one does not block a resume: the next evaluation writes it again.
  const std::filesystem::path kept = o.out / "kept_best.pt";
  std::filesystem::copy_file(best_file, kept);
  { std::ofstream(best_file) << "not a policy"; }
  c.epochs = 9;
  const TrainSummary after_damage = train_skills(c, small_room(), o);
  EXPECT_EQ(after_damage.best_eval_epoch, 9);
  EXPECT_EQ(learn::Policy::load(best_file).fingerprint(), learn::Policy::load(o.out / "policy.pt").fingerprint());

  // It is a policy like policy.pt: a fine-tuning run starts from it, also in its own
  // folder, and a fresh run without evaluations leaves no previous run's best behind.
  std::filesystem::copy_file(kept, best_file, std::filesystem::copy_options::overwrite_existing);
  TrainOptions tune = o;
  tune.resume = false;
  tune.init_policy = best_file;
  const TrainSummary tuned = train_skills(testing::tiny_training(1), small_room(), tune);
  EXPECT_EQ(tuned.epochs_done, 1);
  EXPECT_EQ(tuned.best_eval_epoch, 0);
  EXPECT_FALSE(std::filesystem::exists(best_file)) << "a previous run's best is not this run's";
  std::filesystem::remove_all(o.out);
}

TEST(SkillTrainer, ResumeWithoutOrWithAForeignCheckpointIsAnError) {
  TrainOptions o;
  o.out = fresh_dir("foreign");
  o.progress = false;
  o.resume = true;
  testing::expect_input_error([&] { (void)train_skills(tiny(1), small_room(), o); }, (o.out / "checkpoint").string(),
                              "file", "no checkpoint");
  const std::string ckpt = (generation(o.out, 1) / "state.pt").string();
  o.resume = false;
  (void)train_skills(tiny(1), small_room(), o);
  TrainingConfig other = tiny(2);
  other.sac.network.hidden = 32;  // another architecture
  o.resume = true;
  testing::expect_input_error([&] { (void)train_skills(other, small_room(), o); }, ckpt, "hidden", "hidden 32");
  std::filesystem::remove_all(o.out);
}

}  // namespace
}  // namespace hrlnav
