#include "hrlnav/report/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "../eval/explaining_agent.hpp"
#include "hrlnav/agents/back_up_recovery.hpp"
#include "hrlnav/agents/rotation_shim.hpp"
#include "hrlnav/agents/safety_shield.hpp"
#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/eval/evaluation.hpp"

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

fs::path eval_to(const std::string& scenario, const Agent& agent, const std::string& name) {
  EvalOptions o;
  o.episodes = 3;
  o.progress = false;
  const EvalRun run = evaluate(resolve_scenario(scenario), agent, o);
  const fs::path dir = fs::temp_directory_path() / "hrlnav_report_test" / name;
  fs::remove_all(dir);
  write_eval(run, summarize(run), dir);
  return dir;
}

TEST(Report, FiguresTableOverlaysAndExplanations) {
  const testing::ExplainingAgent explaining;
  const IdleAgent idle;
  std::vector<EvalData> runs;
  runs.push_back(load_eval_dir(eval_to("mall", explaining, "mall_explaining")));
  runs.push_back(load_eval_dir(eval_to("building", explaining, "building_explaining")));
  runs.push_back(load_eval_dir(eval_to("mall", StraightAgent{RobotConfig{}}, "mall_straight")));
  EXPECT_EQ(runs[0].explanation_names.size(), 5U);
  EXPECT_EQ(runs[0].trajectories.size(), 3U);
  EXPECT_EQ(runs[2].explanation_names.size(), 0U);
  const fs::path out = fs::temp_directory_path() / "hrlnav_report_test" / "report";
  fs::remove_all(out);
  const ReportFiles files = make_report(runs, out);
  for (const char* f :
       {"fig7_metrics.png", "results.md", "trajectories_mall_explaining.png", "trajectories_building_explaining.png",
        "trajectories_mall_straight.png", "fig8_explanations_explaining.png", "fig9_mall_explaining.png",
        "fig9_building_explaining.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 100U) << f;
  }
  EXPECT_FALSE(fs::exists(out / "fig8_explanations_straight.png"));  // straight does not explain
  const std::string md = read_file(out / "results.md");
  EXPECT_NE(md.find("| mall | explaining | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| building | explaining | 3 |"), std::string::npos);
  // Straight drives into things: none of its crashes comes with the robot standing.
  EXPECT_NE(md.find("| mall | straight | 3 | 0 [0, 56] | 100 [44, 100] | 0 |"), std::string::npos) << md;
  // The explanation table: one row per explaining run, the share at a bound in brackets;
  // the progress value never changes (0.1) and is never at a bound.
  EXPECT_NE(md.find("| scenario | agent | crash | progress | forward | rotation | discomfort |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| mall | explaining | 0."), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.100 ± 0.000 (0 %) |"), std::string::npos) << md;
  ASSERT_EQ(runs[0].explanation_stats.size(), 5U);
  for (const auto& stat : runs[0].explanation_stats) {
    if (stat.name == "progress") EXPECT_DOUBLE_EQ(stat.at_bound_share, 0.0);
    if (stat.name == "progress") EXPECT_DOUBLE_EQ(stat.mean, 0.1);
  }
  EXPECT_EQ(files.written.size(), 8U);
}

TEST(Report, AnExplanationThatNeverChangesGetsNoExplanationFigures) {
  const testing::ExplainingAgent constant(true);
  const std::vector<EvalData> runs = {load_eval_dir(eval_to("mall", constant, "mall_constant"))};
  ASSERT_EQ(runs[0].explanation_names.size(), 5U);
  const fs::path out = fs::temp_directory_path() / "hrlnav_report_test" / "report_constant";
  fs::remove_all(out);
  (void)make_report(runs, out);
  EXPECT_TRUE(fs::exists(out / "fig7_metrics.png"));
  EXPECT_FALSE(fs::exists(out / "fig8_explanations_constant.png"));
  EXPECT_FALSE(fs::exists(out / "fig9_mall_constant.png"));
}

TEST(Report, AShieldedRunIsLabelledApart) {
  const ShieldedAgent shielded(std::make_unique<StraightAgent>(RobotConfig{}), {}, {});
  const std::vector<EvalData> runs = {load_eval_dir(eval_to("mall", shielded, "mall_straight_shield"))};
  EXPECT_EQ(runs[0].agent, "straight+shield");
  EXPECT_EQ(runs[0].collision_while_stopped.n, 3);
  EXPECT_EQ(runs[0].collision_with_pedestrian.n, 3);
  const fs::path out = fs::temp_directory_path() / "hrlnav_report_test" / "report_shield";
  fs::remove_all(out);
  (void)make_report(runs, out);
  EXPECT_NE(read_file(out / "results.md").find("| mall | straight+shield | 3 |"), std::string::npos);
  // A shield whose margin grows with the scan noise is labelled apart.
  const ShieldedAgent noise_aware(std::make_unique<StraightAgent>(RobotConfig{}), {.noise_margin_factor = 3.0}, {});
  EXPECT_EQ(load_eval_dir(eval_to("mall", noise_aware, "mall_straight_shield_noise")).agent, "straight+shield+noise");
}

TEST(Report, ARunBehindARotationShimAndAShieldIsLabelledSo) {
  const AgentContext context;
  const ShieldedAgent agent(std::make_unique<RotationShimAgent>(std::make_unique<StraightAgent>(RobotConfig{}),
                                                                RotationShimConfig{}, context),
                            {}, context);
  const std::vector<EvalData> runs = {load_eval_dir(eval_to("mall", agent, "mall_straight_shim_shield"))};
  EXPECT_EQ(runs[0].agent, "straight+shim+shield");  // in the order the layers stack
  // With the back-up recovery round it (a base that may back up).
  AgentContext reversing;
  reversing.robot.reverse_max = 0.2;
  const BackUpRecoveryAgent recovering(agent.clone(), BackUpConfig{}, reversing);
  EXPECT_EQ(load_eval_dir(eval_to("mall", recovering, "mall_straight_all_layers")).agent,
            "straight+shim+shield+backup");
  const BackUpRecoveryAgent patient(agent.clone(), BackUpConfig{.people_wait_s = 4.0}, reversing);
  const fs::path dir = eval_to("mall", patient, "mall_straight_all_layers_wait");
  EXPECT_EQ(load_eval_dir(dir).agent, "straight+shim+shield+backup+wait");
  // A summary written before the layers described themselves (fixed keys, null when
  // absent, no labels) is labelled the same.
  nlohmann::json j = nlohmann::json::parse(read_file(dir / "summary.json"));
  for (const auto& name : j.at("layers")) j.at(name.get<std::string>()).erase("label");
  j.erase("layers");
  j["route_guide"] = nullptr;
  write_file_atomically(dir / "summary.json", j.dump(2));
  EXPECT_EQ(load_eval_dir(dir).agent, "straight+shim+shield+backup+wait");
}

TEST(Report, AgentLabelsKeepTheSpecButShortenFiles) {
  EXPECT_EQ(agent_label("dwa"), "dwa");
  EXPECT_EQ(agent_label("dwa:horizon=2.5,samples=6"), "dwa:horizon=2.5,samples=6");
  EXPECT_EQ(agent_label("skill:models/skills.pt:goal-oriented"), "skill:skills:goal-oriented");
  EXPECT_EQ(agent_label("skill:/tmp/run/policy.pt:w=0.1,0.2,0,0,0"), "skill:policy:w=0.1,0.2,0,0,0");
  EXPECT_EQ(agent_label("hrl:models/high.pt:models/skills.pt"), "hrl:high:skills");
  EXPECT_EQ(agent_label("hrl:high.pt"), "hrl:high");
}

TEST(Report, BadEvaluationFoldersNameTheFile) {
  const fs::path dir = fs::temp_directory_path() / "hrlnav_report_test" / "bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(load_eval_dir(dir), InputError);  // no summary.json
  write_file_atomically(dir / "summary.json", "{ not json");
  try {
    load_eval_dir(dir);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos);
  }
  const fs::path good = eval_to("mall", IdleAgent{}, "good");
  // Truncate a row of episodes.csv: the error names the file and the line.
  std::string csv = read_file(good / "episodes.csv");
  csv = csv.substr(0, csv.rfind(',')) + "\n";
  write_file_atomically(good / "episodes.csv", csv);
  try {
    load_eval_dir(good);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.source().find("episodes.csv"), std::string::npos);
    EXPECT_NE(e.field().find("line"), std::string::npos) << e.what();
  }
  // A malformed surroundings column in trajectories.csv: named with its line.
  const fs::path again = eval_to("mall", IdleAgent{}, "bad_context");
  std::string tr = read_file(again / "trajectories.csv");
  const std::size_t row2 = tr.find('\n') + 1;
  const std::size_t last_comma = tr.rfind(',', tr.find('\n', row2));
  tr = tr.substr(0, last_comma + 1) + "far" + tr.substr(tr.find('\n', row2));
  write_file_atomically(again / "trajectories.csv", tr);
  try {
    load_eval_dir(again);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.source().find("trajectories.csv"), std::string::npos);
    EXPECT_NE(e.field().find("goal_distance_m (line 2)"), std::string::npos) << e.what();
  }
}

