#include "hrlnav/map/gray_image.hpp"

#include <png.h>

#include <cctype>
#include <charconv>
#include <cstring>

#include "hrlnav/core/error.hpp"
#include "hrlnav/core/file_reading.hpp"

namespace hrlnav {

namespace {

/// Reads the whitespace/comment-separated tokens of a PGM header.
class PgmHeaderReader {
 public:
  PgmHeaderReader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  std::uint64_t number(const char* field) {
    skip_space_and_comments();
    const char* begin = bytes_.data() + pos_;
    const char* end = bytes_.data() + bytes_.size();
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(begin, end, v);
    if (ec == std::errc::result_out_of_range) throw InputError(source_, field, "number out of range");
    if (ec != std::errc() || ptr == begin) {
      throw InputError(source_, field, pos_ >= bytes_.size() ? "file is truncated" : "expected a non-negative integer");
    }
    pos_ = static_cast<std::size_t>(ptr - bytes_.data());
    return v;
  }

  /// After maxval exactly one whitespace byte separates header and raster.
  void single_whitespace(const char* field) {
    if (pos_ >= bytes_.size() || std::isspace(static_cast<unsigned char>(bytes_[pos_])) == 0) {
      throw InputError(source_, field, "expected whitespace after the header");
    }
    ++pos_;
  }
  std::size_t position() const noexcept { return pos_; }
  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
        ++pos_;
      } else {
        break;
      }
    }
  }

 private:
  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 2;  // after the magic
};

void check_dimensions(std::uint64_t w, std::uint64_t h, const std::string& source) {
  if (w == 0 || h == 0) throw InputError(source, "width/height", "image has zero size");
  if (w > 65536 || h > 65536 || w * h > kMaxImagePixels) {
    throw InputError(source, "width/height",
                     "absurd image size " + std::to_string(w) + "x" + std::to_string(h) + " (limit 2^26 pixels)");
  }
}

}  // namespace

GrayImage decode_pgm(std::string_view bytes, const std::string& source) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    throw InputError(source, "magic", "not a PGM image (expected 'P5' or 'P2')");
  }
  const bool ascii = bytes[1] == '2';
  PgmHeaderReader header(bytes, source);
  const std::uint64_t w = header.number("width");
  const std::uint64_t h = header.number("height");
  check_dimensions(w, h, source);
  const std::uint64_t maxval = header.number("maxval");
  if (maxval == 0 || maxval > 65535)
    throw InputError(source, "maxval", "must be in 1..65535, got " + std::to_string(maxval));

  const std::size_t n = static_cast<std::size_t>(w * h);
  // Check the data can be there before allocating for it (a header may lie).
  const std::size_t min_bytes = ascii ? 2 * n - 1 : n * (maxval > 255 ? 2 : 1);
  if (bytes.size() < header.position() + min_bytes) {
    throw InputError(
        source, "pixels",
        "file is truncated: the header promises " + std::to_string(w) + "x" + std::to_string(h) + " pixels");
  }
  GrayImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.value.resize(n);
  const double scale = 255.0 / static_cast<double>(maxval);

  if (ascii) {
    PgmHeaderReader body = header;
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t v = body.number("pixels");
      if (v > maxval) throw InputError(source, "pixels", "value " + std::to_string(v) + " exceeds maxval");
      img.value[i] = static_cast<float>(static_cast<double>(v) * scale);
    }
    return img;
  }

  header.single_whitespace("maxval");
  const std::size_t bytes_per_pixel = maxval > 255 ? 2 : 1;
  const std::size_t start = header.position();
  const std::size_t need = n * bytes_per_pixel;
  if (bytes.size() - start < need) {
    throw InputError(source, "pixels",
                     "file is truncated: " + std::to_string(bytes.size() - start) + " raster bytes, expected " +
                         std::to_string(need));
  }
  const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + start);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t v = raster[i * bytes_per_pixel];
    if (bytes_per_pixel == 2) v = (v << 8U) | raster[i * 2 + 1];
    if (v > maxval) throw InputError(source, "pixels", "value " + std::to_string(v) + " exceeds maxval");
    img.value[i] = static_cast<float>(static_cast<double>(v) * scale);
  }
  return img;
}

GrayImage decode_png(std::string_view bytes, const std::string& source) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()) == 0) {
    throw InputError(source, "png", std::string("cannot decode PNG: ") + image.message);
  }
  try {
    check_dimensions(image.width, image.height, source);
  } catch (...) {
    png_image_free(&image);
    throw;
  }
  const bool has_alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  image.format = PNG_FORMAT_RGBA;
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(image));
  if (png_image_finish_read(&image, nullptr, rgba.data(), 0, nullptr) == 0) {
    std::string msg = image.message;
    png_image_free(&image);
    throw InputError(source, "png", "cannot decode PNG: " + msg);
  }
  GrayImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  const std::size_t n = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
  img.value.resize(n);
  if (has_alpha) img.opaque.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const png_byte* p = &rgba[i * 4];
    img.value[i] = static_cast<float>((static_cast<double>(p[0]) + p[1] + p[2]) / 3.0);
    if (has_alpha) img.opaque[i] = p[3] == 255;
  }
  return img;
}

GrayImage decode_gray_image(std::string_view bytes, const std::string& source) {
  static constexpr unsigned char kPngMagic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kPngMagic, 8) == 0) return decode_png(bytes, source);
  if (bytes.size() >= 2 && bytes[0] == 'P') return decode_pgm(bytes, source);
  throw InputError(source, "magic", "not a PGM (P5/P2) or PNG image");
}

GrayImage load_gray_image(const std::filesystem::path& path) {
  const std::string bytes = read_file(path, kMaxImageFileBytes);
  return decode_gray_image(bytes, path.string());
}

}  // namespace hrlnav
