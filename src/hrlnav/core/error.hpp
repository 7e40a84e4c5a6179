#pragma once
// Errors for bad input: every message names the file (or source) and the field.
#include <stdexcept>
#include <string>

namespace hrlnav {

/// Malformed user input (a map, config, scenario or checkpoint). what() reads
/// "<source>: <field>: <problem>", so the user knows where to look.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string field, const std::string& problem);
  const std::string& source() const noexcept { return source_; }
  const std::string& field() const noexcept { return field_; }

 private:
  std::string source_;
  std::string field_;
};

}  // namespace hrlnav
