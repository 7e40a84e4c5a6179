// hrlnav.make_agent: any agent the command line takes (DWA, a fixed skill, the
// hierarchy, behind a deployment profile), acting on the flat observations of NavEnv.
#include <algorithm>
#include <optional>

#include "bindings.hpp"
#include "conversions.hpp"
#include "hrlnav/agents/deployment_layers.hpp"
#include "hrlnav/deploy/deployment_profile.hpp"

namespace hrlnav::python {

namespace {

class PyAgent {
 public:
  PyAgent(const std::string& spec, const std::optional<std::string>& scenario, const std::string& deploy,
          const std::vector<std::string>& settings, const std::vector<std::string>& map_path) {
    const DeploymentProfile profile = load_deployment_profile(deploy, settings);
    if (profile.route) {
      throw std::invalid_argument(
          "make_agent: the route guide needs the map, which an agent alone does not have; "
          "pass the profile to hrlnav.evaluate instead");
    }
    AgentContext context;
    if (scenario) {
      const Scenario s = scenario_from(*scenario, map_path);
      context = {s.env.robot, s.env.lidar};
    }
    context.robot = deployed_robot(context.robot, profile);
    rays_ = context.lidar.rays;
    agent_ = make_deployed_agent(spec, context, profile);
  }

  std::string spec() const { return agent_->spec(); }
  void reset(std::uint64_t seed) { agent_->reset(seed); }

  py::array_t<double> act(const py::array_t<float, py::array::c_style | py::array::forcecast>& observation) {
    const Observation obs = observation_from_flat(observation, rays_);
    Twist t;
    {
      py::gil_scoped_release release;
      t = agent_->act(obs);
    }
    py::array_t<double> out(2);
    out.mutable_data()[0] = t.v;
    out.mutable_data()[1] = t.w;
    return out;
  }

  std::optional<py::dict> explanation() const {
    const std::optional<Explanation> e = agent_->explanation();
    if (!e) return std::nullopt;
    py::dict d;
    for (std::size_t i = 0; i < e->names.size() && i < e->values.size(); ++i) d[py::str(e->names[i])] = e->values[i];
    return d;
  }

 private:
  int rays_ = 0;
  std::unique_ptr<Agent> agent_;
};

}  // namespace

void bind_agents(py::module_& m) {
  py::class_<PyAgent>(m, "Agent", "A navigation agent: act(observation) -> (v, w), with its explanation.")
      .def("reset", &PyAgent::reset, py::arg("seed") = 0, "Called at the start of every episode.")
      .def("act", &PyAgent::act, py::arg("observation"), "(v, w) for a flat observation as NavEnv returns it.")
      .def("explanation", &PyAgent::explanation,
           "Why it acted as it did on the last act(): the skill vector by name for learned agents, else None.")
      .def_property_readonly("spec", &PyAgent::spec);
  m.def(
      "make_agent",
      [](const std::string& spec, const std::optional<std::string>& scenario, const std::string& deploy,
         const std::vector<std::string>& settings,
         const std::vector<std::string>& map_path) { return PyAgent(spec, scenario, deploy, settings, map_path); },
      py::arg("spec"), py::arg("scenario") = py::none(), py::arg("deploy") = "none",
      py::arg("settings") = std::vector<std::string>{}, py::arg("map_path") = std::vector<std::string>{},
      R"(An agent from its spec, as `hrlnav eval --agent` takes it: idle, random, straight,
dwa[:key=value,...], skill:POLICY.pt:SKILL, hrl:HIGH.pt[:LOW.pt]. `scenario` gives the robot
and sensor it is made for (default: the paper's); `deploy` and `settings` put it behind the
layers of a deployment profile (none, full or a YAML file; LAYER.KEY=VALUE changes).)");
  m.def(
      "skill", [](const py::handle& skill) { return skill_from(skill); }, py::arg("skill"),
      "The five weights (crash, progress, forward, rotation, discomfort) of a named skill or of five weights.");
  m.attr("SKILL_NAMES") = py::cast(std::vector<std::string>(kSkillNames.begin(), kSkillNames.end()));
}

}  // namespace hrlnav::python
