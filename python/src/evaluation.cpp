// hrlnav.evaluate: `hrlnav eval` from Python, the summary as summary.json has it and
// the episodes as episodes.csv has them (same seeds, same numbers).
#include <algorithm>

#include "bindings.hpp"
#include "conversions.hpp"
#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/deploy/deployment_profile.hpp"
#include "hrlnav/eval/evaluation.hpp"

namespace hrlnav::python {

namespace {

py::dict episode_dict(const EpisodeRecord& e, bool trajectory) {
  py::dict d;
  d["episode"] = e.episode;
  d["seed"] = e.result.seed;
  d["outcome"] = to_string(e.result.outcome);
  d["steps"] = e.result.steps;
  d["time_s"] = e.result.time_s;
  d["path_length_m"] = e.result.path_length_m;
  d["collisions"] = e.result.collisions;
  d["min_pedestrian_distance_m"] = e.min_pedestrian_distance_m;
  d["personal_space_intrusions"] = e.personal_space_intrusions;
  d["discomfort_time_s"] = e.discomfort_time_s;
  d["min_clearance_m"] = e.min_clearance_m;
  d["mean_abs_turn_rad_s"] = e.mean_abs_turn_rad_s;
  d["goal_alignment"] = e.goal_alignment;
  d["collision_while_stopped"] = e.collision_while_stopped;
  d["collision_with_pedestrian"] = e.collision_with_pedestrian;
  for (const LayerReport& layer : e.result.layers) {
    for (const LayerCounter& c : layer.counters) d[py::str(c.name)] = c.value;
  }
  if (trajectory) {
    py::array_t<double> poses({static_cast<py::ssize_t>(e.trajectory.size()), py::ssize_t{3}});
    auto p = poses.mutable_unchecked<2>();
    for (std::size_t i = 0; i < e.trajectory.size(); ++i) {
      const auto k = static_cast<py::ssize_t>(i);
      p(k, 0) = e.trajectory[i].x;
      p(k, 1) = e.trajectory[i].y;
      p(k, 2) = e.trajectory[i].theta;
    }
    d["trajectory"] = poses;
  }
  return d;
}

py::dict evaluate_agent(const std::string& agent_spec, const std::string& scenario_name, int episodes,
                        std::uint64_t seed, int jobs, const std::string& deploy,
                        const std::vector<std::string>& settings, const std::vector<std::string>& map_path,
                        bool trajectories, const std::optional<std::string>& crowd) {
  if (episodes < 1) throw std::invalid_argument("evaluate: episodes must be at least 1");
  if (jobs < 1) throw std::invalid_argument("evaluate: jobs must be at least 1");
  const DeploymentProfile profile = load_deployment_profile(deploy, settings);
  Scenario scenario = scenario_from(scenario_name, map_path, crowd);
  scenario.env.robot = deployed_robot(scenario.env.robot, profile);
  const std::unique_ptr<Agent> agent =
      make_deployed_agent(agent_spec, {scenario.env.robot, scenario.env.lidar}, profile);
  EvalOptions options;
  options.episodes = episodes;
  options.seed = seed;
  options.jobs = std::min(episodes, jobs);
  options.progress = false;
  options.route = profile.route;
  EvalRun run;
  std::string summary;
  {
    py::gil_scoped_release release;
    run = evaluate(scenario, *agent, options);
    summary = summary_json(run, summarize(run));
  }
  py::list list;
  for (const EpisodeRecord& e : run.episodes) list.append(episode_dict(e, trajectories));
  py::dict out;
  out["summary"] = py::module_::import("json").attr("loads")(summary);
  out["episodes"] = list;
  return out;
}

}  // namespace

void bind_evaluation(py::module_& m) {
  m.def("evaluate", &evaluate_agent, py::arg("agent"), py::arg("scenario") = "mall", py::arg("episodes") = 100,
        py::arg("seed") = 0, py::arg("jobs") = 1, py::arg("deploy") = "none",
        py::arg("settings") = std::vector<std::string>{}, py::arg("map_path") = std::vector<std::string>{},
        py::arg("trajectories") = false, py::arg("crowd") = py::none(),
        R"(Evaluates an agent spec in a scenario as `hrlnav eval` does: {"summary": the summary.json
dict, "episodes": one dict per episode with the episodes.csv columns (and its poses with
trajectories=True)}; `crowd` steers the people with another model (orca, social-force, learned:POLICY.pt). Episode k is seeded derive_seed(seed, 0, k), identical for any jobs.)");
}

}  // namespace hrlnav::python
