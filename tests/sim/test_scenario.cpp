#include <gtest/gtest.h>

#include "lidar_slam/common/error.h"
#include "lidar_slam/sim/scenario.h"
#include "sim_test_util.h"

namespace lidar_slam::sim {
namespace {

const char* kMinimal =
    "name: tiny\n"
    "path:\n"
    "  waypoints:\n"
    "    - {x: 0.0, y: 0.0}\n"
    "    - {x: 10.0, y: 0.0}\n";

TEST(Scenario, SampleScenariosLoad) {
  for (const char* name : {"demo", "campus_slopes", "indoor_corridor", "offroad_atv",
                           "urban_traffic", "urban_traffic_vlp16", "highway_alongside"}) {
    const Scenario s = test::load_sample(name);
    EXPECT_EQ(s.name, name);
    EXPECT_GE(s.path.waypoints.size(), 2U) << name;
  }
}

TEST(Scenario, MinimalKeepsDefaults) {
  const Scenario s = parse_scenario(kMinimal, "tiny.yaml");
  EXPECT_EQ(s.sensor.model, "vlp16");
  EXPECT_DOUBLE_EQ(s.sensor.noise_sigma, 0.02);
  ASSERT_EQ(s.path.waypoints.size(), 2U);
  EXPECT_DOUBLE_EQ(s.path.waypoints[1].x, 10.0);
}

TEST(Scenario, UnknownTopLevelKeyNamesFileAndLine) {
  const auto [line, message] = test::parse_error(std::string(kMinimal) + "colour: red\n");
  EXPECT_EQ(line, 6);
  EXPECT_NE(message.find("unknown key 'colour'"), std::string::npos) << message;
}

TEST(Scenario, UnknownKeyInsideListItemNamesItsPath) {
  const std::string text =
      "path:\n"
      "  waypoints:\n"
      "    - {x: 0.0, y: 0.0}\n"
      "    - {x: 10.0, y: 0.0, z: 3.0}\n";
  const auto [line, message] = test::parse_error(text);
  EXPECT_EQ(line, 4);
  EXPECT_NE(message.find("path.waypoints[1].z"), std::string::npos) << message;
}

TEST(Scenario, WrongTypeAndRangeAndChoiceAreErrors) {
  auto [l1, m1] = test::parse_error(std::string(kMinimal) + "sensor: {noise_sigma: loud}\n");
  EXPECT_EQ(l1, 6);
  EXPECT_NE(m1.find("must be a number"), std::string::npos) << m1;
  auto [l2, m2] = test::parse_error(std::string(kMinimal) + "sensor:\n  dropout: 1.5\n");
  EXPECT_EQ(l2, 7);
  EXPECT_NE(m2.find("out of range"), std::string::npos) << m2;
  auto [l3, m3] = test::parse_error(std::string(kMinimal) + "sensor:\n  model: vlp32\n");
  EXPECT_EQ(l3, 7);
  EXPECT_NE(m3.find("vlp16 | hdl32e | hdl64e"), std::string::npos) << m3;
  auto [l4, m4] = test::parse_error(std::string(kMinimal) + "frames: 2.5\n");
  EXPECT_EQ(l4, 6);
  EXPECT_NE(m4.find("an integer"), std::string::npos) << m4;
}

TEST(Scenario, CrossFieldChecks) {
  EXPECT_NE(test::parse_error("path:\n  waypoints:\n    - {x: 0.0, y: 0.0}\n")
                .second.find("at least two"),
            std::string::npos);
  EXPECT_NE(test::parse_error(std::string(kMinimal) + "start_time: yesterday\n")
                .second.find("start_time"),
            std::string::npos);
  EXPECT_NE(test::parse_error("path:\n  waypoints: [{x: 1.0, y: 2.0}, {x: 1.0, y: 2.0}]\n")
                .second.find("repeats the previous point"),
            std::string::npos);
  EXPECT_NE(test::parse_error(std::string(kMinimal) +
                              "terrain:\n  cell: 0.05\n  waves: [{amplitude: 1.0}]\n")
                .second.find("raise terrain.cell"),
            std::string::npos);
  EXPECT_NE(test::parse_error(std::string(kMinimal) +
                              "gps:\n  lost_stretches: [{start: 5.0, end: 2.0}]\n")
                .second.find("end must be after start"),
            std::string::npos);
}

TEST(Scenario, YamlSyntaxErrorHasLine) {
  const auto [line, message] = test::parse_error("name: x\nsensor: {model: vlp16\n");
  EXPECT_GT(line, 0);
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos);
}

TEST(Scenario, MissingFileIsInputError) {
  try {
    load_scenario("/nonexistent/scenario.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().file, "/nonexistent/scenario.yaml");
  }
}

TEST(Scenario, DumpParsesBackToTheSameScenario) {
  for (const char* name : {"demo", "campus_slopes", "indoor_corridor", "offroad_atv",
                           "urban_traffic", "urban_traffic_vlp16", "highway_alongside"}) {
    const Scenario s = test::load_sample(name);
    const std::string dumped = dump_scenario(s);
    const Scenario again = parse_scenario(dumped, "dumped.yaml");
    EXPECT_EQ(dump_scenario(again), dumped) << name;
    EXPECT_EQ(again.objects.boxes.size(), s.objects.boxes.size());
    EXPECT_EQ(again.gps.float_stretches.size(), s.gps.float_stretches.size());
    EXPECT_EQ(again.objects.road_users.size(), s.objects.road_users.size());
  }
}

TEST(Scenario, StartEpochIsUtcSeconds) {
  Scenario s;
  s.start_time = "2024-05-01 12:00:00";
  EXPECT_DOUBLE_EQ(start_epoch(s), 1714564800.0);
}

}  // namespace
}  // namespace lidar_slam::sim
