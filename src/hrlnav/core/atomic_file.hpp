#pragma once
// Writing output files so that a crash or Ctrl-C never leaves a half-written file:
// write to a temporary sibling, then rename over the target (atomic on POSIX).
#include <filesystem>
#include <functional>
#include <string_view>

namespace hrlnav {

/// Calls write(tmp_path) and, if it returns without throwing, renames tmp_path to
/// `path`. On failure the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp_path)>& write);

/// Writes `contents` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/// Reads a whole file; throws InputError naming the file if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace hrlnav
