#pragma once
// What a deployment layer (route guide, shield, shim, recovery) says of itself in
// results: its name, the label reports give runs behind it, its settings and its
// counters. Evaluation, summary.json and the report read these instead of knowing
// each layer, so that a new layer touches only itself and its registration.
#include <string>
#include <utility>
#include <vector>

namespace hrlnav {

struct LayerCounter {
  std::string name;         ///< its episodes.csv column, e.g. "shield_interventions"
  std::string summary_key;  ///< its summary.json key, e.g. "intervention_rate"
  /// true: it counts steps, summarised as a share of all steps; false: events,
  /// summarised per episode.
  bool counts_steps = false;
  int value = 0;  ///< since the episode began
};

struct LayerReport {
  std::string name;                                      ///< its summary.json key, e.g. "safety_shield"
  std::string label;                                     ///< appended to the agent's name in reports, e.g. "+shield"
  std::vector<std::pair<std::string, double>> settings;  ///< recorded with the run (booleans as 0/1)
  std::vector<LayerCounter> counters;

  /// The counter `counter`'s value, 0 if this layer has none of that name.
  int count(const std::string& counter) const {
    for (const LayerCounter& c : counters) {
      if (c.name == counter) return c.value;
    }
    return 0;
  }
};

}  // namespace hrlnav
