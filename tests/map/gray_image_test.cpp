#include "hrlnav/map/gray_image.hpp"

#include <gtest/gtest.h>

#include <png.h>

#include <cstring>
#include <string>

#include "hrlnav/core/error.hpp"

#include "support/expect_input_error.hpp"

namespace hrlnav {
namespace {

void expect_error(const std::string& bytes, const std::string& field) {
  testing::expect_input_error([&] { decode_gray_image(bytes, "test.pgm"); }, "test.pgm", field, bytes);
}

TEST(DecodePgm, BinaryEightBit) {
  const std::string bytes = std::string("P5\n# comment\n3 2\n255\n") + std::string("\x00\x80\xff\x01\x02\x03", 6);
  const GrayImage img = decode_pgm(bytes, "t");
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  EXPECT_EQ(img.value[0], 0.0);
  EXPECT_EQ(img.value[1], 128.0);
  EXPECT_EQ(img.value[2], 255.0);
  EXPECT_EQ(img.value[5], 3.0);
  EXPECT_TRUE(img.opaque.empty());
}

TEST(DecodePgm, BinarySixteenBitScalesToEightBitRange) {
  const std::string bytes = std::string("P5 2 1 65535\n") + std::string("\xff\xff\x00\x00", 4);
  const GrayImage img = decode_pgm(bytes, "t");
  EXPECT_EQ(img.value[0], 255.0);
  EXPECT_EQ(img.value[1], 0.0);
}

TEST(DecodePgm, Ascii) {
  const GrayImage img = decode_pgm("P2\n2 2\n15\n0 15\n# c\n7 15\n", "t");
  EXPECT_EQ(img.value[1], 255.0);
  EXPECT_EQ(img.value[2], 7.0 * 17.0);
}

TEST(DecodePgm, BadInputNamesTheField) {
  expect_error("P6\n1 1\n255\n\x00", "magic");
  expect_error("hello", "magic");
  expect_error("P5\n", "width");
  expect_error("P5\n4 x\n255\n", "height");
  expect_error("P5\n4 4\n0\n", "maxval");
  expect_error("P5\n4 4\n70000\n", "maxval");
  expect_error("P5\n0 4\n255\n", "width/height");
  expect_error("P5\n100000 100000\n255\n", "width/height");
  expect_error("P5\n4 4\n255\n\x01\x02", "pixels");  // truncated raster
  expect_error("P2\n2 1\n10\n3 11\n", "pixels");     // value above maxval
  expect_error("P2\n2 2\n10\n3 1 2\n", "pixels");    // truncated ASCII
  expect_error("P5\n99999999999999999999999 1\n255\n", "width");
}

std::string encode_png_rgba(int w, int h, const std::vector<unsigned char>& rgba) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(w);
  image.height = static_cast<png_uint_32>(h);
  image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  EXPECT_NE(png_image_write_to_memory(&image, nullptr, &size, 0, rgba.data(), 0, nullptr), 0);
  std::string out(size, '\0');
  EXPECT_NE(png_image_write_to_memory(&image, out.data(), &size, 0, rgba.data(), 0, nullptr), 0);
  out.resize(size);
  return out;
}

TEST(DecodePng, AveragesChannelsAndReadsAlpha) {
  const std::string png = encode_png_rgba(2, 1, {255, 255, 255, 255, 30, 60, 90, 0});
  const GrayImage img = decode_gray_image(png, "t.png");
  ASSERT_EQ(img.width, 2);
  EXPECT_EQ(img.value[0], 255.0);
  EXPECT_NEAR(img.value[1], 60.0, 1e-9);
  ASSERT_EQ(img.opaque.size(), 2U);
  EXPECT_TRUE(img.opaque[0]);
  EXPECT_FALSE(img.opaque[1]);
}

TEST(DecodePng, CorruptPngIsAnError) {
  std::string png = encode_png_rgba(2, 2, std::vector<unsigned char>(16, 200));
  png.resize(png.size() / 2);
  EXPECT_THROW(decode_gray_image(png, "t.png"), InputError);
}

}  // namespace
}  // namespace hrlnav
