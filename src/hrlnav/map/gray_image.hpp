#pragma once
// Decoding the images of ROS map_server maps: PGM (P5 binary, P2 ASCII; 8 or 16 bit)
// and PNG (through libpng). PGM is parsed here because it is a few lines of format
// and we want errors that name the file and the exact header field.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hrlnav {

/// An image as map_server sees it: per pixel the average of the colour channels
/// scaled to [0, 255], and an opacity flag (false only for transparent PNG pixels).
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<float> value;  ///< row-major, row 0 at the top, values in [0, 255]
  std::vector<bool> opaque;  ///< empty when the image has no alpha channel
};

/// Images larger than this (in pixels) are refused as absurd.
inline constexpr std::uint64_t kMaxImagePixels = 1ULL << 26;  // 8192 x 8192

/// Decodes a PGM image held in memory; `source` names it in errors.
GrayImage decode_pgm(std::string_view bytes, const std::string& source);
/// Decodes a PNG image held in memory; `source` names it in errors.
GrayImage decode_png(std::string_view bytes, const std::string& source);
/// Reads a PGM or PNG file, chosen by its magic bytes.
GrayImage load_gray_image(const std::filesystem::path& path);
/// Decodes PGM or PNG bytes, chosen by their magic bytes.
GrayImage decode_gray_image(std::string_view bytes, const std::string& source);

}  // namespace hrlnav
