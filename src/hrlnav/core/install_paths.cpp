#include "hrlnav/core/install_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace hrlnav {

namespace {

std::filesystem::path find_installed_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec || exe.parent_path().filename() != "bin") return {};
  const std::filesystem::path data = exe.parent_path().parent_path() / "share" / "hrlnav";
  return std::filesystem::is_directory(data, ec) ? data : std::filesystem::path{};
}

}  // namespace

const std::filesystem::path& installed_data_dir() {
  static const std::filesystem::path dir = find_installed_data_dir();
  return dir;
}

std::filesystem::path data_dir(const char* env_var, const std::string& name, const std::filesystem::path& source_dir) {
  if (const char* env = std::getenv(env_var); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  if (const auto& installed = installed_data_dir();
      !installed.empty() && std::filesystem::is_directory(installed / name, ec)) {
    return installed / name;
  }
  return source_dir;
}

std::filesystem::path installed_or_given(const std::filesystem::path& file) {
  std::error_code ec;
  if (file.is_absolute() || file.empty() || std::filesystem::exists(file, ec)) return file;
  const auto& installed = installed_data_dir();
  if (!installed.empty() && std::filesystem::exists(installed / file, ec)) return installed / file;
  return file;
}

}  // namespace hrlnav
