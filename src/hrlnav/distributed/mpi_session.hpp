#pragma once
// The MPI job this process belongs to (OpenMPI from Debian): initialised only when the
// process was started by an MPI launcher (mpirun, srun), so that a plain run stays a
// plain process; finalised when the session ends.
#include <cstdint>
#include <string>
#include <vector>

namespace hrlnav {

class MpiSession {
 public:
  /// Whether the environment says an MPI launcher started this process with more than
  /// one rank (OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_SIZE above 1).
  static bool launched_with_ranks();

  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool root() const noexcept { return rank_ == 0; }

  /// Every rank's bytes, in rank order, on the root (empty elsewhere). Collective.
  std::vector<std::vector<std::uint8_t>> gather(const std::vector<std::uint8_t>& mine) const;
  /// The root's bytes on every rank (the others pass anything). Collective.
  std::vector<std::uint8_t> broadcast(const std::vector<std::uint8_t>& from_root) const;
  /// Prints `message` and ends every rank of the job (MPI_Abort).
  [[noreturn]] void abort(const std::string& message) const;
  /// Every rank's failure message ("" where it succeeded), on every rank. Collective.
  std::vector<std::string> failures(const std::string& mine) const;
  /// The sum of every rank's value, on every rank. Collective.
  long long sum(long long mine) const;
  /// The largest of every rank's value, on every rank. Collective.
  double max(double mine) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace hrlnav
