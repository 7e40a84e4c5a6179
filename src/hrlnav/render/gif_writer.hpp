#pragma once
// Animated GIFs of episodes (libcgif), written to a temporary file and renamed into
// place by finish(), so an interrupted run never leaves a half-written GIF.
#include <filesystem>
#include <memory>

#include "hrlnav/render/image.hpp"

struct st_gif;

namespace hrlnav {

class GifWriter {
 public:
  /// Frames must all be width x height; each is shown for delay_cs hundredths of a second.
  GifWriter(std::filesystem::path path, int width, int height, int delay_cs);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void add_frame(const Image& frame);
  /// Completes the file. Without it, the destructor discards the partial GIF.
  void finish();
  int frames() const noexcept { return frames_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path tmp_;
  int width_;
  int height_;
  int delay_cs_;
  int frames_ = 0;
  st_gif* gif_ = nullptr;
};

}  // namespace hrlnav
