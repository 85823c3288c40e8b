// A study grid over back-end keys: the resolved config writes the keys a back-end preset
// filled commented out, so they are still grid keys, and a grid point's value wins over the
// preset while the preset fills the rest.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/process_scratch.h"
#include "lidar_slam/app/study_manifest.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

TEST(StudyBackendGrid, PresetKeysAreGridKeysAndAGridValueWins) {
  const testing::ProcessScratch scratch("lidar_slam_test_study_backend_grid_");
  fs::create_directories(scratch.root());
  const std::string src = LIDAR_SLAM_SOURCE_DIR;
  const fs::path manifest = scratch.root() / "study.yaml";
  std::ofstream(manifest) << "sequences:\n  - name: s\n    input: " << src
                          << "\n    config: " << src << "/configs/vlp16.yaml\n"
                          << "    reference: {gt_poses: " << src << "/README.md}\n"
                          << "methods: [refined]\n"
                          << "grid:\n  backend: [lego_loam, lidar_slam]\n"
                          << "  mapping.keyframe_distance: [1.5]\n";
  const StudyPlan plan =
      plan_study(load_study_manifest(manifest.string()), (scratch.root() / "out").string());
  ASSERT_EQ(plan.cells.size(), 2u);
  const Config lego = parse_config(plan.cells[0].config_text, "cell0");
  const Config ours = parse_config(plan.cells[1].config_text, "cell1");
  EXPECT_EQ(lego.backend, "lego_loam");
  EXPECT_EQ(lego.mapping.keyframe_distance, 1.5);
  EXPECT_EQ(lego.mapping.corner_leaf, 0.2);  // the preset's
  EXPECT_EQ(ours.backend, "lidar_slam");
  EXPECT_EQ(ours.mapping.keyframe_distance, 1.5);
  EXPECT_EQ(ours.mapping.corner_leaf, MappingOptions{}.corner_leaf);
}

}  // namespace
}  // namespace lidar_slam
