// hrlnav render --scenario WORLD|FILE.yaml | --world indoor|outdoor|rooms|mixed|MAP.yaml --seed S --out frame.png
#include <fmt/core.h>

#include <algorithm>

#include "commands.hpp"
#include "hrlnav/render/scene_renderer.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "option_checks.hpp"
#include "world_spec.hpp"

namespace hrlnav::cli {

void add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render one frame of a world to PNG");
  struct Args {
    std::string scenario;
    MapSearchPath map_path;
    std::string world = "indoor";
    std::uint64_t seed = 0;
    std::string out = "frame.png";
    double scale = 0.0;
    int steps = 0;
    std::vector<double> command{0.3, 0.0};
  };
  auto args = std::make_shared<Args>();
  auto* scenario = cmd->add_option("--scenario", args->scenario,
                                   "a built-in world, training, or a scenario YAML, as for sim (with its people)");
  cmd->add_option("--map-path", args->map_path, "folder where a scenario's map file is looked for (as for sim)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--world", args->world, "without --scenario: indoor, outdoor, rooms, mixed or a map_server YAML file")
      ->excludes(scenario)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "episode seed")->check(seed_check())->capture_default_str();
  cmd->add_option("--out", args->out, "output PNG")->check(output_file())->capture_default_str();
  cmd->add_option("--scale", args->scale, "pixels per metre (default: fit about 1000 px)")->check(positive_finite());
  cmd->add_option("--steps", args->steps, "drive this many steps with --cmd before drawing")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--cmd", args->command, "constant command v,w for --steps")->delimiter(',')->expected(2);
  cmd->callback([args] {
    NavEnv env = args->scenario.empty() ? NavEnv(config_for_world(args->world))
                                        : resolve_scenario(args->scenario, args->map_path).make_env();
    env.reset(args->seed);
    for (int i = 0; i < args->steps && !env.episode_over(); ++i) env.step({args->command[0], args->command[1]});
    RenderOptions options;
    const GridGeometry& g = env.world().map->geometry();
    options.pixels_per_metre = args->scale > 0.0 ? args->scale : fit_pixels_per_metre(g, 1000.0);
    render_png(scene_of(env), options, args->out);
    fmt::print("wrote {} (start ({:.2f}, {:.2f}), goal ({:.2f}, {:.2f}), {} steps)\n", args->out, env.trail().front().x,
               env.trail().front().y, env.goal().x, env.goal().y, env.steps());
  });
}

}  // namespace hrlnav::cli
