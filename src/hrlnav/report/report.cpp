#include "hrlnav/report/report.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"
#include "hrlnav/render/scene_renderer.hpp"
#include "hrlnav/report/charts.hpp"
#include "hrlnav/report/episode_explanation.hpp"
#include "hrlnav/scenario/scenario.hpp"

namespace hrlnav {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

/// A CSV file as header + rows, every row checked for the header's width.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string source;

  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(source, name, "missing column");
    return static_cast<std::size_t>(it - header.begin());
  }
  double number(std::size_t row, std::size_t col) const {
    try {
      std::size_t used = 0;
      const double v = std::stod(rows[row][col], &used);
      if (used != rows[row][col].size()) throw std::invalid_argument("trailing");
      if (!std::isfinite(v)) throw std::invalid_argument("not finite");
      return v;
    } catch (const std::exception&) {
      throw InputError(source, header[col] + " (line " + std::to_string(row + 2) + ")",
                       "not a finite number: '" + rows[row][col] + "'");
    }
  }
};

Csv read_csv(const std::filesystem::path& path) {
  Csv csv;
  csv.source = path.string();
  std::istringstream in(read_file(path, kMaxTableFileBytes));
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv.source, "header", "empty file");
  csv.header = split_csv_line(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto row = split_csv_line(line);
    if (row.size() != csv.header.size()) {
      throw InputError(
          csv.source, "line " + std::to_string(csv.rows.size() + 2),
          "has " + std::to_string(row.size()) + " fields, the header " + std::to_string(csv.header.size()));
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

EvalData::Metric rate(const nlohmann::json& j, const std::string& key, const std::string& source) {
  try {
    const auto& r = j.at(key);
    const double value = r.at("value").get<double>();
    const double lo = r.at("ci95").at(0).get<double>();
    const double hi = r.at("ci95").at(1).get<double>();
    // A rate and its interval lie in [0, 1], the rate inside its interval.
    constexpr double kRounding = 1e-9;  // summaries written before the interval was clamped to its rate
    if (!(lo >= 0.0 && lo <= value + kRounding && value <= hi + kRounding && hi <= 1.0)) {
      throw InputError(source, key,
                       "value " + r.at("value").dump() + " and ci95 " + r.at("ci95").dump() +
                           " are not a rate in [0, 1] inside its interval");
    }
    return {value, lo, hi, 0.0, 0};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, key, std::string("missing or malformed: ") + e.what());
  }
}

EvalData::Metric stat(const nlohmann::json& j, const std::string& key, const std::string& source) {
  try {
    const auto& s = j.at(key);
    const double mean = s.at("mean").get<double>();
    const double ci = s.at("ci95").get<double>();
    const double sd = s.at("std").get<double>();
    const int n = s.at("n").get<int>();
    if (n < 0 ||
        (n > 0 && !(std::isfinite(mean) && ci >= 0.0 && std::isfinite(ci) && sd >= 0.0 && std::isfinite(sd)))) {
      throw InputError(source, key, "needs n >= 0 and, where n > 0, a finite mean and finite ci95 and std >= 0");
    }
    return {mean, mean - ci, mean + ci, sd, n};
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, key, std::string("missing or malformed: ") + e.what());
  }
}

std::string slug(const std::string& s) {
  std::string out;
  for (const char c : s) out += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
  return out;
}

