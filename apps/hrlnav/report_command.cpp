// hrlnav report DIR... --out REPORT
#include <fmt/core.h>

#include <memory>

#include "commands.hpp"
#include "hrlnav/report/report.hpp"
#include "option_checks.hpp"

namespace hrlnav::cli {

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Figures and tables from evaluation folders");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("report");
  cmd->add_option("dirs", *dirs, "folders written by `hrlnav eval --out`")->required();
  cmd->add_option("--out", *out, "output folder")->check(output_folder())->capture_default_str();
  cmd->callback([dirs, out] {
    std::vector<EvalData> runs;
    for (const std::string& d : *dirs) runs.push_back(load_eval_dir(d));
    for (const auto& f : make_report(runs, *out).written) fmt::print("wrote {}\n", f.string());
  });
}

}  // namespace hrlnav::cli
