// hrlnav: hierarchical deep-RL robot navigation (simulator, training, evaluation).
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <exception>
#include <new>

#include "commands.hpp"
#include "hrlnav/baselines/learned_crowd.hpp"

int main(int argc, char** argv) {
  CLI::App app{"hrlnav: adaptive and explainable navigation skills via hierarchical deep RL"};
  hrlnav::register_learned_crowd();  // crowd model "learned:POLICY.pt"
  app.require_subcommand(1);
  app.set_version_flag("--version", "hrlnav 0.1.0");
  hrlnav::cli::add_map_command(app);
  hrlnav::cli::add_render_command(app);
  hrlnav::cli::add_sim_command(app);
  hrlnav::cli::add_eval_command(app);
  hrlnav::cli::add_report_command(app);
  hrlnav::cli::add_explain_command(app);
  hrlnav::cli::add_train_command(app);
  hrlnav::cli::add_bench_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::bad_alloc&) {
    spdlog::error("out of memory: a size in the input (map, scenario, episode count) is too large for this machine");
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
