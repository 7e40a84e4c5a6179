#include "hrlnav/eval/evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include <boost/math/distributions/students_t.hpp>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/progress.hpp"
#include "hrlnav/core/thread_pool.hpp"

namespace hrlnav {

namespace {

/// Gap between the robot's body rectangle and a disc.
double body_gap(const Pose2& robot, const Rect& body, const Circle& c) {
  return distance_to_rect(robot.inverse_transform(c.center), body) - c.radius;
}

/// Shortest range to the left plus shortest to the right (rays 45-135 degrees off
/// the heading on either side): how wide the free space the robot is in.
double passage_width(const Lidar& lidar, const std::vector<float>& scan) {
  double left = std::numeric_limits<double>::infinity(), right = left;
  for (int i = 0; i < static_cast<int>(scan.size()); ++i) {
    const double a = lidar.angle(i);
    const double side = std::abs(std::sin(a));
    if (side < std::sin(std::numbers::pi / 4)) continue;
    (a > 0 ? left : right) = std::min(a > 0 ? left : right, static_cast<double>(scan[static_cast<std::size_t>(i)]));
  }
  return left + right;
}

EpisodeRecord run_recorded(const NavEnv& prototype, const Agent& agent_prototype, int k, const EvalOptions& options) {
  EpisodeRecord rec;
  rec.episode = k;
  NavEnv env(prototype);
  const std::unique_ptr<Agent> agent = agent_prototype.clone();
  bool inside_personal_space = false;
  double min_gap = std::numeric_limits<double>::infinity();
  const Rect& body = env.config().robot.body;
  const double dt = env.config().robot.dt;
  double min_range = std::numeric_limits<double>::infinity();
  double turn_sum = 0.0, alignment_sum = 0.0;
  const StepObserver observer = [&](const NavEnv& e, const StepResult* last) {
    rec.trajectory.push_back(e.pose());
    PoseContext ctx;
    ctx.clearance_m = std::numeric_limits<double>::infinity();
    for (const float r : e.observation().scan) ctx.clearance_m = std::min(ctx.clearance_m, static_cast<double>(r));
    min_range = std::min(min_range, ctx.clearance_m);
    ctx.passage_width_m = passage_width(e.lidar(), e.observation().scan);
    ctx.goal_distance_m = distance(e.pose().position(), e.goal());
    if (last != nullptr) {
      turn_sum += std::abs(last->observation.velocity.w);
      alignment_sum += std::cos(last->observation.goal_angle);
      if (last->info.discomfort) rec.discomfort_time_s += dt;
      if (last->info.crash) {
        const Twist applied = last->observation.velocity;
        rec.collision_while_stopped = std::abs(applied.v) < 0.01 && std::abs(applied.w) < 0.01;
        rec.collision_with_pedestrian = last->info.crash_with_pedestrian;
      }
      if (auto ex = agent->explanation()) rec.explanations.push_back(ex->values);
    }
    if (const Population* pop = e.population()) {
      double gap = std::numeric_limits<double>::infinity();
      for (const Circle& b : pop->bodies()) gap = std::min(gap, body_gap(e.pose(), body, b));
      min_gap = std::min(min_gap, gap);
      if (std::isfinite(gap)) ctx.pedestrian_gap_m = gap;
      const bool inside = gap < options.personal_space_m;
      if (inside && !inside_personal_space) ++rec.personal_space_intrusions;
      inside_personal_space = inside;
    }
    rec.context.push_back(ctx);
  };
  rec.result =
      run_episode(env, *agent, derive_seed(options.seed, 0, static_cast<std::uint64_t>(k)), observer, options.route);
  rec.min_pedestrian_distance_m = std::isfinite(min_gap) ? min_gap : -1.0;
  rec.min_clearance_m = std::isfinite(min_range) ? min_range : -1.0;
  rec.mean_abs_turn_rad_s = rec.result.steps > 0 ? turn_sum / rec.result.steps : 0.0;
  rec.goal_alignment = rec.result.steps > 0 ? alignment_sum / rec.result.steps : 0.0;
  return rec;
}

/// Two-sided 95 % quantile of Student's t with `dof` degrees of freedom.
double t95(int dof) {
  if (dof < 1) return 0.0;
  const boost::math::students_t t(static_cast<double>(dof));
  return boost::math::quantile(boost::math::complement(t, 0.025));
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

nlohmann::json to_json(const Rate& r) { return {{"value", r.value}, {"ci95", {r.lo, r.hi}}}; }
nlohmann::json to_json(const Stat& s) { return {{"n", s.n}, {"mean", s.mean}, {"std", s.std}, {"ci95", s.ci95}}; }

}  // namespace

EvalRun evaluate(const Scenario& scenario, const Agent& agent, const EvalOptions& options) {
  if (options.episodes < 1) throw std::invalid_argument("evaluate: episodes must be >= 1");
  EvalRun run;
  run.agent = agent.spec();
  run.scenario = scenario.name;
  run.scenario_source = scenario.source;
  run.max_steps = scenario.env.max_steps;
  run.options = options;
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count)
    throw std::invalid_argument("evaluate: shard_index must be in [0, shard_count)");
  std::vector<int> mine;
  for (int k = options.shard_index; k < options.episodes; k += options.shard_count) mine.push_back(k);
  run.episodes.resize(mine.size());
  const NavEnv prototype = scenario.make_env();
  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress("eval " + scenario.name + " " + agent.spec(), static_cast<long>(mine.size()), "episodes",
                        options.progress ? stderr : nullptr);
  ThreadPool pool(std::max(1, options.jobs));
  pool.parallel_for(static_cast<int>(mine.size()), [&](int i) {
    run.episodes[static_cast<std::size_t>(i)] =
        run_recorded(prototype, agent, mine[static_cast<std::size_t>(i)], options);
    progress.advance();
  });
  progress.finish();
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // Names come from a fresh copy: explanation() describes the last act().
  std::unique_ptr<Agent> probe = agent.clone();
  NavEnv env(prototype);
  probe->reset(0);
  probe->act(env.reset(derive_seed(options.seed, 0, 0)));
  if (auto ex = probe->explanation()) {
    run.explanation_names = ex->names;
    run.explanation_range = ex->range;
  }
  if (options.route) run.layers.push_back(route_guide_report(*options.route));
  for (LayerReport& l : layer_reports(*probe)) run.layers.push_back(std::move(l));
  return run;
}

Rate wilson_interval(int k, int n) {
  if (n <= 0) return {};
  const double z = 1.959963984540054;
  const double p = static_cast<double>(k) / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
  // At k = 0 or k = n the bound is p itself; rounding must not put it on the wrong side.
  return {p, std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

Stat describe(const std::vector<double>& xs) {
  Stat s;
  s.n = static_cast<int>(xs.size());
  if (xs.empty()) return s;
  double sum = 0.0;
  for (const double x : xs) sum += x;
  s.mean = sum / s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (const double x : xs) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
    s.ci95 = t95(s.n - 1) * s.std / std::sqrt(static_cast<double>(s.n));
  }
  return s;
}

EvalSummary summarize(const EvalRun& run) {
  EvalSummary s;
  s.episodes = static_cast<int>(run.episodes.size());
  int counts[3] = {0, 0, 0};
  int hit_while_stopped = 0;
  int hit_pedestrian = 0;
  std::vector<double> times;
  std::vector<double> paths;
  std::vector<double> gaps;
  std::vector<double> intrusions;
  std::vector<double> discomfort;
  std::vector<double> clearance;
  std::vector<double> turning, alignment;
  std::vector<std::vector<double>> expl(run.explanation_names.size());
  for (const EpisodeRecord& e : run.episodes) {
    ++counts[static_cast<int>(e.result.outcome)];
    hit_while_stopped += e.collision_while_stopped ? 1 : 0;
    hit_pedestrian += e.collision_with_pedestrian ? 1 : 0;
    if (e.result.outcome == Outcome::kSuccess) {
      times.push_back(e.result.time_s);
      paths.push_back(e.result.path_length_m);
    }
    if (e.min_pedestrian_distance_m >= -0.5) gaps.push_back(e.min_pedestrian_distance_m);
    intrusions.push_back(e.personal_space_intrusions);
    discomfort.push_back(e.discomfort_time_s);
    if (e.min_clearance_m >= 0) clearance.push_back(e.min_clearance_m);
    turning.push_back(e.mean_abs_turn_rad_s);
    alignment.push_back(e.goal_alignment);
    for (const auto& step : e.explanations) {
      for (std::size_t i = 0; i < expl.size() && i < step.size(); ++i) expl[i].push_back(step[i]);
    }
  }
  s.success = wilson_interval(counts[0], s.episodes);
  s.collision = wilson_interval(counts[1], s.episodes);
  s.timeout = wilson_interval(counts[2], s.episodes);
  s.collision_while_stopped = wilson_interval(hit_while_stopped, s.episodes);
  s.collision_with_pedestrian = wilson_interval(hit_pedestrian, s.episodes);
  s.time_s = describe(times);
  s.path_length_m = describe(paths);
  s.min_pedestrian_distance_m = describe(gaps);
  s.personal_space_intrusions = describe(intrusions);
  s.discomfort_time_s = describe(discomfort);
  s.min_clearance_m = describe(clearance);
  s.mean_abs_turn_rad_s = describe(turning);
  s.goal_alignment = describe(alignment);
  for (const auto& v : expl) s.explanation.push_back(describe(v));
  if (run.explanation_range) {
    const auto [low, high] = *run.explanation_range;
    const double near = 0.01 * (high - low);
    for (const auto& v : expl) {
      const auto pinned =
          std::count_if(v.begin(), v.end(), [&](double x) { return x <= low + near || x >= high - near; });
      s.explanation_at_bound.push_back(v.empty() ? 0.0 : static_cast<double>(pinned) / static_cast<double>(v.size()));
    }
  }
  return s;
}

std::string summary_json(const EvalRun& run, const EvalSummary& s) {
  nlohmann::json j;
  j["agent"] = run.agent;
  j["scenario"] = run.scenario;
  j["scenario_source"] = run.scenario_source;
  j["max_steps"] = run.max_steps;
  j["episodes"] = s.episodes;
  j["seed"] = run.options.seed;
  j["jobs"] = run.options.jobs;
  // Each layer under its own name: its settings, and each counter as a share of all
  // steps or per episode; "layers" lists them in the order they stack.
  double steps = 0.0;
  for (const EpisodeRecord& e : run.episodes) steps += e.result.steps;
  const double episodes = static_cast<double>(run.episodes.size());
  j["layers"] = nlohmann::json::array();
  for (const LayerReport& layer : run.layers) {
    nlohmann::json l = {{"label", layer.label}};
    for (const auto& [key, value] : layer.settings) l[key] = value;
    for (const LayerCounter& c : layer.counters) {
      double total = 0.0;
      for (const EpisodeRecord& e : run.episodes) total += e.result.count(c.name);
      const double per = c.counts_steps ? steps : episodes;
      l[c.summary_key] = per > 0.0 ? total / per : 0.0;
    }
    j["layers"].push_back(layer.name);
    j[layer.name] = l;
  }
  j["wall_time_s"] = run.wall_time_s;
  j["success_rate"] = to_json(s.success);
  j["collision_rate"] = to_json(s.collision);
  j["collision_while_stopped_rate"] = to_json(s.collision_while_stopped);
  j["collision_with_pedestrian_rate"] = to_json(s.collision_with_pedestrian);
  j["timeout_rate"] = to_json(s.timeout);
  j["time_to_goal_s"] = to_json(s.time_s);
  j["path_length_m"] = to_json(s.path_length_m);
  j["min_pedestrian_distance_m"] = to_json(s.min_pedestrian_distance_m);
  j["personal_space_intrusions"] = to_json(s.personal_space_intrusions);
  j["personal_space_m"] = run.options.personal_space_m;
  j["discomfort_time_s"] = to_json(s.discomfort_time_s);
  j["min_clearance_m"] = to_json(s.min_clearance_m);
  j["mean_abs_turn_rad_s"] = to_json(s.mean_abs_turn_rad_s);
  j["goal_alignment"] = to_json(s.goal_alignment);
  if (!run.explanation_names.empty()) {
    nlohmann::json e = nlohmann::json::object();
    for (std::size_t i = 0; i < run.explanation_names.size() && i < s.explanation.size(); ++i) {
      e[run.explanation_names[i]] = to_json(s.explanation[i]);
      if (i < s.explanation_at_bound.size()) e[run.explanation_names[i]]["at_bound_share"] = s.explanation_at_bound[i];
    }
    j["explanation"] = e;
    if (run.explanation_range) j["explanation_range"] = {run.explanation_range->first, run.explanation_range->second};
  }
  return j.dump(2) + "\n";
}

void write_eval(const EvalRun& run, const EvalSummary& summary, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream ep;
  ep.precision(10);
  // The layers' counters follow the fixed columns, one column each.
  std::vector<std::string> counters;
  for (const LayerReport& layer : run.layers) {
    for (const LayerCounter& c : layer.counters) counters.push_back(c.name);
  }
  ep << "episode,seed,outcome,steps,time_s,path_length_m,collisions,min_pedestrian_distance_m,"
        "personal_space_intrusions,discomfort_time_s,min_clearance_m,mean_abs_turn_rad_s,goal_alignment,"
        "collision_while_stopped,collision_with_pedestrian";
  for (const std::string& c : counters) ep << ',' << c;
  ep << '\n';
  for (const EpisodeRecord& e : run.episodes) {
    ep << e.episode << ',' << e.result.seed << ',' << to_string(e.result.outcome) << ',' << e.result.steps << ','
       << e.result.time_s << ',' << e.result.path_length_m << ',' << e.result.collisions << ','
       << e.min_pedestrian_distance_m << ',' << e.personal_space_intrusions << ',' << e.discomfort_time_s << ','
       << e.min_clearance_m << ',' << e.mean_abs_turn_rad_s << ',' << e.goal_alignment << ','
       << (e.collision_while_stopped ? 1 : 0) << ',' << (e.collision_with_pedestrian ? 1 : 0);
    for (const std::string& c : counters) ep << ',' << e.result.count(c);
    ep << '\n';
  }
  write_file_atomically(dir / "episodes.csv", ep.str());

  std::ostringstream tr;
  tr.precision(8);
  tr << "episode,step,x,y,theta,clearance_m,passage_width_m,pedestrian_gap_m,goal_distance_m\n";
  for (const EpisodeRecord& e : run.episodes) {
    for (std::size_t i = 0; i < e.trajectory.size(); ++i) {
      const PoseContext c = i < e.context.size() ? e.context[i] : PoseContext{};
      tr << e.episode << ',' << i << ',' << e.trajectory[i].x << ',' << e.trajectory[i].y << ','
         << e.trajectory[i].theta << ',' << c.clearance_m << ',' << c.passage_width_m << ',' << c.pedestrian_gap_m
         << ',' << c.goal_distance_m << '\n';
    }
  }
  write_file_atomically(dir / "trajectories.csv", tr.str());

  if (!run.explanation_names.empty()) {
    std::ostringstream ex;
    ex.precision(8);
    ex << "episode,step";
    for (const std::string& n : run.explanation_names) ex << ',' << csv_escape(n);
    ex << '\n';
    for (const EpisodeRecord& e : run.episodes) {
      for (std::size_t i = 0; i < e.explanations.size(); ++i) {
        ex << e.episode << ',' << i + 1;
        for (const double v : e.explanations[i]) ex << ',' << v;
        ex << '\n';
      }
    }
    write_file_atomically(dir / "explanations.csv", ex.str());
  }
  write_file_atomically(dir / "summary.json", summary_json(run, summary));
}

}  // namespace hrlnav
