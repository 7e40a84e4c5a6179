#include "hrlnav/skills/run_checkpoints.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <string>
#include <system_error>
#include <utility>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"

namespace hrlnav {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStateFile = "state.pt";
constexpr const char* kReplayFile = "replay.bin";

bool is_temporary(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.find(".tmp.") != std::string::npos || name.ends_with(".tmp");
}

/// Sizes of a generation's files, as CURRENT records them.
nlohmann::json file_sizes(const fs::path& dir) {
  nlohmann::json sizes = nlohmann::json::object();
  for (const char* name : {kStateFile, kReplayFile}) {
    if (fs::exists(dir / name)) sizes[name] = fs::file_size(dir / name);
  }
  return sizes;
}

}  // namespace

RunCheckpoints::RunCheckpoints(fs::path out) : out_(std::move(out)) {}

fs::path RunCheckpoints::generation_dir(std::uint64_t generation) const {
  return dir() / fmt::format("{:06d}", generation);
}

std::optional<RunCheckpoints::Record> RunCheckpoints::record() const {
  if (!fs::exists(current_file())) return std::nullopt;
  const std::string source = current_file().string();
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(current_file()));
    return Record{j.at("generation").get<std::uint64_t>(), j.value("files", nlohmann::json::object())};
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "generation", "missing or malformed (the run's checkpoint record is damaged)");
  }
}

std::optional<std::uint64_t> RunCheckpoints::current_generation() const {
  const std::optional<Record> r = record();
  return r ? std::optional<std::uint64_t>(r->generation) : std::nullopt;
}

void RunCheckpoints::clean() const {
  std::error_code ec;
  for (const fs::path& folder : {out_, dir()}) {
    if (!fs::is_directory(folder, ec)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      if (is_temporary(entry.path())) fs::remove_all(entry.path());
    }
  }
  if (!fs::is_directory(dir(), ec)) return;
  const std::optional<std::uint64_t> keep = current_generation();
  for (const auto& entry : fs::directory_iterator(dir())) {
    if (!entry.is_directory()) continue;
    if (!keep || entry.path().filename() != generation_dir(*keep).filename()) fs::remove_all(entry.path());
  }
}

std::optional<RunCheckpoints::Generation> RunCheckpoints::current() const {
  const std::optional<Record> current = record();
  if (!current) {
    if (fs::exists(out_ / "checkpoint.pt")) return Generation{out_ / "checkpoint.pt", out_ / "replay.bin", true};
    return std::nullopt;
  }
  const fs::path folder = generation_dir(current->generation);
  for (const auto& [name, size] : current->files.items()) {
    const fs::path file = folder / name;
    std::error_code ec;
    const std::uintmax_t actual = fs::file_size(file, ec);
    if (ec) throw InputError(file.string(), "file", "missing, though " + current_file().string() + " names it");
    if (!size.is_number_unsigned() || actual != size.get<std::uintmax_t>()) {
      throw InputError(
          file.string(), "file",
          fmt::format("has {} bytes, {} recorded {} (damaged on disk?)", actual, current_file().string(), size.dump()));
    }
  }
  return Generation{folder / kStateFile, folder / kReplayFile, false};
}

void RunCheckpoints::save(const std::function<void(const Generation& into)>& write) {
  const std::optional<std::uint64_t> previous = current_generation();
  const std::uint64_t generation = previous ? *previous + 1 : 1;
  const fs::path staging = dir() / fmt::format("{:06d}.tmp", generation);
  fs::remove_all(staging);
  fs::create_directories(staging);
  write(Generation{staging / kStateFile, staging / kReplayFile, false});
  for (const auto& entry : fs::directory_iterator(staging)) sync_to_disk(entry.path());
  const fs::path folder = generation_dir(generation);
  fs::remove_all(folder);
  fs::rename(staging, folder);
  sync_to_disk(dir());
  const nlohmann::json record = {{"generation", generation}, {"files", file_sizes(folder)}};
  write_file_atomically(current_file(), record.dump(2) + "\n");
  if (previous) fs::remove_all(generation_dir(*previous));
  // The layout before generations, replaced now that a generation holds the run.
  std::error_code ec;
  fs::remove(out_ / "checkpoint.pt", ec);
  fs::remove(out_ / "replay.bin", ec);
}

std::uintmax_t RunCheckpoints::current_bytes() const {
  const std::optional<Generation> generation = current();
  if (!generation) return 0;
  std::uintmax_t bytes = 0;
  for (const fs::path& file : {generation->state, generation->replay}) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(file, ec);
    if (!ec) bytes += size;
  }
  return bytes;
}

}  // namespace hrlnav
