#pragma once
// Per-epoch training metrics: episode statistics and losses accumulated during
// an epoch, one CSV row per epoch (rewritten atomically), and the learning-curve
// pictures drawn from the CSV.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hrlnav/learn/sac.hpp"

namespace hrlnav {

class EpochStats {
 public:
  void add_episode(double episode_return, int length, bool success, bool crash);
  void add_update(const learn::UpdateMetrics& m);
  /// Adds another process's statistics of the same epoch.
  void merge(const EpochStats& other);
  int episodes() const noexcept { return episodes_; }
  double mean_return() const;
  double mean_length() const;
  double success_rate() const;
  double crash_rate() const;
  double critic_loss() const;
  double actor_loss() const;
  double q_mean() const;
  double entropy() const;            ///< minus the mean log-probability of the actor's samples
  double pre_tanh_abs_mean() const;  ///< see learn::UpdateMetrics
  double saturated_share() const;
  /// The running sums, so that an epoch interrupted midway is continued exactly.
  nlohmann::json to_json() const;
  static EpochStats from_json(const nlohmann::json& j, const std::string& source);

 private:
  int episodes_ = 0, successes_ = 0, crashes_ = 0, updates_ = 0;
  double return_sum_ = 0, length_sum_ = 0, critic_sum_ = 0, actor_sum_ = 0, q_sum_ = 0;
  double log_prob_sum_ = 0, pre_tanh_sum_ = 0, saturated_sum_ = 0;
};

class TrainingMetrics {
 public:
  explicit TrainingMetrics(std::filesystem::path csv);
  void start_new();
  /// On resume from a checkpoint that holds no rows (saved before they were kept
  /// there): keeps the rows of epochs <= `epochs_done` from the existing file, whose
  /// every row must read (InputError naming the file and line).
  void keep_rows_before(int epochs_done);
  /// The rows so far; a checkpoint keeps them, so the CSV is only ever an output.
  const std::vector<std::string>& rows() const noexcept { return rows_; }
  void restore(std::vector<std::string> rows);
  /// One epoch's row. `updates_per_s` is the run's rate so far (this process), `epoch_updates_per_s`
  /// this epoch's alone (negative: no updates timed in it, left empty), so a pause or a
  /// slow epoch shows where it happened; negative eval rates: not evaluated.
  void append(int epoch, std::int64_t env_steps, std::int64_t updates, const EpochStats& stats, double alpha,
              double updates_per_s, double env_steps_per_s, double eval_success, double eval_crash, double wall_s,
              double epoch_updates_per_s);
  /// learning_curve.png (success/crash rates) and learning_returns.png into `dir`.
  void plot(const std::filesystem::path& dir) const;

  static const char* header();

 private:
  void write() const;
  std::filesystem::path csv_;
  std::vector<std::string> rows_;
};

}  // namespace hrlnav
