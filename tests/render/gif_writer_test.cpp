#include "hrlnav/render/gif_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

Image solid(int w, int h, std::uint32_t argb) {
  Image img;
  img.width = w;
  img.height = h;
  img.argb.assign(static_cast<std::size_t>(w * h), argb);
  return img;
}

TEST(GifWriter, WritesAnAnimatedGif) {
  const fs::path out = fs::temp_directory_path() / "hrlnav_test.gif";
  fs::remove(out);
  {
    GifWriter gif(out, 16, 8, 20);
    gif.add_frame(solid(16, 8, 0xFFFFFFFF));
    gif.add_frame(solid(16, 8, 0xFFFF0000));
    gif.add_frame(solid(16, 8, 0xFF00FF00));
    EXPECT_FALSE(fs::exists(out));  // not before finish()
    gif.finish();
    EXPECT_EQ(gif.frames(), 3);
  }
  std::ifstream in(out, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 20U);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(static_cast<unsigned char>(bytes[6]), 16);        // logical width, little endian
  EXPECT_EQ(static_cast<unsigned char>(bytes.back()), 0x3B);  // trailer
  EXPECT_NE(bytes.find("NETSCAPE2.0"), std::string::npos);    // looping animation
  fs::remove(out);
}

TEST(GifWriter, AbandonedGifLeavesNoFile) {
  const fs::path out = fs::temp_directory_path() / "hrlnav_abandoned.gif";
  fs::remove(out);
  {
    GifWriter gif(out, 4, 4, 10);
    gif.add_frame(solid(4, 4, 0xFF000000));
    EXPECT_THROW(gif.add_frame(solid(5, 4, 0xFF000000)), std::invalid_argument);
  }
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_EQ(e.path().filename().string().rfind("hrlnav_abandoned.gif.tmp", 0), std::string::npos);
  }
}

}  // namespace
}  // namespace hrlnav
