// hrlnav sim --scenario NAME|FILE --agent SPEC --episodes N --seed S [--gif F] [--png F]
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "episode_options.hpp"
#include "hrlnav/eval/episode.hpp"
#include "hrlnav/render/gif_writer.hpp"
#include "hrlnav/render/scene_renderer.hpp"
#include "hrlnav/render/value_panel.hpp"
#include "hrlnav/scenario/scenario.hpp"
#include "hrlnav/skills/skill_vector.hpp"
#include "option_checks.hpp"

namespace hrlnav::cli {

void add_sim_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("sim", "Run episodes of an agent in a scenario");
  struct Args : EpisodeOptions {
    Args() {
      scenario = "training";
      agent = "straight";
    }
    std::string gif;
    std::string png;
    int gif_every = 2;
    double scale = 0.0;
    int record = 0;
  };
  auto args = std::make_shared<Args>();
  add_episode_options(cmd, *args);
  cmd->add_option("--gif", args->gif, "animated GIF of one episode (--record)")->check(output_file());
  cmd->add_option("--png", args->png, "final frame of that episode")->check(output_file());
  cmd->add_option("--record", args->record,
                  "which episode the GIF and PNG show (0 = the first; the same seeds as `eval` with the same --seed)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--gif-every", args->gif_every, "record every K-th step")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--scale", args->scale, "pixels per metre (default: fit about 800 px)")->check(positive_finite());
  cmd->callback([args] {
    if (args->record >= args->episodes && (!args->gif.empty() || !args->png.empty())) {
      throw CLI::ValidationError("--record", "episode " + std::to_string(args->record) + " is not among the " +
                                                 std::to_string(args->episodes) + " run (--episodes)");
    }
    const DeploymentProfile profile = args->deployment();
    const Scenario scenario = args->load_scenario(profile);
    NavEnv env = scenario.make_env();
    const std::unique_ptr<Agent> agent = args->make_agent_for(scenario, profile);
    int counts[3] = {0, 0, 0};
    double time_sum = 0.0;
    double path_sum = 0.0;
    for (int k = 0; k < args->episodes; ++k) {
      const std::uint64_t seed = derive_seed(args->seed, 0, static_cast<std::uint64_t>(k));
      std::unique_ptr<GifWriter> gif;
      RenderOptions options;
      StepObserver observer;
      if (k == args->record && !args->gif.empty()) {
        observer = [&](const NavEnv& e, const StepResult* last) {
          const bool final_step = last != nullptr && (last->terminated || last->truncated);
          if (e.steps() % args->gif_every != 0 && !final_step) return;
          if (!gif)
            options.pixels_per_metre =
                args->scale > 0.0 ? args->scale : fit_pixels_per_metre(e.world().map->geometry(), 800.0);
          Image frame = render_scene(scene_of(e), options);
          // Agents that explain themselves get a live bar chart of the explanation
          // (the hierarchical agent: the skill vector chosen at this step).
          if (const auto ex = agent->explanation(); ex && !ex->values.empty()) {
            const bool skills = ex->names.size() == kSkillNames.size() &&
                                std::equal(ex->names.begin(), ex->names.end(), kSkillNames.begin());
            const double top =
                std::max(skills ? kSkillWeightMax : 0.0, *std::max_element(ex->values.begin(), ex->values.end()));
            frame = with_value_panel(frame, skills ? "skill vector" : "explanation", ex->names, ex->values, top);
          }
          if (!gif) gif = std::make_unique<GifWriter>(args->gif, frame.width, frame.height, 10 * args->gif_every);
          gif->add_frame(frame);
        };
      }
      const EpisodeResult r = run_episode(env, *agent, seed, observer, profile.route);
      if (gif) {
        gif->finish();
        fmt::print("wrote {} ({} frames)\n", args->gif, gif->frames());
      }
      if (k == args->record && !args->png.empty()) {
        RenderOptions png_options;
        png_options.pixels_per_metre =
            args->scale > 0.0 ? args->scale : fit_pixels_per_metre(env.world().map->geometry(), 1000.0);
        render_png(scene_of(env), png_options, args->png);
        fmt::print("wrote {}\n", args->png);
      }
      ++counts[static_cast<int>(r.outcome)];
      if (r.outcome == Outcome::kSuccess) {
        time_sum += r.time_s;
        path_sum += r.path_length_m;
      }
      fmt::print("episode {:>4}  {:<9}  steps {:>5}  time {:>7.1f} s  path {:>7.2f} m\n", k, to_string(r.outcome),
                 r.steps, r.time_s, r.path_length_m);
    }
    const double n = args->episodes;
    fmt::print("{}: {} episodes of '{}': success {:.1f} %, collision {:.1f} %, timeout {:.1f} %", scenario.name,
               args->episodes, agent->spec(), 100.0 * counts[0] / n, 100.0 * counts[1] / n, 100.0 * counts[2] / n);
    if (counts[0] > 0)
      fmt::print(", mean time {:.1f} s, mean path {:.2f} m (successes)", time_sum / counts[0], path_sum / counts[0]);
    fmt::print("\n");
  });
}

}  // namespace hrlnav::cli
