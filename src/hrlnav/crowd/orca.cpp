#include "hrlnav/crowd/orca.hpp"

#include <algorithm>
#include <cmath>

namespace hrlnav {

namespace {

constexpr double kEps = 1e-9;

double det(Vec2 a, Vec2 b) { return a.cross(b); }
double abs_sq(Vec2 a) { return a.dot(a); }
Vec2 normalized(Vec2 a) {
  const double n = a.norm();
  return n > 0.0 ? a * (1.0 / n) : Vec2{};
}

/// Optimises along line `k` subject to lines [0, k); false if infeasible.
bool linear_program_1(std::span<const OrcaLine> lines, std::size_t k, double radius, Vec2 opt, bool direction_opt,
                      Vec2& result) {
  const OrcaLine& line = lines[k];
  const double dot = line.point.dot(line.direction);
  const double disc = dot * dot + radius * radius - abs_sq(line.point);
  if (disc < 0.0) return false;  // the max-speed circle misses this line
  const double sq = std::sqrt(disc);
  double t_left = -dot - sq;
  double t_right = -dot + sq;
  for (std::size_t i = 0; i < k; ++i) {
    const double denominator = det(line.direction, lines[i].direction);
    const double numerator = det(lines[i].direction, line.point - lines[i].point);
    if (std::abs(denominator) <= kEps) {
      if (numerator < 0.0) return false;  // parallel and infeasible
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0)
      t_right = std::min(t_right, t);
    else
      t_left = std::max(t_left, t);
    if (t_left > t_right) return false;
  }
  if (direction_opt) {
    result = line.point + line.direction * (opt.dot(line.direction) > 0.0 ? t_right : t_left);
  } else {
    const double t = line.direction.dot(opt - line.point);
    result = line.point + line.direction * std::clamp(t, t_left, t_right);
  }
  return true;
}

/// Returns the number of lines satisfied before failing (lines.size() on success).
std::size_t linear_program_2(std::span<const OrcaLine> lines, double radius, Vec2 opt, bool direction_opt,
                             Vec2& result) {
  if (direction_opt)
    result = opt * radius;
  else if (abs_sq(opt) > radius * radius)
    result = normalized(opt) * radius;
  else
    result = opt;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) > 0.0) {
      const Vec2 previous = result;
      if (!linear_program_1(lines, i, radius, opt, direction_opt, result)) {
        result = previous;
        return i;
      }
    }
  }
  return lines.size();
}

/// Infeasible case: minimise the largest violation of the soft lines, keeping the
/// first `hard` (obstacle) lines.
void linear_program_3(std::span<const OrcaLine> lines, std::size_t hard, std::size_t begin, double radius,
                      Vec2& result) {
  double distance = 0.0;
  std::vector<OrcaLine> projected;
  for (std::size_t i = begin; i < lines.size(); ++i) {
    if (det(lines[i].direction, lines[i].point - result) <= distance) continue;
    projected.assign(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(hard));
    for (std::size_t j = hard; j < i; ++j) {
      OrcaLine line;
      const double determinant = det(lines[i].direction, lines[j].direction);
      if (std::abs(determinant) <= kEps) {
        if (lines[i].direction.dot(lines[j].direction) > 0.0) continue;  // same direction
        line.point = (lines[i].point + lines[j].point) * 0.5;
      } else {
        line.point = lines[i].point +
                     lines[i].direction * (det(lines[j].direction, lines[i].point - lines[j].point) / determinant);
      }
      line.direction = normalized(lines[j].direction - lines[i].direction);
      projected.push_back(line);
    }
    const Vec2 previous = result;
    if (linear_program_2(projected, radius, {-lines[i].direction.y, lines[i].direction.x}, true, result) <
        projected.size()) {
      result = previous;  // should not happen; keep the last result
    }
    distance = det(lines[i].direction, lines[i].point - result);
  }
}

}  // namespace

OrcaLine orca_line(Vec2 rel_pos, Vec2 rel_vel, Vec2 velocity, double r, double tau, double dt, double responsibility) {
  const double dist_sq = abs_sq(rel_pos);
  const double r_sq = r * r;
  OrcaLine line;
  Vec2 u;
  if (dist_sq > r_sq) {
    const Vec2 w = rel_vel - rel_pos * (1.0 / tau);  // from the cut-off circle's centre
    const double w_len_sq = abs_sq(w);
    const double dot1 = w.dot(rel_pos);
    if (dot1 < 0.0 && dot1 * dot1 > r_sq * w_len_sq) {  // project on the cut-off circle
      const double w_len = std::sqrt(w_len_sq);
      const Vec2 unit_w = w * (1.0 / w_len);
      line.direction = {unit_w.y, -unit_w.x};
      u = unit_w * (r / tau - w_len);
    } else {  // project on a leg of the cone
      const double leg = std::sqrt(dist_sq - r_sq);
      if (det(rel_pos, w) > 0.0) {
        line.direction = Vec2{rel_pos.x * leg - rel_pos.y * r, rel_pos.x * r + rel_pos.y * leg} * (1.0 / dist_sq);
      } else {
        line.direction = Vec2{rel_pos.x * leg + rel_pos.y * r, -rel_pos.x * r + rel_pos.y * leg} * (-1.0 / dist_sq);
      }
      u = line.direction * rel_vel.dot(line.direction) - rel_vel;
    }
  } else {  // already overlapping: separate within one step
    const Vec2 w = rel_vel - rel_pos * (1.0 / dt);
    const double w_len = w.norm();
    const Vec2 unit_w = w_len > 0.0 ? w * (1.0 / w_len) : Vec2{1.0, 0.0};
    line.direction = {unit_w.y, -unit_w.x};
    u = unit_w * (r / dt - w_len);
  }
  line.point = velocity + u * responsibility;
  return line;
}

Vec2 orca_velocity(Vec2 position, Vec2 velocity, double radius, Vec2 preferred, double max_speed,
                   std::span<const OrcaNeighbour> neighbours, std::span<const OrcaObstacle> obstacles,
                   const OrcaParams& params) {
  std::vector<OrcaLine> lines;
  lines.reserve(neighbours.size() + obstacles.size());
  // Static obstacles first: they are hard constraints in linear_program_3.
  for (const OrcaObstacle& o : obstacles) {
    lines.push_back(orca_line(o.position - position, velocity, velocity, radius + o.radius,
                              params.obstacle_time_horizon, params.dt, 1.0));
  }
  const std::size_t hard = lines.size();
  for (const OrcaNeighbour& n : neighbours) {
    lines.push_back(orca_line(n.position - position, velocity - n.velocity, velocity, radius + n.radius,
                              params.time_horizon, params.dt, n.responsibility));
  }
  Vec2 result;
  const std::size_t failed = linear_program_2(lines, max_speed, preferred, false, result);
  if (failed < lines.size()) linear_program_3(lines, hard, failed, max_speed, result);
  return result;
}

}  // namespace hrlnav
