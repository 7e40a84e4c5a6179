#pragma once
// Where the data shipped with hrlnav (configs, worlds, models) is found: beside an
// installed binary (PREFIX/share/hrlnav/), else in the source tree it was built from.
#include <filesystem>
#include <string>

namespace hrlnav {

/// PREFIX/share/hrlnav when the running executable lies in PREFIX/bin and that
/// folder exists; empty otherwise (a build tree).
const std::filesystem::path& installed_data_dir();

/// The folder of data set `name` ("configs", "worlds"): $`env_var` if set, else the
/// installed copy, else `source_dir`.
std::filesystem::path data_dir(const char* env_var, const std::string& name, const std::filesystem::path& source_dir);

/// `file` itself when it exists or is absolute; a relative path found only under the
/// installed data folder ("models/high.pt" from any directory) is taken from there.
std::filesystem::path installed_or_given(const std::filesystem::path& file);

}  // namespace hrlnav
