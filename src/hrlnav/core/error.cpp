#include "hrlnav/core/error.hpp"

namespace hrlnav {

namespace {
std::string compose(const std::string& source, const std::string& field, const std::string& problem) {
  std::string msg = source;
  if (!field.empty()) msg += ": " + field;
  msg += ": " + problem;
  return msg;
}
}  // namespace

InputError::InputError(std::string source, std::string field, const std::string& problem)
    : std::runtime_error(compose(source, field, problem)), source_(std::move(source)), field_(std::move(field)) {}

}  // namespace hrlnav
