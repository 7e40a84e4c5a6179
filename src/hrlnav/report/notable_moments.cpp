#include "hrlnav/report/notable_moments.hpp"

#include <algorithm>
#include <functional>
#include <optional>

namespace hrlnav {

namespace {

/// The pose among `n` where `accept` holds with the smallest `key` (nullopt if none).
std::optional<std::size_t> best(std::size_t n, const std::function<bool(std::size_t)>& accept,
                                const std::function<double(std::size_t)>& key) {
  std::optional<std::size_t> pick;
  for (std::size_t i = 0; i < n; ++i) {
    if (accept(i) && (!pick || key(i) < key(*pick))) pick = i;
  }
  return pick;
}

}  // namespace

std::vector<NotableMoment> notable_moments(const std::vector<PoseContext>& context, const NotableMomentRules& rules) {
  const std::size_t n = context.empty() ? 0 : context.size() - 1;  // the last pose has no explanation
  const auto far_from_goal = [&](std::size_t i) { return context[i].goal_distance_m >= rules.near_goal_m; };
  const auto no_pedestrian_near = [&](std::size_t i) {
    return context[i].pedestrian_gap_m < 0 || context[i].pedestrian_gap_m > rules.pedestrian_free_m;
  };
  std::vector<NotableMoment> moments;
  const auto add = [&](std::optional<std::size_t> pose, const char* what) {
    if (pose && std::none_of(moments.begin(), moments.end(), [&](const NotableMoment& m) { return m.pose == *pose; })) {
      moments.push_back({*pose, what});
    }
  };
  add(best(
          n,
          [&](std::size_t i) {
            return far_from_goal(i) && no_pedestrian_near(i) && context[i].clearance_m > rules.open_clearance_m;
          },
          [&](std::size_t i) { return -context[i].clearance_m; }),
      "open space");
  add(best(
          n,
          [&](std::size_t i) {
            return far_from_goal(i) && no_pedestrian_near(i) && context[i].passage_width_m < rules.narrow_width_m;
          },
          [&](std::size_t i) { return context[i].passage_width_m; }),
      "narrow passage");
  add(best(
          n,
          [&](std::size_t i) {
            return far_from_goal(i) && context[i].pedestrian_gap_m >= 0 &&
                   context[i].pedestrian_gap_m < rules.crowd_gap_m;
          },
          [&](std::size_t i) { return context[i].pedestrian_gap_m; }),
      "crowd");
  add(best(
          n, [&](std::size_t i) { return !far_from_goal(i); }, [&](std::size_t i) { return static_cast<double>(i); }),
      "near goal");
  std::sort(moments.begin(), moments.end(),
            [](const NotableMoment& a, const NotableMoment& b) { return a.pose < b.pose; });
  return moments;
}

}  // namespace hrlnav
