#include "hrlnav/distributed/mpi_session.hpp"

#include <mpi.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace hrlnav {

namespace {

int environment_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return 0;
}

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

/// Waits for a non-blocking collective without spinning: OpenMPI's blocking calls
/// busy-poll, and a process waiting for the others (a collector between jobs, the
/// root while ranks finish) would take a core from the work it waits for.
void wait_politely(MPI_Request& request, const char* what) {
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), what);
    if (done != 0) return;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

int message_length(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("MPI: a message over 2 GB");
  return static_cast<int>(bytes);
}

/// Gathers variable-length byte blocks onto rank 0 (MPI_Gatherv), in rank order.
std::vector<std::vector<std::uint8_t>> gather_blocks(const std::vector<std::uint8_t>& mine, int rank, int size) {
  const int length = message_length(mine.size());
  std::vector<int> lengths(static_cast<std::size_t>(rank == 0 ? size : 0));
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Igather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "gather of lengths");
  wait_politely(request, "gather of lengths");
  std::vector<int> offsets(lengths.size());
  std::vector<std::uint8_t> all;
  if (rank == 0) {
    std::exclusive_scan(lengths.begin(), lengths.end(), offsets.begin(), 0);
    all.resize(static_cast<std::size_t>(std::accumulate(lengths.begin(), lengths.end(), 0LL)));
    (void)message_length(all.size());
  }
  check(MPI_Igatherv(mine.data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, 0,
                     MPI_COMM_WORLD, &request),
        "gather of results");
  wait_politely(request, "gather of results");
  std::vector<std::vector<std::uint8_t>> blocks;
  for (std::size_t r = 0; r < lengths.size(); ++r) {
    blocks.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + lengths[r]);
  }
  return blocks;
}

}  // namespace

bool MpiSession::launched_with_ranks() { return environment_size() > 1; }

MpiSession::MpiSession() {
  int initialised = 0;
  check(MPI_Initialized(&initialised), "MPI_Initialized");
  // Worker threads run episodes and torch, but only this thread calls MPI.
  int provided = 0;
  if (!initialised) check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

MpiSession::~MpiSession() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

std::vector<std::vector<std::uint8_t>> MpiSession::gather(const std::vector<std::uint8_t>& mine) const {
  return gather_blocks(mine, rank_, size_);
}

std::vector<std::string> MpiSession::failures(const std::string& mine) const {
  // Everyone learns everyone's message: gather onto the root, then broadcast.
  const std::vector<std::uint8_t> bytes(mine.begin(), mine.end());
  std::vector<std::vector<std::uint8_t>> blocks = gather_blocks(bytes, rank_, size_);
  std::vector<std::uint8_t> packed;
  std::vector<int> lengths(static_cast<std::size_t>(size_));
  if (rank_ == 0) {
    for (std::size_t r = 0; r < blocks.size(); ++r) {
      lengths[r] = static_cast<int>(blocks[r].size());
      packed.insert(packed.end(), blocks[r].begin(), blocks[r].end());
    }
  }
  check(MPI_Bcast(lengths.data(), size_, MPI_INT, 0, MPI_COMM_WORLD), "broadcast of lengths");
  packed.resize(static_cast<std::size_t>(std::accumulate(lengths.begin(), lengths.end(), 0LL)));
  check(MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_BYTE, 0, MPI_COMM_WORLD),
        "broadcast of messages");
  std::vector<std::string> messages;
  std::size_t at = 0;
  for (const int length : lengths) {
    messages.emplace_back(packed.begin() + static_cast<std::ptrdiff_t>(at),
                          packed.begin() + static_cast<std::ptrdiff_t>(at + static_cast<std::size_t>(length)));
    at += static_cast<std::size_t>(length);
  }
  return messages;
}

std::vector<std::uint8_t> MpiSession::broadcast(const std::vector<std::uint8_t>& from_root) const {
  int length = root() ? message_length(from_root.size()) : 0;
  MPI_Request request = MPI_REQUEST_NULL;
  check(MPI_Ibcast(&length, 1, MPI_INT, 0, MPI_COMM_WORLD, &request), "broadcast of a length");
  wait_politely(request, "broadcast of a length");
  std::vector<std::uint8_t> bytes = root() ? from_root : std::vector<std::uint8_t>(static_cast<std::size_t>(length));
  check(MPI_Ibcast(bytes.data(), length, MPI_BYTE, 0, MPI_COMM_WORLD, &request), "broadcast");
  wait_politely(request, "broadcast");
  return bytes;
}

void MpiSession::abort(const std::string& message) const {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();  // MPI_Abort does not return
}

long long MpiSession::sum(long long mine) const {
  long long total = 0;
  check(MPI_Allreduce(&mine, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD), "sum");
  return total;
}

double MpiSession::max(double mine) const {
  double largest = 0;
  check(MPI_Allreduce(&mine, &largest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "max");
  return largest;
}

}  // namespace hrlnav
