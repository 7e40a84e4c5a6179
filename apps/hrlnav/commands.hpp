#pragma once
// The sub-commands of the `hrlnav` program; each adds itself to the CLI11 app.
#include <CLI/CLI.hpp>

namespace hrlnav::cli {

void add_map_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_explain_command(CLI::App& app);
void add_train_command(CLI::App& app);

}  // namespace hrlnav::cli
