#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {
namespace {

// Runs parse_config and returns the error it throws (the test fails if none is thrown).
Error parse_error(const std::string& yaml) {
  try {
    parse_config(yaml, "test.yaml");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an error for:\n" << yaml;
  return Error(ErrorKind::kInternal, "no error");
}

TEST(Config, EmptyTextGivesDefaults) {
  const Config c = parse_config("", "empty.yaml");
  // The beam layout is found in the data unless given.
  EXPECT_EQ(c.sensor.rows, SensorOptions::kAuto);
  EXPECT_EQ(c.sensor.columns, SensorOptions::kAuto);
  EXPECT_TRUE(std::isnan(c.sensor.elevation_bottom_deg));
  EXPECT_EQ(c.ground.method, "refined");
  EXPECT_DOUBLE_EQ(c.ground.refined.angle_threshold_deg, 10.0);
  EXPECT_EQ(c.ground.refined.min_cluster_size, 100);
}

TEST(Config, ValuesOverrideDefaults) {
  const Config c = parse_config(
      "sensor:\n  rows: 64\n  mount: {pitch: 10.5}\nground:\n  method: lego\n"
      "  lego:\n    ground_scan_index: 50\n",
      "t.yaml");
  EXPECT_EQ(c.sensor.rows, 64);
  EXPECT_DOUBLE_EQ(c.sensor.mount.pitch_deg, 10.5);
  EXPECT_DOUBLE_EQ(c.sensor.mount.roll_deg, 0.0);
  EXPECT_EQ(c.ground.method, "lego");
  EXPECT_EQ(c.ground.lego.ground_scan_index, 50);
}

TEST(Config, UnknownKeyNamesKeyFileAndLine) {
  const Error e = parse_error("sensor:\n  rows: 16\n  colums: 1800\n");
  EXPECT_EQ(e.kind(), ErrorKind::kInput);
  EXPECT_EQ(e.where().file, "test.yaml");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(std::string(e.what()).find("sensor.colums"), std::string::npos) << e.what();
}

TEST(Config, UnknownTopLevelSection) {
  const Error e = parse_error("sensor: {rows: 16}\nodometyr: {}\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(std::string(e.what()).find("odometyr"), std::string::npos);
}

TEST(Config, WrongTypeIsAnError) {
  const Error e = parse_error("sensor:\n  rows: sixteen\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(std::string(e.what()).find("integer"), std::string::npos) << e.what();
  EXPECT_NE(std::string(parse_error("sensor:\n  rows: 2.5\n").what()).find("integer"),
            std::string::npos);
  EXPECT_NE(std::string(parse_error("odometry:\n  deskew: maybe\n").what()).find("boolean"),
            std::string::npos);
  EXPECT_NE(std::string(parse_error("sensor:\n  mount: 3\n").what()).find("map"),
            std::string::npos);
}

TEST(Config, OutOfRangeIsAnError) {
  const Error e = parse_error("ground:\n  refined:\n    angle_threshold_deg: 120\n");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
  parse_error("sensor:\n  rows: 0\n");
}

TEST(Config, CrossFieldChecks) {
  EXPECT_NE(std::string(parse_error("sensor:\n  rows: 3\n  elevation_table_deg: [-1, 0]\n").what())
                .find("elevation_table_deg"),
            std::string::npos);
  parse_error("sensor:\n  rows: 2\n  elevation_table_deg: [1, 0]\n");
  parse_error("ground:\n  method: magic\n");
  parse_error("sensor:\n  min_range: 50\n  max_range: 10\n");
  parse_error("eval:\n  align: best\n");
  EXPECT_NE(std::string(parse_error("mapping:\n  solver: gauss\n").what()).find("mapping.solver"),
            std::string::npos);
  parse_error("odometry:\n  solver: lm\n");
}

TEST(Config, KeyGivenTwiceNamesBothLines) {
  const Error e = parse_error("mapping:\n  surf_leaf: 0.4\n  corner_leaf: 0.2\n  surf_leaf: 0.8\n");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_NE(std::string(e.what()).find("mapping.surf_leaf"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("first at line 2"), std::string::npos) << e.what();
  const Error top = parse_error("sensor:\n  rows: 16\nsensor:\n  rows: 32\n");
  EXPECT_EQ(top.where().line, 3);
}

TEST(Config, SyntaxErrorHasLine) {
  const Error e = parse_error("sensor:\n  rows: [1, 2\n");
  EXPECT_GE(e.where().line, 2);
}

TEST(Config, DumpRoundTrips) {
  Config c;
  c.sensor.rows = 4;
  c.ground.lego.ground_scan_index = 2;
  c.sensor.elevation_table_deg = {-10.0, -3.25, 0.1, 7.0};
  c.sensor.mount.pitch_deg = -9.75;
  c.sensor.name = "quote \" and backslash \\";
  c.ground.method = "gpf";
  c.odometry.deskew = true;
  c.eval.clock_offset_s = 0.1 + 0.2;  // not exactly representable: must survive bit-exactly
  const std::string text = dump_config(c);
  const Config back = parse_config(text, "dump.yaml");
  EXPECT_EQ(back.sensor.rows, 4);
  EXPECT_EQ(back.sensor.elevation_table_deg, c.sensor.elevation_table_deg);
  EXPECT_EQ(back.sensor.mount.pitch_deg, -9.75);
  EXPECT_EQ(back.sensor.name, c.sensor.name);
  EXPECT_EQ(back.ground.method, "gpf");
  EXPECT_TRUE(back.odometry.deskew);
  EXPECT_EQ(back.eval.clock_offset_s, c.eval.clock_offset_s);
  EXPECT_EQ(dump_config(back), text);  // deterministic and stable
}

TEST(Config, ShippedConfigsLoad) {
  for (const char* name : {"vlp16", "hdl32e", "hdl64e_kitti"}) {
    const std::string path = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/" + name + ".yaml";
    const Config c = load_config(path);
    EXPECT_EQ(parse_config(dump_config(c), "dump").sensor.rows, c.sensor.rows);
    EXPECT_EQ(parse_config(dump_config(c), "dump").sensor.columns, c.sensor.columns);
  }
  EXPECT_EQ(
      load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml").sensor.rows,
      64);
}

TEST(Config, AutoRoundTripsAndLinearNeedsBothKeys) {
  const Config c = parse_config("sensor:\n  rows: auto\n  columns: 1084\n", "t.yaml");
  EXPECT_EQ(c.sensor.rows, SensorOptions::kAuto);
  EXPECT_EQ(c.sensor.columns, 1084);
  const std::string text = dump_config(c);
  EXPECT_NE(text.find("rows: auto"), std::string::npos);
  EXPECT_NE(text.find("elevation_table_deg: auto"), std::string::npos);
  EXPECT_EQ(parse_config(text, "dump").sensor.columns, 1084);
  EXPECT_EQ(dump_config(parse_config(text, "dump")), text);
  const Error e = parse_error("sensor:\n  elevation_bottom_deg: -15.0\n");
  EXPECT_NE(std::string(e.what()).find("go together"), std::string::npos) << e.what();
}

TEST(Config, MissingFileIsInputError) {
  try {
    load_config("/nonexistent/config.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/config.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace lidar_slam
