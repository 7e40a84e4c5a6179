#pragma once
// A training run's checkpoints kept as a database keeps its state: each save is a new
// generation, OUT/checkpoint/NNNNNN/{state.pt, replay.bin}, written and synced to disk
// in full before OUT/checkpoint/CURRENT (replaced atomically) names it; only then is the
// previous generation removed. A crash or kill at any moment leaves CURRENT naming one
// complete, consistent generation (networks and replay buffer of the same moment).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

namespace hrlnav {

class RunCheckpoints {
 public:
  /// The files of one generation.
  struct Generation {
    std::filesystem::path state;   ///< the SAC checkpoint with the trainer's state
    std::filesystem::path replay;  ///< the replay buffer (may be absent: saved without it)
    bool legacy = false;           ///< OUT/checkpoint.pt + OUT/replay.bin, the layout before generations
  };

  explicit RunCheckpoints(std::filesystem::path out);

  /// Removes what an interrupted save or a killed process left behind: temporary files
  /// in OUT and generations CURRENT does not name.
  void clean() const;
  /// The generation to resume from, checked against CURRENT's record of its files'
  /// sizes (InputError naming the file otherwise); none when the run has no checkpoint.
  std::optional<Generation> current() const;
  /// Writes a new generation: `write` fills the given paths; the generation becomes
  /// current once everything in it is on disk, and the one before is removed.
  void save(const std::function<void(const Generation& into)>& write);
  /// Bytes the current generation takes (0 when none): what the next save will need.
  std::uintmax_t current_bytes() const;

 private:
  std::filesystem::path dir() const { return out_ / "checkpoint"; }
  std::filesystem::path current_file() const { return dir() / "CURRENT"; }
  std::filesystem::path generation_dir(std::uint64_t generation) const;
  /// What CURRENT says: the complete generation and its files' sizes.
  struct Record {
    std::uint64_t generation = 0;
    nlohmann::json files;
  };
  std::optional<Record> record() const;
  std::optional<std::uint64_t> current_generation() const;

  std::filesystem::path out_;
};

}  // namespace hrlnav
