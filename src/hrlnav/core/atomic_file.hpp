#pragma once
// Writing output files so that a crash, Ctrl-C or power cut never leaves a half-written
// file: write to a temporary sibling, sync it to disk, rename it over the target (atomic
// on POSIX) and sync the folder, so that the new name survives too.
#include <filesystem>
#include <functional>
#include <string_view>

namespace hrlnav {

/// Flushes a file's (or a folder's) contents to disk (fsync); throws std::runtime_error.
void sync_to_disk(const std::filesystem::path& path);

/// Calls write(tmp_path) and, if it returns without throwing, renames tmp_path to
/// `path`. On failure the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& tmp_path)>& write);

/// Writes `contents` to `path` atomically.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace hrlnav
