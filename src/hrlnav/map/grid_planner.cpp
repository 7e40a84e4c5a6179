#include "hrlnav/map/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <string>

namespace hrlnav {

GridPlanner::GridPlanner(const CostMap& cost_map, Connectivity connectivity)
    : map_(&cost_map), connectivity_(connectivity) {
  const std::size_t n = cost_map.geometry().size();
  g_.resize(n);
  parent_.resize(n);
  visit_.assign(n, 0);
}

void GridPlanner::set_cell_weights(std::vector<float> weights) {
  if (!weights.empty() && weights.size() != map_->geometry().size()) {
    throw std::invalid_argument("GridPlanner: " + std::to_string(weights.size()) + " cell weights for " +
                                std::to_string(map_->geometry().size()) + " cells");
  }
  for (const float w : weights) {
    // >= 1 keeps the octile-distance heuristic admissible (the paths optimal).
    if (!(w >= 1.0F) || !std::isfinite(w))
      throw std::invalid_argument("GridPlanner: cell weights must be finite and >= 1");
  }
  weights_ = std::move(weights);
}

std::optional<GridPath> GridPlanner::plan(Vec2 start, Vec2 goal) {
  const GridGeometry& g = map_->geometry();
  return plan(g.world_to_cell(start), g.world_to_cell(goal));
}

std::optional<GridPath> GridPlanner::plan(CellIndex start, CellIndex goal) {
  const GridGeometry& geo = map_->geometry();
  if (map_->is_blocked(start) || map_->is_blocked(goal)) return std::nullopt;
  if (++generation_ == 0) {  // stamp wrapped: clear once every 2^32 queries
    std::fill(visit_.begin(), visit_.end(), 0);
    generation_ = 1;
  }
  const bool eight = connectivity_ == Connectivity::kEight;
  const auto heuristic = [&](CellIndex c) {
    const double dx = std::abs(c.x - goal.x);
    const double dy = std::abs(c.y - goal.y);
    if (!eight) return dx + dy;
    return std::max(dx, dy) + (std::numbers::sqrt2 - 1.0) * std::min(dx, dy);
  };
  struct Entry {
    double f;
    std::uint32_t index;
    bool operator<(const Entry& o) const noexcept { return f > o.f; }  // min-heap
  };
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const int n_neighbours = eight ? 8 : 4;

  std::priority_queue<Entry> open;
  const auto s = static_cast<std::uint32_t>(geo.index(start));
  const auto target = static_cast<std::uint32_t>(geo.index(goal));
  g_[s] = 0.0;
  parent_[s] = s;
  visit_[s] = generation_;
  open.push({heuristic(start), s});
  bool found = false;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.index == target) {
      found = true;
      break;
    }
    const CellIndex c = geo.cell_of(e.index);
    const double gc = g_[e.index];
    if (e.f - heuristic(c) > gc + 1e-6) continue;  // stale entry
    for (int k = 0; k < n_neighbours; ++k) {
      const CellIndex nb{c.x + kDx[k], c.y + kDy[k]};
      if (map_->is_blocked(nb)) continue;
      if (k >= 4 && (map_->is_blocked({c.x + kDx[k], c.y}) || map_->is_blocked({c.x, c.y + kDy[k]}))) {
        continue;  // no corner cutting
      }
      const auto ni = static_cast<std::uint32_t>(geo.index(nb));
      const double step = (k < 4 ? 1.0 : std::numbers::sqrt2) * (weights_.empty() ? 1.0 : weights_[ni]);
      const double gn = gc + step;
      if (visit_[ni] == generation_ && g_[ni] <= gn + 1e-9) continue;
      visit_[ni] = generation_;
      g_[ni] = gn;
      parent_[ni] = e.index;
      open.push({gn + heuristic(nb), ni});
    }
  }
  if (!found) return std::nullopt;

  GridPath path;
  for (std::uint32_t i = target;; i = parent_[i]) {
    path.cells.push_back(geo.cell_of(i));
    if (i == s) break;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  for (std::size_t i = 1; i < path.cells.size(); ++i) {
    const int dx = path.cells[i].x - path.cells[i - 1].x;
    const int dy = path.cells[i].y - path.cells[i - 1].y;
    path.length_m += (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0) * geo.resolution;
  }
  return path;
}

std::vector<Vec2> GridPlanner::to_world(const GridPath& path) const {
  std::vector<Vec2> out;
  out.reserve(path.cells.size());
  for (const CellIndex c : path.cells) out.push_back(map_->geometry().cell_center(c));
  return out;
}

double polyline_length(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += distance(path[i - 1], path[i]);
  return len;
}

std::vector<Vec2> extract_waypoints(const std::vector<Vec2>& path, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("extract_waypoints: spacing must be positive");
  std::vector<Vec2> out;
  if (path.empty()) return out;
  double since_last = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 a = path[i - 1];
    const Vec2 b = path[i];
    const double seg = distance(a, b);
    double along = 0.0;
    while (since_last + (seg - along) >= spacing) {
      along += spacing - since_last;
      const double t = along / seg;
      out.push_back(a + (b - a) * t);
      since_last = 0.0;
    }
    since_last += seg - along;
  }
  if (out.empty() || distance(out.back(), path.back()) > 1e-9) out.push_back(path.back());
  return out;
}

}  // namespace hrlnav
