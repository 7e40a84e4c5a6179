#include "hrlnav/render/gif_writer.hpp"

#include <cgif.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace hrlnav {

namespace {

// A fixed 6 x 7 x 6 colour cube (252 colours): frames need no per-frame
// quantisation and consecutive frames share the palette, which keeps GIFs small.
constexpr int kR = 6;
constexpr int kG = 7;
constexpr int kB = 6;

std::vector<std::uint8_t> cube_palette() {
  std::vector<std::uint8_t> p;
  for (int r = 0; r < kR; ++r) {
    for (int g = 0; g < kG; ++g) {
      for (int b = 0; b < kB; ++b) {
        p.push_back(static_cast<std::uint8_t>(r * 255 / (kR - 1)));
        p.push_back(static_cast<std::uint8_t>(g * 255 / (kG - 1)));
        p.push_back(static_cast<std::uint8_t>(b * 255 / (kB - 1)));
      }
    }
  }
  return p;
}

std::uint8_t cube_index(std::uint32_t argb) {
  const std::uint32_t r = (argb >> 16U) & 0xFFU;
  const std::uint32_t g = (argb >> 8U) & 0xFFU;
  const std::uint32_t b = argb & 0xFFU;
  const std::uint32_t ri = (r * (kR - 1) + 127) / 255;
  const std::uint32_t gi = (g * (kG - 1) + 127) / 255;
  const std::uint32_t bi = (b * (kB - 1) + 127) / 255;
  return static_cast<std::uint8_t>((ri * kG + gi) * kB + bi);
}

}  // namespace

GifWriter::GifWriter(std::filesystem::path path, int width, int height, int delay_cs)
    : path_(std::move(path)), width_(width), height_(height), delay_cs_(delay_cs) {
  if (width < 1 || height < 1 || width > 65535 || height > 65535)
    throw std::invalid_argument("GifWriter: bad frame size");
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path());
  tmp_ = path_;
  tmp_ += ".tmp." + std::to_string(::getpid());
  static std::vector<std::uint8_t> palette = cube_palette();  // cgif keeps the pointer
  CGIF_Config config;
  std::memset(&config, 0, sizeof config);
  config.pGlobalPalette = palette.data();
  config.numGlobalPaletteEntries = static_cast<std::uint16_t>(palette.size() / 3);
  config.path = tmp_.c_str();
  config.attrFlags = CGIF_ATTR_IS_ANIMATED;
  config.width = static_cast<std::uint16_t>(width);
  config.height = static_cast<std::uint16_t>(height);
  config.numLoops = CGIF_INFINITE_LOOP;
  gif_ = cgif_newgif(&config);
  if (gif_ == nullptr) throw std::runtime_error(path_.string() + ": cannot create GIF");
}

GifWriter::~GifWriter() {
  if (gif_ != nullptr) {
    cgif_close(gif_);
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
  }
}

void GifWriter::add_frame(const Image& frame) {
  if (gif_ == nullptr) throw std::logic_error("GifWriter: already finished");
  if (frame.width != width_ || frame.height != height_) throw std::invalid_argument("GifWriter: frame size changed");
  std::vector<std::uint8_t> indices(frame.argb.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = cube_index(frame.argb[i]);
  CGIF_FrameConfig fc;
  std::memset(&fc, 0, sizeof fc);
  fc.pImageData = indices.data();
  fc.delay = static_cast<std::uint16_t>(delay_cs_);
  fc.genFlags = CGIF_FRAME_GEN_USE_DIFF_WINDOW;
  if (cgif_addframe(gif_, &fc) != CGIF_OK) throw std::runtime_error(path_.string() + ": cannot add GIF frame");
  ++frames_;
}

void GifWriter::finish() {
  if (gif_ == nullptr) return;
  const int rc = cgif_close(gif_);
  gif_ = nullptr;
  if (rc != CGIF_OK) {
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
    throw std::runtime_error(path_.string() + ": cannot write GIF");
  }
  std::filesystem::rename(tmp_, path_);
}

}  // namespace hrlnav
