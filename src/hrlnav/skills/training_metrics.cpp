#include "hrlnav/skills/training_metrics.hpp"

#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/report/report.hpp"

namespace hrlnav {

namespace {
double ratio(double a, int n) { return n > 0 ? a / n : 0.0; }
}  // namespace

void EpochStats::add_episode(double episode_return, int length, bool success, bool crash) {
  ++episodes_;
  return_sum_ += episode_return;
  length_sum_ += length;
  successes_ += success ? 1 : 0;
  crashes_ += crash ? 1 : 0;
}

void EpochStats::add_update(const learn::UpdateMetrics& m) {
  ++updates_;
  critic_sum_ += m.critic_loss;
  actor_sum_ += m.actor_loss;
  q_sum_ += m.q_mean;
}

double EpochStats::mean_return() const { return ratio(return_sum_, episodes_); }
double EpochStats::mean_length() const { return ratio(length_sum_, episodes_); }
double EpochStats::success_rate() const { return ratio(successes_, episodes_); }
double EpochStats::crash_rate() const { return ratio(crashes_, episodes_); }
double EpochStats::critic_loss() const { return ratio(critic_sum_, updates_); }
double EpochStats::actor_loss() const { return ratio(actor_sum_, updates_); }
double EpochStats::q_mean() const { return ratio(q_sum_, updates_); }

TrainingMetrics::TrainingMetrics(std::filesystem::path csv) : csv_(std::move(csv)) {}

const char* TrainingMetrics::header() {
  return "epoch,env_steps,updates,episodes,return_mean,episode_length_mean,success_rate,crash_rate,critic_loss,"
         "actor_loss,q_mean,alpha,updates_per_s,env_steps_per_s,eval_success,eval_crash,wall_s";
}

void TrainingMetrics::start_new() {
  rows_.clear();
  write();
}

void TrainingMetrics::keep_rows_before(int epochs_done) {
  rows_.clear();
  std::ifstream in(csv_);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      if (std::stoi(line.substr(0, line.find(','))) <= epochs_done) rows_.push_back(line);
    } catch (const std::exception&) {
      // A row we cannot read is dropped; the CSV is ours and rewritten below.
    }
  }
  write();
}

void TrainingMetrics::append(int epoch, std::int64_t env_steps, std::int64_t updates, const EpochStats& s, double alpha,
                             double updates_per_s, double env_steps_per_s, double eval_success, double eval_crash,
                             double wall_s) {
  const auto optional = [](double v) { return v < 0 ? std::string() : fmt::format("{:.4f}", v); };
  rows_.push_back(fmt::format("{},{},{},{},{:.4f},{:.1f},{:.4f},{:.4f},{:.5g},{:.5g},{:.5g},{:.5g},{:.2f},{:.1f},{},{},{:.1f}",
                              epoch, env_steps, updates, s.episodes(), s.mean_return(), s.mean_length(),
                              s.success_rate(), s.crash_rate(), s.critic_loss(), s.actor_loss(), s.q_mean(), alpha,
                              updates_per_s, env_steps_per_s, optional(eval_success), optional(eval_crash), wall_s));
  write();
}

void TrainingMetrics::write() const {
  std::ostringstream out;
  out << header() << '\n';
  for (const std::string& r : rows_) out << r << '\n';
  write_file_atomically(csv_, out.str());
}

void TrainingMetrics::plot(const std::filesystem::path& dir) const {
  std::vector<double> steps, success, crash, timeout, returns, eval_steps, eval_success;
  for (const std::string& row : rows_) {
    std::vector<std::string> f;
    std::stringstream in(row);
    for (std::string item; std::getline(in, item, ',');) f.push_back(item);
    while (f.size() < 17) f.emplace_back();
    const double s = std::stod(f[1]) / 1000.0;
    steps.push_back(s);
    success.push_back(std::stod(f[6]));
    crash.push_back(std::stod(f[7]));
    timeout.push_back(std::stoi(f[3]) > 0 ? 1.0 - success.back() - crash.back() : 0.0);
    returns.push_back(std::stod(f[4]));
    if (!f[14].empty()) {
      eval_steps.push_back(s);
      eval_success.push_back(std::stod(f[14]));
    }
  }
  if (steps.size() < 2) return;
  plot_series(dir / "learning_curve.png", "Training episodes ending in each epoch: success, crash, time limit",
              "environment steps (thousands)", steps, {"success", "crash", "time limit"}, {success, crash, timeout});
  plot_series(dir / "learning_returns.png", "Mean episode return per epoch", "environment steps (thousands)", steps,
              {"return"}, {returns});
  if (eval_steps.size() >= 2) {
    plot_series(dir / "learning_eval.png", "Evaluation: success rate of the evaluated skill", "environment steps (thousands)",
                eval_steps, {"eval success"}, {eval_success});
  }
}

}  // namespace hrlnav