std::vector<std::string> unique_in_order(const std::vector<EvalData>& runs, bool scenarios) {
  std::vector<std::string> out;
  for (const EvalData& r : runs) {
    const std::string& v = scenarios ? r.scenario : r.agent;
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

const EvalData* find_run(const std::vector<EvalData>& runs, const std::string& scenario, const std::string& agent) {
  for (const EvalData& r : runs) {
    if (r.scenario == scenario && r.agent == agent) return &r;
  }
  return nullptr;
}

/// The scenario's map, found again from where the run says it came from.
std::optional<Scenario> scenario_of(const EvalData& run) {
  try {
    if (run.scenario_source == "built-in") return resolve_scenario(run.scenario);
    return load_scenario(run.scenario_source);
  } catch (const std::exception&) {
    return std::nullopt;  // moved or deleted: no overlay for this run
  }
}

}  // namespace

void plot_series(const std::filesystem::path& path, const std::string& title, const std::string& x_label,
                 const std::vector<double>& x, const std::vector<std::string>& names,
                 const std::vector<std::vector<double>>& series) {
  std::vector<LineSeries> lines;
  for (std::size_t k = 0; k < names.size() && k < series.size(); ++k) lines.push_back({names[k], x, series[k]});
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  write_figure_png(path, 1000, 420, [&](cairo_t* cr) {
    draw_line_chart(cr, {0, 40, 1000, 370}, title, x_label, lines);
    draw_legend(cr, 20, 24, names);
  });
}

std::string agent_label(const std::string& spec) {
  std::string label;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = spec.find(':', begin);
    const std::string part = spec.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    const bool is_file = part.find('/') != std::string::npos || std::filesystem::path(part).extension() == ".pt";
    if (!label.empty() || begin > 0) label += ':';
    label += is_file ? std::filesystem::path(part).stem().string() : part;
    if (end == std::string::npos) return label;
    begin = end + 1;
  }
}

namespace {

// Summaries list their layers, each with its label; those written before the layers
// described themselves name four layers in fixed keys (null when absent).
std::string layer_labels(const nlohmann::json& j) {
  std::string labels;
  if (j.contains("layers")) {
    for (const auto& name : j.at("layers")) labels += j.at(name.get<std::string>()).at("label").get<std::string>();
    return labels;
  }
  const auto has = [&](const char* key) { return j.contains(key) && !j.at(key).is_null(); };
  if (has("route_guide")) labels += "+route";
  if (has("rotation_shim")) labels += "+shim";
  if (has("safety_shield"))
    labels += j.at("safety_shield").value("noise_margin_factor", 0.0) > 0.0 ? "+shield+noise" : "+shield";
  if (has("back_up")) labels += j.at("back_up").value("people_wait_s", 0.0) > 0.0 ? "+backup+wait" : "+backup";
  return labels;
}

// How each agent's explanation varied: mean ± std per value over all steps, and the
// share of steps pinned at a bound of its range (a value that never leaves its bound
// explains nothing).
std::string explanation_table(const std::vector<EvalData>& runs, const std::vector<std::string>& scenarios,
                              const std::vector<std::string>& agents) {
  // Columns in the agent's own order (explanations.csv), else summary.json's.
  std::vector<std::string> names;
  for (const EvalData& r : runs) {
    if (!names.empty() || r.explanation_stats.empty()) continue;
    names = r.explanation_names;
    if (names.empty()) {
      for (const auto& s : r.explanation_stats) names.push_back(s.name);
    }
  }
  if (names.empty()) return "";
  std::ostringstream md;
  md << "\n| scenario | agent |";
  for (const auto& n : names) md << ' ' << n << " |";
  md << "\n| --- | --- |";
  for (std::size_t i = 0; i < names.size(); ++i) md << " --- |";
  md << '\n';
  for (const std::string& sc : scenarios) {
    for (const std::string& a : agents) {
      const EvalData* r = find_run(runs, sc, a);
      if (r == nullptr || r->explanation_stats.empty()) continue;
      bool varies = false;
      for (const auto& s : r->explanation_stats) varies = varies || s.std > 0.0;
      if (!varies) continue;  // a fixed skill
      md << "| " << sc << " | " << a << " |";
      for (const auto& n : names) {
        const auto it = std::find_if(r->explanation_stats.begin(), r->explanation_stats.end(),
                                     [&](const auto& s) { return s.name == n; });
        char b[96] = "–";
        if (it != r->explanation_stats.end()) {
          if (it->at_bound_share >= 0.0) {
            std::snprintf(b, sizeof b, "%.3f ± %.3f (%.0f %%)", it->mean, it->std, 100 * it->at_bound_share);
          } else {
            std::snprintf(b, sizeof b, "%.3f ± %.3f", it->mean, it->std);
          }
        }
        md << ' ' << b << " |";
      }
      md << '\n';
    }
  }
  md << "\nExplanations: mean ± standard deviation of each value over every step; in brackets the "
        "share of steps within 1 % of its range from a bound (a value pinned there does not adapt).\n";
  return md.str();
}

}  // namespace

