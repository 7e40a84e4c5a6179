// Draws the three built-in evaluation worlds (corridor, building, mall) as ROS
// map_server maps: worlds/NAME/map.png + map.yaml. Modelled on the paper's
// evaluation environments, drawn from simple primitives so that they are ours.
// Usage: make_worlds OUTPUT_DIR   (the repository ships the result in worlds/)
#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "hrlnav/core/atomic_file.hpp"
#include "hrlnav/map/occupancy_grid.hpp"

namespace {

using hrlnav::CellIndex;
using hrlnav::GridGeometry;
using hrlnav::OccupancyGrid;

/// A drawing surface in metres over an occupancy grid.
class Canvas {
 public:
  Canvas(double width_m, double height_m, double resolution = 0.05)
      : grid_(GridGeometry{static_cast<int>(std::lround(width_m / resolution)),
                           static_cast<int>(std::lround(height_m / resolution)),
                           resolution,
                           {0, 0}},
              OccupancyGrid::kFree) {}

  /// Solid rectangle [x0, x1] x [y0, y1] (metres).
  void block(double x0, double y0, double x1, double y1) { set(x0, y0, x1, y1, OccupancyGrid::kOccupied); }
  /// Free rectangle (cuts doors and openings).
  void clear(double x0, double y0, double x1, double y1) { set(x0, y0, x1, y1, OccupancyGrid::kFree); }
  /// Horizontal / vertical wall of thickness t.
  void hwall(double x0, double x1, double y, double t = 0.2) { block(x0, y - t / 2, x1, y + t / 2); }
  void vwall(double x, double y0, double y1, double t = 0.2) { block(x - t / 2, y0, x + t / 2, y1); }
  void border(double t = 0.3) {
    const double w = grid_.geometry().width_m();
    const double h = grid_.geometry().height_m();
    block(0, 0, w, t);
    block(0, h - t, w, h);
    block(0, 0, t, h);
    block(w - t, 0, w, h);
  }
  const OccupancyGrid& grid() const { return grid_; }

 private:
  void set(double x0, double y0, double x1, double y1, std::int8_t v) {
    const double r = grid_.resolution();
    grid_.fill_rect({static_cast<int>(std::floor(x0 / r)), static_cast<int>(std::floor(y0 / r))},
                    {static_cast<int>(std::ceil(x1 / r)) - 1, static_cast<int>(std::ceil(y1 / r)) - 1}, v);
  }
  OccupancyGrid grid_;
};

void write_map(const Canvas& canvas, const std::filesystem::path& dir) {
  const OccupancyGrid& g = canvas.grid();
  std::vector<unsigned char> pixels(g.cells().size());
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const int row = g.height() - 1 - y;  // image rows grow downwards
      pixels[static_cast<std::size_t>(row * g.width() + x)] = g.is_obstacle(CellIndex{x, y}) ? 0 : 254;
    }
  }
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(g.width());
  image.height = static_cast<png_uint_32>(g.height());
  image.format = PNG_FORMAT_GRAY;
  std::filesystem::create_directories(dir);
  hrlnav::write_atomically(dir / "map.png", [&](const std::filesystem::path& tmp) {
    if (png_image_write_to_file(&image, tmp.c_str(), 0, pixels.data(), 0, nullptr) == 0) {
      throw std::runtime_error(tmp.string() + ": " + image.message);
    }
  });
  char yaml[256];
  std::snprintf(yaml, sizeof yaml,
                "image: map.png\nresolution: %.3f\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
                "free_thresh: 0.196\n",
                g.resolution());
  hrlnav::write_file_atomically(dir / "map.yaml", yaml);
  std::printf("%s: %d x %d cells (%.1f x %.1f m)\n", dir.c_str(), g.width(), g.height(), g.geometry().width_m(),
              g.geometry().height_m());
}

