#pragma once
// Typed reading of YAML input files (scenarios, training configs): every problem
// is an InputError naming the file and the key path.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hrlnav/core/error.hpp"
#include "hrlnav/geometry/pose.hpp"

namespace hrlnav {

/// Reads typed values out of YAML nodes, naming the file and key path in errors.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(source_, key, problem);
  }

  void only_keys(const YAML::Node& node, const std::string& key, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(key, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) fail(key, "keys must be plain names");
      const std::string k = kv.first.Scalar();
      // yaml-cpp keeps both entries of a repeated key and lookups find the first: refuse it.
      if (!seen.insert(k).second) fail(key.empty() ? k : key + "." + k, "duplicate key");
      if (allowed.count(k) == 0) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(key.empty() ? k : key + "." + k, "unknown key (expected one of: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a number");
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "cannot read '" + node.Scalar() + "' as a number");
    }
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  int integer(const YAML::Node& node, const std::string& key) const {
    const double v = number(node, key);
    if (v != std::floor(v)) fail(key, "expected a whole number");
    if (std::abs(v) > 1e9) fail(key, "is out of range (at most 1e9 in size)");
    return static_cast<int>(v);
  }

  /// A whole number of at least 1 (counts, sizes, epochs).
  int positive_integer(const YAML::Node& node, const std::string& key) const {
    const int v = integer(node, key);
    if (v < 1) fail(key, "must be at least 1");
    return v;
  }

  /// A number in [lo, hi].
  double number_in(const YAML::Node& node, const std::string& key, double lo, double hi) const {
    const double v = number(node, key);
    if (!(v >= lo && v <= hi)) fail(key, "must be in [" + shortest(lo) + ", " + shortest(hi) + "]");
    return v;
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      fail(key, "expected true or false, got '" + node.Scalar() + "'");
    }
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(key, "expected a string");
    return node.Scalar();
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key, std::size_t min_n,
                              std::size_t max_n) const {
    if (!node.IsSequence() || node.size() < min_n || node.size() > max_n) {
      fail(key, min_n == max_n
                    ? "expected a list of " + std::to_string(min_n) + " numbers"
                    : "expected a list of " + std::to_string(min_n) + " to " + std::to_string(max_n) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) out.push_back(number(node[i], key));
    return out;
  }

  Vec2 point(const YAML::Node& node, const std::string& key) const {
    const auto v = numbers(node, key, 2, 2);
    return {v[0], v[1]};
  }

  /// [lo, hi] or a single number (lo = hi).
  std::pair<double, double> range(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) {
      const double v = number(node, key);
      return {v, v};
    }
    const auto v = numbers(node, key, 2, 2);
    if (v[0] > v[1]) fail(key, "range [lo, hi] needs lo <= hi");
    return {v[0], v[1]};
  }

  const std::string& source() const { return source_; }

 private:
  /// A bound as a person writes it: 1, 0.999, 1e-08.
  static std::string shortest(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }

  std::string source_;
};

}  // namespace hrlnav