/// Loads the evaluation folder after `edit` rewrote one of its files, expecting an
/// InputError naming that file and a field containing `field`.
void expect_refused(const std::string& name, const std::string& file,
                    const std::function<std::string(std::string)>& edit, const std::string& field) {
  const testing::ExplainingAgent explaining;
  const fs::path dir = eval_to("mall", explaining, name);
  write_file_atomically(dir / file, edit(read_file(dir / file)));
  try {
    load_eval_dir(dir);
    ADD_FAILURE() << name << ": accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.source().find(file), std::string::npos) << e.what();
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
  }
}

/// `csv` with field `column` of its second line (the first row) replaced by `value`.
std::string with_field(const std::string& csv, std::size_t column, const std::string& value) {
  const std::size_t row = csv.find('\n') + 1;
  std::size_t begin = row;
  for (std::size_t c = 0; c < column; ++c) begin = csv.find(',', begin) + 1;
  const std::size_t end = csv.find_first_of(",\n", begin);
  return csv.substr(0, begin) + value + csv.substr(end);
}

/// `json` with `edit` applied to its parsed form.
std::string with_json(const std::string& json, const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = nlohmann::json::parse(json);
  edit(j);
  return j.dump(2);
}

TEST(Report, ImpossibleValuesAreRefusedWithFileRowAndColumn) {
  // A weight of inf (the axis loop once hung on it), and a table without weights.
  expect_refused(
      "inf_weight", "explanations.csv", [](const std::string& csv) { return with_field(csv, 2, "inf"); }, "(line 2)");
  expect_refused(
      "one_column", "explanations.csv", [](const std::string&) { return std::string("episode\n0\n"); }, "header");
  expect_refused(
      "banana", "episodes.csv", [](const std::string& csv) { return with_field(csv, 2, "banana"); },
      "outcome (line 2)");
  expect_refused(
      "rate_above_one", "summary.json",
      [](const std::string& json) {
        return with_json(json, [](nlohmann::json& j) { j["success_rate"]["value"] = 1.5; });
      },
      "success_rate");
  expect_refused(
      "negative_episodes", "summary.json",
      [](const std::string& json) { return with_json(json, [](nlohmann::json& j) { j["episodes"] = -3; }); },
      "episodes");
}

}  // namespace
}  // namespace hrlnav
