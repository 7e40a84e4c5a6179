#pragma once
// Training spread over the ranks of an MPI job (mpirun -n R hrlnav train low|high ...):
// rank 0 learns and writes the run, every rank collects (hrlnav/skills/collector_link.hpp).
#include <string>
#include <vector>

#include "hrlnav/distributed/mpi_session.hpp"
#include "hrlnav/skills/collector_link.hpp"

namespace hrlnav {

/// The training loop's link to the other processes, over an MPI session.
class MpiCollectorLink : public CollectorLink {
 public:
  explicit MpiCollectorLink(const MpiSession& mpi) : mpi_(mpi) {}
  int rank() const override { return mpi_.rank(); }
  int ranks() const override { return mpi_.size(); }
  std::vector<std::uint8_t> broadcast(const std::vector<std::uint8_t>& from_root) const override {
    return mpi_.broadcast(from_root);
  }
  std::vector<std::vector<std::uint8_t>> gather(const std::vector<std::uint8_t>& mine) const override {
    return mpi_.gather(mine);
  }
  [[noreturn]] void abort(const std::string& message) const override { mpi_.abort(message); }

 private:
  const MpiSession& mpi_;
};

}  // namespace hrlnav
