#include "lidar_slam/io/labels.h"

#include <gtest/gtest.h>

#include "lidar_slam/common/error.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

TEST(Labels, RoundTripKeepsInstanceBits) {
  const std::string file = (testing::scratch_dir() / "000001.label").string();
  const std::vector<std::uint32_t> labels = {0, label_id::kRoad, (7U << 16) | label_id::kCar,
                                             0xFFFFFFFFU, label_id::kTable};
  write_labels(file, labels);
  EXPECT_EQ(read_labels(file), labels);
}

TEST(Labels, SizeNotAMultipleOfFourIsAnErrorAtTheIncompleteLabel) {
  const auto path = testing::scratch_dir() / "cut.label";
  testing::write_file(path, testing::bytes_of<std::uint32_t>(40) +
                                testing::bytes_of<std::uint32_t>(50) + "\x01\x02");
  try {
    read_labels(path.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().file, path.string());
    EXPECT_EQ(e.where().offset, 8);
  }
}

TEST(Labels, MissingFileIsAnInputError) {
  EXPECT_THROW(read_labels("/nonexistent/000001.label"), Error);
}

TEST(Labels, GroundClassesIgnoreTheInstanceId) {
  for (const std::uint32_t ground : {label_id::kRoad, label_id::kParking, label_id::kSidewalk,
                                     label_id::kOtherGround, label_id::kTerrain}) {
    EXPECT_TRUE(is_ground_label(ground)) << ground;
    EXPECT_TRUE(is_ground_label((123U << 16) | ground)) << ground;
  }
  for (const std::uint32_t other :
       {label_id::kUnlabelled, label_id::kCar, label_id::kBuilding, label_id::kVegetation,
        label_id::kPole, label_id::kCeiling, label_id::kTable, (40U << 16) | label_id::kCar}) {
    EXPECT_FALSE(is_ground_label(other)) << other;
  }
}

}  // namespace
}  // namespace lidar_slam
