#pragma once
// Checking a zip archive (LibTorch's checkpoint and model container) before anything
// trusts it: LibTorch's reader skips the CRC-32 checks and follows sizes and offsets as
// written, so a truncated or corrupted file can load garbage weights or crash the reader.
#include <cstdint>
#include <filesystem>

namespace hrlnav {

/// Limits on what check_zip_archive accepts.
struct ZipLimits {
  std::uint64_t max_file_bytes = std::uint64_t{4} << 30;   ///< the archive itself
  std::uint64_t max_total_bytes = std::uint64_t{8} << 30;  ///< its entries, uncompressed
  std::int64_t max_entries = 100000;
};

/// Verifies that `path` is a regular file holding a consistent zip archive whose every
/// entry reads back whole with a matching CRC-32, within `limits`. Throws InputError
/// naming the file (and the entry) otherwise.
void check_zip_archive(const std::filesystem::path& path, const ZipLimits& limits = {});

}  // namespace hrlnav
