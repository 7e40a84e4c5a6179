#include "hrlnav/skills/training_metrics.hpp"

#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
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
  log_prob_sum_ += m.log_prob_mean;
  pre_tanh_sum_ += m.pre_tanh_abs_mean;
  saturated_sum_ += m.saturated_share;
}

void EpochStats::merge(const EpochStats& o) {
  episodes_ += o.episodes_;
  successes_ += o.successes_;
  crashes_ += o.crashes_;
  updates_ += o.updates_;
  return_sum_ += o.return_sum_;
  length_sum_ += o.length_sum_;
  critic_sum_ += o.critic_sum_;
  actor_sum_ += o.actor_sum_;
  q_sum_ += o.q_sum_;
  log_prob_sum_ += o.log_prob_sum_;
  pre_tanh_sum_ += o.pre_tanh_sum_;
  saturated_sum_ += o.saturated_sum_;
}

double EpochStats::mean_return() const { return ratio(return_sum_, episodes_); }
double EpochStats::mean_length() const { return ratio(length_sum_, episodes_); }
double EpochStats::success_rate() const { return ratio(successes_, episodes_); }
double EpochStats::crash_rate() const { return ratio(crashes_, episodes_); }
double EpochStats::critic_loss() const { return ratio(critic_sum_, updates_); }
double EpochStats::actor_loss() const { return ratio(actor_sum_, updates_); }
double EpochStats::q_mean() const { return ratio(q_sum_, updates_); }
double EpochStats::entropy() const { return -ratio(log_prob_sum_, updates_); }
double EpochStats::pre_tanh_abs_mean() const { return ratio(pre_tanh_sum_, updates_); }
double EpochStats::saturated_share() const { return ratio(saturated_sum_, updates_); }

nlohmann::json EpochStats::to_json() const {
  return {{"episodes", episodes_},         {"successes", successes_},       {"crashes", crashes_},
          {"updates", updates_},           {"return_sum", return_sum_},     {"length_sum", length_sum_},
          {"critic_sum", critic_sum_},     {"actor_sum", actor_sum_},       {"q_sum", q_sum_},
          {"log_prob_sum", log_prob_sum_}, {"pre_tanh_sum", pre_tanh_sum_}, {"saturated_sum", saturated_sum_}};
}

EpochStats EpochStats::from_json(const nlohmann::json& j, const std::string& source) {
  EpochStats s;
  try {
    s.episodes_ = j.at("episodes").get<int>();
    s.successes_ = j.at("successes").get<int>();
    s.crashes_ = j.at("crashes").get<int>();
    s.updates_ = j.at("updates").get<int>();
    s.return_sum_ = j.at("return_sum").get<double>();
    s.length_sum_ = j.at("length_sum").get<double>();
    s.critic_sum_ = j.at("critic_sum").get<double>();
    s.actor_sum_ = j.at("actor_sum").get<double>();
    s.q_sum_ = j.at("q_sum").get<double>();
    s.log_prob_sum_ = j.value("log_prob_sum", 0.0);
    s.pre_tanh_sum_ = j.value("pre_tanh_sum", 0.0);
    s.saturated_sum_ = j.value("saturated_sum", 0.0);
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "state.epoch_stats", "missing or malformed");
  }
  return s;
}

TrainingMetrics::TrainingMetrics(std::filesystem::path csv) : csv_(std::move(csv)) {}

const char* TrainingMetrics::header() {
  return "epoch,env_steps,updates,episodes,return_mean,episode_length_mean,success_rate,crash_rate,critic_loss,"
         "actor_loss,q_mean,alpha,updates_per_s,env_steps_per_s,eval_success,eval_crash,wall_s,entropy,pre_tanh_abs_"
         "mean,"
         "saturated_share,epoch_updates_per_s";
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
    int epoch = 0;
    try {
      std::size_t used = 0;
      const std::string first = line.substr(0, line.find(','));
      epoch = std::stoi(first, &used);
      if (used != first.size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError(csv_.string(), "epoch (line " + std::to_string(rows_.size() + 2) + ")",
                       "not an epoch number: '" + line.substr(0, 40) + "' (restore the file or start a new run)");
    }
    if (epoch <= epochs_done) rows_.push_back(line);
  }
  write();
}

void TrainingMetrics::restore(std::vector<std::string> rows) {
  rows_ = std::move(rows);
  write();
}

void TrainingMetrics::append(int epoch, std::int64_t env_steps, std::int64_t updates, const EpochStats& s, double alpha,
                             double updates_per_s, double env_steps_per_s, double eval_success, double eval_crash,
                             double wall_s, double epoch_updates_per_s) {
  const auto optional = [](double v, int decimals) {
    return v < 0 ? std::string() : fmt::format("{:.{}f}", v, decimals);
  };
  rows_.push_back(fmt::format(
      "{},{},{},{},{:.4f},{:.1f},{:.4f},{:.4f},{:.5g},{:.5g},{:.5g},{:.5g},{:.2f},{:.1f},{},{},{:.1f},{:.4g},{:.4g},{:."
      "4f},{}",
      epoch, env_steps, updates, s.episodes(), s.mean_return(), s.mean_length(), s.success_rate(), s.crash_rate(),
      s.critic_loss(), s.actor_loss(), s.q_mean(), alpha, updates_per_s, env_steps_per_s, optional(eval_success, 4),
      optional(eval_crash, 4), wall_s, s.entropy(), s.pre_tanh_abs_mean(), s.saturated_share(),
      optional(epoch_updates_per_s, 2)));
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
    plot_series(dir / "learning_eval.png", "Evaluation: success rate of the evaluated skill",
                "environment steps (thousands)", eval_steps, {"eval success"}, {eval_success});
  }
}

}  // namespace hrlnav
