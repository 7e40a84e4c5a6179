#pragma once
// What a configuration's validate() says about it, for the tests that check every
// field of a layer's configuration is named when out of range.
#include <stdexcept>
#include <string>

namespace hrlnav::testing {

/// The message of the std::invalid_argument that validate(config) throws, or
/// "accepted" if it does not (validate is found by argument-dependent lookup).
template <class Config>
std::string validation_error(const Config& config) {
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace hrlnav::testing
