#pragma once
// Reading the files users hand us with bounds: regular files only (a FIFO never blocks,
// a device is never read without end), and at most a stated size.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace hrlnav {

/// Size limit for text inputs: configs, scenarios, map YAML, summaries.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;
/// Size limit for map images (a 16,000 x 16,000 PGM is 256 MB).
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{512} << 20;
/// Size limit for tables written by evaluation runs (explanations.csv, episodes.csv).
inline constexpr std::size_t kMaxTableFileBytes = std::size_t{1} << 30;

/// Checks that `path` names a readable regular file of at most `max_bytes` and returns
/// its size. Throws InputError naming the file for a missing file, a directory, FIFO,
/// device or socket, a symbolic-link loop, or a file over the limit.
std::uintmax_t check_regular_file(const std::filesystem::path& path, std::size_t max_bytes);

/// Reads a whole file under the rules of check_regular_file; never blocks.
std::string read_file(const std::filesystem::path& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace hrlnav
