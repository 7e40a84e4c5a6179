// libFuzzer target for the map loader: YAML metadata, PGM and PNG decoding, and the
// image-to-occupancy conversion. Every input must either load or raise InputError.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hrlnav/core/error.hpp"
#include "hrlnav/map/ros_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // First byte picks the target; the rest is the input.
  const std::string_view input(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 3) {
      case 0: {
        const hrlnav::RosMapMetadata meta = hrlnav::parse_ros_map_yaml(std::string(input), "fuzz.yaml");
        hrlnav::GrayImage img;
        img.width = 3;
        img.height = 2;
        img.value = {0, 100, 205, 254, 255, 30};
        (void)hrlnav::occupancy_from_image(img, meta, {}, "fuzz.yaml");
        break;
      }
      case 1: {
        const hrlnav::GrayImage img = hrlnav::decode_gray_image(input, "fuzz.pgm");
        hrlnav::RosMapMetadata meta;
        meta.resolution = 0.05;
        (void)hrlnav::occupancy_from_image(img, meta, {}, "fuzz.pgm");
        break;
      }
      default: (void)hrlnav::decode_png(input, "fuzz.png"); break;
    }
  } catch (const hrlnav::InputError&) {
    // Expected for malformed input.
  }
  return 0;
}
