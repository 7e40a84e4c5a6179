#include "hrlnav/deploy/deployment_profile.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hrlnav/core/error.hpp"

namespace hrlnav {
namespace {

std::string error_of(const std::string& name, const std::vector<std::string>& settings = {}) {
  try {
    (void)load_deployment_profile(name, settings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DeploymentProfile, NoneIsTheAgentAlone) {
  const DeploymentProfile p = load_deployment_profile("none");
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(p.source, "none");
}

TEST(DeploymentProfile, FullIsTheStackBehindTheBestDeploymentResults) {
  const DeploymentProfile p = load_deployment_profile("full");
  ASSERT_TRUE(p.route && p.layers.rotation_shim && p.layers.shield && p.layers.back_up);
  EXPECT_DOUBLE_EQ(p.route->lookahead_m, 3.0);
  EXPECT_DOUBLE_EQ(p.layers.shield->margin_m, 0.1);
  EXPECT_DOUBLE_EQ(p.layers.shield->noise_margin_factor, 3.0);
  EXPECT_DOUBLE_EQ(p.layers.back_up->people_wait_s, 4.0);
  EXPECT_DOUBLE_EQ(p.layers.rotation_shim->start_angle_rad, RotationShimConfig{}.start_angle_rad);
}

TEST(DeploymentProfile, ItsYamlReadsBackAsTheSameProfile) {
  DeploymentProfile p = load_deployment_profile(
      "full", {"shield.margin_m=0.123456789", "rotation_shim.turn_when_blocked=false", "shield.w_samples=7"});
  const DeploymentProfile q = parse_deployment_profile(to_yaml(p), "again");
  EXPECT_EQ(to_yaml(q), to_yaml(p));
  EXPECT_DOUBLE_EQ(q.layers.shield->margin_m, 0.123456789);
  EXPECT_FALSE(q.layers.rotation_shim->turn_when_blocked);
  EXPECT_EQ(q.layers.shield->w_samples, 7);
}

TEST(DeploymentProfile, SettingsChangeTurnOnAndTurnOffLayers) {
  const DeploymentProfile p = load_deployment_profile("none", {"shield.margin_m=0.3", "route=on"});
  ASSERT_TRUE(p.layers.shield && p.route);
  EXPECT_DOUBLE_EQ(p.layers.shield->margin_m, 0.3);
  EXPECT_DOUBLE_EQ(p.layers.shield->horizon_s, SafetyShieldConfig{}.horizon_s);  // the rest at defaults
  EXPECT_FALSE(p.layers.back_up);
  EXPECT_EQ(p.source, "none with shield.margin_m=0.3, route=on");
  const DeploymentProfile q = load_deployment_profile("full", {"back_up=off", "route=off"});
  EXPECT_FALSE(q.layers.back_up || q.route);
  EXPECT_TRUE(q.layers.shield && q.layers.rotation_shim);
  // Later settings win; "on" keeps a layer's values.
  const DeploymentProfile r =
      load_deployment_profile("full", {"shield.margin_m=0.5", "shield=on", "shield.margin_m=0.4"});
  EXPECT_DOUBLE_EQ(r.layers.shield->margin_m, 0.4);
  EXPECT_DOUBLE_EQ(r.layers.shield->noise_margin_factor, 3.0);
}

TEST(DeploymentProfile, AFileOfOurOwn) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hrlnav_deploy_test.yaml";
  std::ofstream(file) << "# a robot of ours\nshield: {margin_m: 0.15}\nrotation_shim: true\nback_up: false\n";
  const DeploymentProfile p = load_deployment_profile(file.string(), {"shield.horizon_s=2"});
  ASSERT_TRUE(p.layers.shield && p.layers.rotation_shim);
  EXPECT_FALSE(p.layers.back_up || p.route);
  EXPECT_DOUBLE_EQ(p.layers.shield->margin_m, 0.15);
  EXPECT_DOUBLE_EQ(p.layers.shield->horizon_s, 2.0);
  std::ofstream(file) << "";
  EXPECT_TRUE(load_deployment_profile(file.string()).empty());
  std::ofstream(file) << "shield: {margin_m: 0.1, margin_m: 0.2}\n";
  EXPECT_NE(error_of(file.string()).find("shield.margin_m: duplicate key"), std::string::npos)
      << error_of(file.string());
  std::filesystem::remove(file);
}

TEST(DeploymentProfile, BadInputIsNamedByFileOrSettingAndField) {
  EXPECT_NE(error_of("/nonexistent/robot.yaml").find("/nonexistent/robot.yaml"), std::string::npos);
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hrlnav_deploy_bad.yaml";
  const auto with = [&](const std::string& text) {
    std::ofstream(file) << text;
    return error_of(file.string());
  };
  const std::string f = file.string();
  EXPECT_EQ(with("shield: {margin: 0.1}\n").find(f + ": shield.margin: unknown key"), 0U)
      << with("shield: {margin: 0.1}\n");
  EXPECT_EQ(with("planner: {}\n").find(f + ": planner: unknown key"), 0U);
  EXPECT_EQ(with("shield: {margin_m: wide}\n"), f + ": shield.margin_m: cannot read 'wide' as a number");
  EXPECT_EQ(with("shield: {margin_m: -0.1}\n"), f + ": shield.margin_m: must be a non-negative number of metres");
  EXPECT_EQ(with("shield: {w_samples: 4}\n").find(f + ": shield.w_samples: must be odd"), 0U);
  EXPECT_EQ(with("route: {lookahead_m: 0}\n"), f + ": route.lookahead_m: must be a positive number of metres");
  EXPECT_EQ(with("back_up: maybe\n").find(f + ": back_up: expected true or false"), 0U);
  EXPECT_EQ(with("shield: [1, 2\n").find(f + ": yaml:"), 0U);
  std::filesystem::remove(file);
  EXPECT_EQ(error_of("full", {"shield.margin_m=-1"}),
            "full with shield.margin_m=-1: shield.margin_m: must be a non-negative number of metres");
  EXPECT_EQ(error_of("none", {"shield"}).find("none with shield: shield: expected LAYER.KEY=VALUE"), 0U);
  EXPECT_EQ(error_of("none", {"planner.x=1"}).find("none with planner.x=1: planner: unknown layer"), 0U);
  EXPECT_EQ(error_of("none", {"shield=maybe"}).find("none with shield=maybe: shield: expected on or off"), 0U);
  EXPECT_EQ(error_of("none", {"shield.a.b=1"}).find("none with shield.a.b=1: shield.a.b: expected LAYER.KEY"), 0U);
  EXPECT_EQ(error_of("none", {"back_up.people_wait_s=1"}),
            "none with back_up.people_wait_s=1: back_up.people_wait_s: must be at least stuck_time_s (it is the whole "
            "wait), or 0");
}

}  // namespace
}  // namespace hrlnav
