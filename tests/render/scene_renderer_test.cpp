#include "hrlnav/render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <png.h>

#include <cstring>
#include <filesystem>

namespace hrlnav {
namespace {

namespace fs = std::filesystem;

struct Rgba {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> px;
  const unsigned char* at(int x, int y) const { return &px[static_cast<std::size_t>((y * width + x) * 4)]; }
};

Rgba read_png(const fs::path& p) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  EXPECT_NE(png_image_begin_read_from_file(&image, p.c_str()), 0);
  image.format = PNG_FORMAT_RGBA;
  Rgba out;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.px.resize(PNG_IMAGE_SIZE(image));
  EXPECT_NE(png_image_finish_read(&image, nullptr, out.px.data(), 0, nullptr), 0);
  return out;
}

TEST(RenderPng, DrawsMapRobotAndGoalWhereTheyAre) {
  OccupancyGrid g(GridGeometry{100, 50, 0.1, {0, 0}});     // 10 m x 5 m
  g.fill_rect({0, 0}, {9, 49}, OccupancyGrid::kOccupied);  // wall: x in [0, 1) m
  Scene s;
  s.map = &g;
  s.robot = RobotView{{5.0, 2.5, 0.0}, {-0.7, 0.3, -0.4, 0.4}, {-0.7, 0.6, -0.6, 0.6}, {-0.7, 1.1, -1.1, 1.1}};
  s.goal = Vec2{8.5, 4.0};
  s.goal_tolerance = 0.3;
  const fs::path out = fs::temp_directory_path() / "hrlnav_render_test.png";
  render_png(s, {.pixels_per_metre = 10.0}, out);
  const Rgba img = read_png(out);
  ASSERT_EQ(img.width, 100);
  ASSERT_EQ(img.height, 50);
  const auto* wall = img.at(5, 25);
  EXPECT_LT(wall[0], 100);  // dark
  const auto* free_px = img.at(30, 10);
  EXPECT_GT(free_px[0], 240);         // white
  const auto* body = img.at(48, 25);  // robot body around x = 4.8 m
  EXPECT_GT(body[2], body[0] + 60);   // blue
  const auto* goal = img.at(85, 10);  // y = 4 m is 10 px from the top
  EXPECT_GT(goal[1], goal[0] + 30);   // green
  fs::remove(out);
}

TEST(RenderScene, LabelsAreDrawnWhereTheyArePinnedAndUpright) {
  OccupancyGrid g(GridGeometry{200, 100, 0.1, {0, 0}});  // 20 m x 10 m, all free
  Scene s;
  s.map = &g;
  s.labels = {{{5.0, 7.5}, "A"}};
  const Image img = render_scene(s, {.pixels_per_metre = 10.0});
  // (5, 7.5) m is pixel (50, 25): the disc's rim is dark, the text dark, the rest white.
  int dark_near = 0, dark_far = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const bool dark = (img.at(x, y) & 0xFFU) < 100;
      const bool near = std::abs(x - 50) <= 12 && std::abs(y - 25) <= 12;
      (near ? dark_near : dark_far) += dark ? 1 : 0;
    }
  }
  EXPECT_GT(dark_near, 20) << "rim and letter";
  EXPECT_EQ(dark_far, 0);
  // Upright: the letter "A" has its apex on top, so its top rows are narrower than its bottom rows.
  auto dark_in_row = [&](int y) {
    int n = 0;
    for (int x = 44; x <= 56; ++x) n += (img.at(x, y) & 0xFFU) < 100 ? 1 : 0;
    return n;
  };
  int top = -1, bottom = -1;
  for (int y = 19; y <= 31; ++y) {
    if (dark_in_row(y) > 0 && dark_in_row(y) < 6) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  ASSERT_GE(top, 0);
  int widest = top;
  for (int y = top; y <= bottom; ++y) widest = dark_in_row(y) >= dark_in_row(widest) ? y : widest;
  EXPECT_GT(widest, top) << "the letter's widest row is below its top";
}

TEST(RenderPng, RejectsEmptySceneAndAbsurdScale) {
  Scene s;
  EXPECT_THROW(render_png(s, {}, "x.png"), std::invalid_argument);
  OccupancyGrid g(GridGeometry{10, 10, 1.0, {0, 0}});
  s.map = &g;
  EXPECT_THROW(render_png(s, {.pixels_per_metre = 1e6}, "x.png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists("x.png"));
}

}  // namespace
}  // namespace hrlnav

#include "hrlnav/render/value_panel.hpp"

namespace hrlnav {
namespace {

TEST(ValuePanel, AddsAPanelWhoseBarsGrowWithTheValues) {
  Image frame;
  frame.width = 100;
  frame.height = 80;
  frame.argb.assign(100 * 80, 0xFF102030U);
  const std::vector<std::string> names = {"a", "b"};
  const Image small = with_value_panel(frame, "t", names, {0.0, 0.02}, 0.2, 280);
  const Image large = with_value_panel(frame, "t", names, {0.2, 0.02}, 0.2, 280);
  EXPECT_EQ(small.width, 380);
  EXPECT_GE(small.height, 80);
  EXPECT_EQ(small.at(10, 10), 0xFF102030U) << "the frame is kept";
  // Bar "a": empty at 0, full at the maximum; count bar-coloured pixels in its row.
  const auto bar_pixels = [](const Image& img, int y) {
    int n = 0;
    for (int x = 100; x < img.width; ++x) n += (img.at(x, y) & 0x00FFFFFFU) == 0x3380CCU ? 1 : 0;
    return n;
  };
  EXPECT_EQ(bar_pixels(small, 61), 0);
  EXPECT_GT(bar_pixels(large, 61), 100);
  EXPECT_THROW(with_value_panel(frame, "t", names, {0.1}, 0.2), std::invalid_argument);
}

}  // namespace
}  // namespace hrlnav
