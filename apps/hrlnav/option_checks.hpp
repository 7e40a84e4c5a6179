#pragma once
// Checks shared by the sub-commands' options, so that every command refuses the same
// bad values with the option's name: seeds that do not fit, non-finite scales, episode
// and thread counts past what a run can hold, an --out that is a file.
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

namespace hrlnav::cli {

/// Upper bounds on run sizes (documented in docs/CLI.md).
inline constexpr int kMaxEpisodes = 1'000'000;
inline constexpr int kMaxJobs = 256;

/// A seed is a whole number in [0, 2^64): "-1" and "18446744073709551616" are refused
/// instead of wrapping round to 2^64 - 1.
inline CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end) return "expected a whole number in 0-18446744073709551615";
        return "";
      },
      "UINT64");
}

/// A number > 0 that is finite (CLI::PositiveNumber lets NaN through).
inline CLI::Validator positive_finite() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        try {
          std::size_t used = 0;
          value = std::stod(text, &used);
          if (used != text.size()) return "expected a number, got '" + text + "'";
        } catch (const std::exception&) {
          return "expected a number, got '" + text + "'";
        }
        if (!std::isfinite(value) || value <= 0.0) return "expected a finite number > 0, got '" + text + "'";
        return "";
      },
      "POSITIVE");
}

/// An output folder that is not an existing file, checked before any work is done.
inline CLI::Validator output_folder() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::error_code ec;
        const auto status = std::filesystem::status(text, ec);
        if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
          return "'" + text + "' exists and is not a folder";
        }
        return "";
      },
      "DIR");
}

/// An output file whose folder is not an existing file.
inline CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::error_code ec;
        if (std::filesystem::is_directory(text, ec)) return "'" + text + "' is a folder, expected a file name";
        return "";
      },
      "FILE");
}

}  // namespace hrlnav::cli
