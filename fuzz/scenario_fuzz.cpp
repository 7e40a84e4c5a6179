// libFuzzer target for scenario files: YAML parsing, every key's validation, the map
// and world they name. Every input must either load or raise InputError.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "hrlnav/core/error.hpp"
#include "hrlnav/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hrlnav::Scenario scenario = hrlnav::parse_scenario(text, "fuzz.yaml", HRLNAV_FUZZ_DATA_DIR);
    (void)scenario.make_env();
  } catch (const hrlnav::InputError&) {
    // refused with a message naming the field: fine
  }
  return 0;
}