/// Two 3 m corridors joined at one end only: the long wall between them forces
/// the robot around (the paper's corridor world).
Canvas corridor() {
  Canvas c(34.0, 15.0);
  c.block(0, 0, 34, 15);
  c.clear(0.3, 1.0, 33.7, 4.0);    // lower corridor
  c.clear(0.3, 10.0, 33.7, 13.0);  // upper corridor
  c.clear(30.2, 1.0, 33.7, 13.0);  // the only connection, at the far end
  // Door recesses and a service niche along the corridors.
  for (double x = 4.0; x < 28.0; x += 5.5) {
    c.clear(x, 4.0, x + 1.2, 4.6);
    c.clear(x + 2.0, 0.4, x + 3.2, 1.0);
    c.clear(x + 1.0, 9.4, x + 2.2, 10.0);
    c.clear(x + 2.5, 13.0, x + 3.7, 13.6);
  }
  c.block(15.0, 1.0, 16.2, 1.5);    // a bench
  c.block(22.0, 12.5, 23.0, 13.0);  // a cabinet
  // A pillar in the connection, leaving a 2.3 m passage beside the long wall's end: the
  // collision footprint is 1.2 m wide and the scan noise reaches ~0.15 m (3 sigma), so
  // in 1.3-1.4 m gaps either side of a pillar in the middle a robot driving dead
  // straight through crashed most of the time.
  c.block(32.5, 6.5, 33.3, 7.3);
  c.border();
  return c;
}

/// An office floor: a cross of corridors, offices with doors, furniture.
Canvas building() {
  Canvas c(40.0, 28.0);
  c.border();
  c.hwall(0, 40, 12.5);  // the east-west corridor between y = 12.5 and 15.5
  c.hwall(0, 40, 15.5);
  c.vwall(19.0, 0, 12.5);  // the north-south corridor between x = 19 and 22
  c.vwall(22.0, 0, 12.5);
  c.vwall(19.0, 15.5, 28);
  c.vwall(22.0, 15.5, 28);
  c.clear(18.9, 12.4, 22.1, 15.6);
  // Offices: walls every 6.3 m, a 1.8 m door onto the corridor each (the robot's
  // collision footprint is 1.2 m wide).
  for (const double x : {6.3, 12.6, 28.3, 34.6}) {
    c.vwall(x, 0, 12.5);
    c.vwall(x, 15.5, 28);
  }
  const double rooms[] = {0.3, 6.3, 12.6, 22.0, 28.3, 34.6};
  const double ends[] = {6.3, 12.6, 19.0, 28.3, 34.6, 39.7};
  for (int i = 0; i < 6; ++i) {
    const double door = 0.5 * (rooms[i] + ends[i]) - 0.9;
    c.clear(door, 12.3, door + 1.8, 12.7);  // south rooms
    c.clear(door, 15.3, door + 1.8, 15.7);  // north rooms
    // Furniture: a desk block in each room. The north rooms' desks stand against the
    // east wall: centred across the room, the one in the goal's office left 1.4 m and
    // 1.1 m beside it for the 1.2 m wide collision footprint.
    c.block(rooms[i] + 1.2, 4.0, rooms[i] + 2.6, 7.0);
    c.block(ends[i] - 2.5, 21.0, ends[i], 22.2);
  }
  // Doors from the north-south corridor into the side halls.
  c.clear(18.8, 5.0, 19.2, 6.8);
  c.clear(21.8, 20.0, 22.2, 21.8);
  c.block(20.0, 3.0, 21.0, 3.8);  // a printer in the corridor
  return c;
}

/// A shopping mall: a wide hall with pillars, an atrium void, kiosks, and shop
/// fronts along both long walls.
Canvas mall() {
  Canvas c(60.0, 40.0);
  c.border();
  // Shops, 6 m deep, 7.5 m wide, with 4.5 m open fronts.
  for (double x = 0.3; x < 59.0; x += 7.5) {
    c.vwall(x, 0.3, 6.5);
    c.vwall(x, 33.5, 39.7);
    c.hwall(x, x + 1.5, 6.5);
    c.hwall(x + 6.0, x + 7.5, 6.5);
    c.hwall(x, x + 1.5, 33.5);
    c.hwall(x + 6.0, x + 7.5, 33.5);
    c.block(x + 2.0, 1.0, x + 5.5, 2.2);  // a counter at the back of each shop
    c.block(x + 2.0, 37.8, x + 5.5, 39.0);
  }
  // Pillars on a grid in the hall.
  for (double x = 6.0; x < 58.0; x += 8.0) {
    for (const double y : {11.0, 29.0}) c.block(x - 0.3, y - 0.3, x + 0.3, y + 0.3);
  }
  c.block(24.0, 17.0, 36.0, 23.0);  // the atrium void, with its railing
  c.block(10.0, 18.5, 12.5, 21.5);  // kiosks and benches
  c.block(47.0, 18.0, 49.0, 22.0);
  c.block(17.0, 14.0, 19.5, 14.6);
  c.block(40.0, 25.5, 42.5, 26.1);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path out = argv[1];
  write_map(corridor(), out / "corridor");
  write_map(building(), out / "building");
  write_map(mall(), out / "mall");
  return 0;
}