EvalData load_eval_dir(const std::filesystem::path& dir) {
  EvalData d;
  d.dir = dir;
  const std::filesystem::path summary_path = dir / "summary.json";
  const std::string source = summary_path.string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(summary_path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "json", e.what());
  }
  try {
    d.agent = agent_label(j.at("agent").get<std::string>());
    // Runs behind deployment layers are a different setting from the paper's: each
    // layer's label goes on the agent's name.
    d.agent += layer_labels(j);
    d.scenario = j.at("scenario").get<std::string>();
    d.scenario_source = j.value("scenario_source", std::string());
    d.episodes = j.at("episodes").get<int>();
    if (d.episodes < 1) throw InputError(source, "episodes", "must be at least 1, got " + std::to_string(d.episodes));
    d.wall_time_s = j.value("wall_time_s", 0.0);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "agent/scenario/episodes", std::string("missing or malformed: ") + e.what());
  }
  if (j.contains("explanation") && j.at("explanation").is_object()) {
    try {
      for (const auto& [name, stat] : j.at("explanation").items()) {
        d.explanation_stats.push_back(
            {name, stat.at("mean").get<double>(), stat.at("std").get<double>(), stat.value("at_bound_share", -1.0)});
      }
    } catch (const nlohmann::json::exception& e) {
      throw InputError(source, "explanation", std::string("malformed: ") + e.what());
    }
  }
  d.success = rate(j, "success_rate", source);
  d.collision = rate(j, "collision_rate", source);
  d.timeout = rate(j, "timeout_rate", source);
  for (const auto& [key, metric] : {std::pair{"collision_while_stopped_rate", &d.collision_while_stopped},
                                    std::pair{"collision_with_pedestrian_rate", &d.collision_with_pedestrian}}) {
    if (!j.contains(key)) continue;
    *metric = rate(j, key, source);
    metric->n = d.episodes;
  }
  d.time_s = stat(j, "time_to_goal_s", source);
  d.path_length_m = stat(j, "path_length_m", source);
  d.min_gap_m = stat(j, "min_pedestrian_distance_m", source);
  d.intrusions = stat(j, "personal_space_intrusions", source);

  const Csv episodes = read_csv(dir / "episodes.csv");
  const std::size_t outcome_col = episodes.column("outcome");
  for (std::size_t i = 0; i < episodes.rows.size(); ++i) {
    const std::string& outcome = episodes.rows[i][outcome_col];
    if (outcome != "success" && outcome != "collision" && outcome != "timeout") {
      throw InputError(episodes.source, "outcome (line " + std::to_string(i + 2) + ")",
                       "'" + outcome + "' is not success, collision or timeout");
    }
    d.outcomes.push_back(outcome);
  }
  if (static_cast<int>(d.outcomes.size()) != d.episodes) {
    throw InputError(episodes.source, "rows",
                     std::to_string(d.outcomes.size()) + " episodes, summary.json says " + std::to_string(d.episodes));
  }
  d.trajectories.resize(d.outcomes.size());
  if (std::filesystem::exists(dir / "trajectories.csv")) {
    const Csv tr = read_csv(dir / "trajectories.csv");
    const std::size_t ec = tr.column("episode");
    const std::size_t xc = tr.column("x");
    const std::size_t yc = tr.column("y");
    // Surroundings per pose: written since the report draws notable moments.
    const bool has_context = std::find(tr.header.begin(), tr.header.end(), "goal_distance_m") != tr.header.end();
    std::array<std::size_t, 4> cc{};
    if (has_context) {
      d.contexts.resize(d.outcomes.size());
      cc = {tr.column("clearance_m"), tr.column("passage_width_m"), tr.column("pedestrian_gap_m"),
            tr.column("goal_distance_m")};
    }
    for (std::size_t i = 0; i < tr.rows.size(); ++i) {
      const auto e = static_cast<std::size_t>(tr.number(i, ec));
      if (e >= d.trajectories.size())
        throw InputError(tr.source, "episode (line " + std::to_string(i + 2) + ")", "no such episode");
      d.trajectories[e].push_back({tr.number(i, xc), tr.number(i, yc)});
      if (has_context) {
        d.contexts[e].push_back({tr.number(i, cc[0]), tr.number(i, cc[1]), tr.number(i, cc[2]), tr.number(i, cc[3])});
      }
    }
  }
  if (std::filesystem::exists(dir / "explanations.csv")) {
    const Csv ex = read_csv(dir / "explanations.csv");
    const std::size_t ec = ex.column("episode");
    if (ex.header.size() < 3 || ec != 0 || ex.header[1] != "step") {
      throw InputError(ex.source, "header", "expected episode, step and at least one weight column");
    }
    d.explanation_names.assign(ex.header.begin() + 2, ex.header.end());
    d.explanations.resize(d.outcomes.size());
    for (std::size_t i = 0; i < ex.rows.size(); ++i) {
      const auto e = static_cast<std::size_t>(ex.number(i, ec));
      if (e >= d.explanations.size())
        throw InputError(ex.source, "episode (line " + std::to_string(i + 2) + ")", "no such episode");
      std::vector<double> v;
      for (std::size_t c = 2; c < ex.header.size(); ++c) v.push_back(ex.number(i, c));
      d.explanations[e].push_back(std::move(v));
    }
  }
  return d;
}

