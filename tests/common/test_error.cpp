#include <gtest/gtest.h>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

TEST(Error, FormatsFileLineAndOffset) {
  EXPECT_EQ(format_error("bad", {"a.txt", 3, -1}), "a.txt:3: bad");
  EXPECT_EQ(format_error("bad", {"a.bin", -1, 16}), "a.bin (byte 16): bad");
  EXPECT_EQ(format_error("bad", {"a.bin", -1, -1}), "a.bin: bad");
  EXPECT_EQ(format_error("bad", {}), "bad");
}

TEST(Error, ThrowHelpersCarryKindAndLocation) {
  try {
    throw_input_error("f.csv", 7, "missing column 'lat'");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().line, 7);
    EXPECT_EQ(e.message(), "missing column 'lat'");
    EXPECT_STREQ(e.what(), "f.csv:7: missing column 'lat'");
  }
  EXPECT_THROW(throw_usage_error("x"), Error);
}

}  // namespace
}  // namespace lidar_slam
