#pragma once
// The processes of a distributed training run as the training loop sees them
// (implemented on MPI in hrlnav/distributed): rank 0 learns, and every rank, the
// learner too, steps its own environments with the learner's latest actor. Once an
// epoch the learner broadcasts a job (the actor's weights and how many rounds to
// collect) and gathers every collector's transitions, in rank order, so that a run
// with a fixed seed and number of processes is reproducible.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hrlnav {

class CollectorLink {
 public:
  virtual ~CollectorLink() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  /// The root's bytes on every rank (the root passes them, the others anything). Collective.
  virtual std::vector<std::uint8_t> broadcast(const std::vector<std::uint8_t>& from_root) const = 0;
  /// Every rank's bytes on the root, in rank order (empty elsewhere). Collective.
  virtual std::vector<std::vector<std::uint8_t>> gather(const std::vector<std::uint8_t>& mine) const = 0;
  /// Ends every process of the run now, after `message` is printed: for a failure that
  /// leaves the others waiting in a collective.
  [[noreturn]] virtual void abort(const std::string& message) const = 0;
};

/// A message between the processes: a JSON header and a binary payload.
std::vector<std::uint8_t> pack_message(const nlohmann::json& header, std::span<const std::uint8_t> payload);
/// The header and payload of pack_message's bytes; InputError naming `source` if malformed.
std::pair<nlohmann::json, std::span<const std::uint8_t>> unpack_message(std::span<const std::uint8_t> bytes,
                                                                        const std::string& source);

}  // namespace hrlnav