ReportFiles make_report(const std::vector<EvalData>& runs, const std::filesystem::path& out) {
  if (runs.empty()) throw std::invalid_argument("make_report: no evaluation folders");
  std::filesystem::create_directories(out);
  ReportFiles files;
  const std::vector<std::string> scenarios = unique_in_order(runs, true);
  const std::vector<std::string> agents = unique_in_order(runs, false);

  // Fig. 7: four panels, scenarios along x, methods side by side.
  {
    const auto series_for = [&](auto metric, double scale) {
      std::vector<BarSeries> series;
      for (const std::string& a : agents) {
        BarSeries s{a, {}, {}, {}};
        for (const std::string& sc : scenarios) {
          const EvalData* r = find_run(runs, sc, a);
          const EvalData::Metric* m = r != nullptr ? &(r->*metric) : nullptr;
          // Time and path exist only over successes; rates always.
          const bool over_successes = metric == &EvalData::time_s || metric == &EvalData::path_length_m;
          const bool has = m != nullptr && (!over_successes || m->n > 0);
          s.values.push_back(has ? m->value * scale : kNaN);
          s.lower.push_back(has ? m->lo * scale : kNaN);
          s.upper.push_back(has ? m->hi * scale : kNaN);
        }
        series.push_back(std::move(s));
      }
      return series;
    };
    const std::filesystem::path path = out / "fig7_metrics.png";
    write_figure_png(path, 1200, 900, [&](cairo_t* cr) {
      draw_bar_chart(cr, {0, 40, 600, 420}, "Success rate", "%", scenarios, series_for(&EvalData::success, 100.0),
                     100.0);
      draw_bar_chart(cr, {600, 40, 600, 420}, "Collision rate", "%", scenarios, series_for(&EvalData::collision, 100.0),
                     100.0);
      draw_bar_chart(cr, {0, 470, 600, 420}, "Time to goal (successes)", "s", scenarios,
                     series_for(&EvalData::time_s, 1.0));
      draw_bar_chart(cr, {600, 470, 600, 420}, "Path length (successes)", "m", scenarios,
                     series_for(&EvalData::path_length_m, 1.0));
      draw_legend(cr, 20, 24, agents);
    });
    files.written.push_back(path);
  }

  // The same numbers as a Markdown table.
  {
    std::ostringstream md;
    md << "| scenario | agent | episodes | success % | collision % | of them standing % | with pedestrians % | timeout "
          "% | "
          "time to goal (s) | path length (m) | min gap to pedestrians (m) | personal-space intrusions | wall time (s) "
          "|\n";
    md << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    char buf[512];
    for (const std::string& sc : scenarios) {
      for (const std::string& a : agents) {
        const EvalData* r = find_run(runs, sc, a);
        if (r == nullptr) continue;
        const auto mean_sd = [](const EvalData::Metric& m) {
          char b[64];
          if (m.n == 0) return std::string("–");
          std::snprintf(b, sizeof b, "%.1f ± %.1f", m.value, m.std);
          return std::string(b);
        };
        const auto percent = [](const EvalData::Metric& m) {
          char b[32];
          if (m.n == 0) return std::string("–");
          std::snprintf(b, sizeof b, "%.0f", 100 * m.value);
          return std::string(b);
        };
        std::snprintf(
            buf, sizeof buf,
            "| %s | %s | %d | %.0f [%.0f, %.0f] | %.0f [%.0f, %.0f] | %s | %s | %.0f | %s | %s | %s | %.2f | %.1f |\n",
            sc.c_str(), a.c_str(), r->episodes, 100 * r->success.value, 100 * r->success.lo, 100 * r->success.hi,
            100 * r->collision.value, 100 * r->collision.lo, 100 * r->collision.hi,
            percent(r->collision_while_stopped).c_str(), percent(r->collision_with_pedestrian).c_str(),
            100 * r->timeout.value, mean_sd(r->time_s).c_str(), mean_sd(r->path_length_m).c_str(),
            mean_sd(r->min_gap_m).c_str(), r->intrusions.value, r->wall_time_s);
        md << buf;
      }
    }
    md << "\nRates: value [95 % Wilson interval]. Time and path: mean ± standard deviation over successful "
          "episodes. Minimum gap: between the robot's body and the nearest pedestrian's, mean over episodes. "
          "Standing: episodes that ended in a crash with the robot standing still (something moved into it); "
          "with pedestrians: in a crash with a pedestrian (the rest hit the map); – for evaluations from "
          "before that was recorded.\n";
    md << explanation_table(runs, scenarios, agents);
    write_file_atomically(out / "results.md", md.str());
    files.written.push_back(out / "results.md");
  }

  // Trajectory overlays: every episode of one agent in one scenario on its map.
  for (const EvalData& r : runs) {
    const auto scenario = scenario_of(r);
    if (!scenario || scenario->env.world != WorldKind::kFixedMap) continue;  // per-episode worlds: no single map
    Scene scene;
    scene.map = scenario->env.fixed_map.get();
    if (scenario->env.goal) {
      scene.goal = scenario->env.goal;
      scene.goal_tolerance = scenario->env.goal_tolerance;
    }
    for (std::size_t e = 0; e < r.trajectories.size(); ++e) {
      Overlay o;
      o.points = r.trajectories[e];
      const std::string& outcome = e < r.outcomes.size() ? r.outcomes[e] : "";
      if (outcome == "success")
        o = {o.points, 0.1, 0.65, 0.2, 0.5, 2.0};
      else if (outcome == "collision")
        o = {o.points, 0.85, 0.1, 0.1, 0.7, 2.0};
      else
        o = {o.points, 0.45, 0.45, 0.45, 0.5, 2.0};
      scene.overlays.push_back(std::move(o));
    }
    const GridGeometry& g = scene.map->geometry();
    RenderOptions opt;
    opt.pixels_per_metre = fit_pixels_per_metre(g, 1000.0);
    const std::filesystem::path path = out / ("trajectories_" + slug(r.scenario) + "_" + slug(r.agent) + ".png");
    render_png(scene, opt, path);
    files.written.push_back(path);
  }

  // Explanations: Fig. 8 (mean ± std per scenario) and Fig. 9 (one episode).
  for (const std::string& a : agents) {
    std::vector<const EvalData*> explained;
    for (const std::string& sc : scenarios) {
      const EvalData* r = find_run(runs, sc, a);
      if (r != nullptr && !r->explanation_names.empty()) explained.push_back(r);
    }
    if (explained.empty()) continue;
    // An explanation that never changes (a fixed skill) has nothing to show.
    const std::vector<double>* first = nullptr;
    bool varies = false;
    for (const EvalData* r : explained) {
      for (const auto& ep : r->explanations) {
        for (const auto& step : ep) {
          if (first == nullptr) first = &step;
          varies = varies || step != *first;
        }
      }
    }
    if (!varies) continue;
    const std::vector<std::string>& names = explained.front()->explanation_names;
    std::vector<BarSeries> series;
    for (const EvalData* r : explained) {
      BarSeries s{r->scenario, {}, {}, {}};
      for (std::size_t k = 0; k < names.size(); ++k) {
        double sum = 0.0;
        double sq = 0.0;
        double n = 0.0;
        for (const auto& ep : r->explanations) {
          for (const auto& step : ep) {
            if (k < step.size()) {
              sum += step[k];
              sq += step[k] * step[k];
              n += 1.0;
            }
          }
        }
        const double mean = n > 0 ? sum / n : kNaN;
        const double sd = n > 1 ? std::sqrt(std::max(0.0, sq / n - mean * mean)) : kNaN;
        s.values.push_back(mean);
        s.lower.push_back(mean - sd);
        s.upper.push_back(mean + sd);
      }
      series.push_back(std::move(s));
    }
    const std::filesystem::path fig8 = out / ("fig8_explanations_" + slug(a) + ".png");
    write_figure_png(fig8, 1000, 480, [&](cairo_t* cr) {
      std::vector<std::string> legend;
      for (const auto& s : series) legend.push_back(s.name);
      draw_bar_chart(cr, {0, 40, 1000, 430}, "Explanation per scenario: mean ± std (" + a + ")", "value", names,
                     series);
      draw_legend(cr, 20, 24, legend);
    });
    files.written.push_back(fig8);

    for (const EvalData* r : explained) {
      // The first successful episode, else the first one.
      std::size_t pick = 0;
      for (std::size_t e = 0; e < r->outcomes.size(); ++e) {
        if (r->outcomes[e] == "success") {
          pick = e;
          break;
        }
      }
      if (pick >= r->explanations.size() || r->explanations[pick].empty()) continue;
      EpisodeExplanation ep;
      ep.title = "Episode " + std::to_string(pick) + " (" + r->outcomes[pick] + "), " + r->scenario + ", " + a;
      const auto scenario = scenario_of(*r);
      if (scenario && scenario->env.world == WorldKind::kFixedMap) {
        ep.map = scenario->env.fixed_map.get();
        ep.goal = scenario->env.goal;
        ep.goal_tolerance = scenario->env.goal_tolerance;
        ep.dt = scenario->env.robot.dt;
      }
      ep.path = r->trajectories[pick];
      if (pick < r->contexts.size()) ep.context = r->contexts[pick];
      ep.names = names;
      ep.explanations = r->explanations[pick];
      const std::filesystem::path fig9 = out / ("fig9_" + slug(r->scenario) + "_" + slug(a) + ".png");
      write_episode_explanation(ep, fig9);
      files.written.push_back(fig9);
    }
  }
  return files;
}

}  // namespace hrlnav
