// The study manifest: the cells a manifest expands to, and the errors that name the key, the
// file and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/process_scratch.h"
#include "lidar_slam/app/study_manifest.h"
#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const std::string kConfig = std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/vlp16.yaml";

const testing::ProcessScratch& scratch() {
  static const testing::ProcessScratch s("lidar_slam_test_study_manifest_");
  return s;
}

fs::path write_manifest(const std::string& name, const std::string& text) {
  fs::create_directories(scratch().root());
  const fs::path p = scratch().root() / name;
  std::ofstream(p) << text;
  return p;
}

std::string sequence(const std::string& extra = "") {
  return "sequences:\n"
         "  - name: s1\n"
         "    input: seq\n"
         "    config: " +
         kConfig + "\n    reference: {gt_poses: seq/poses.tum}\n" + extra;
}

/// The error's "file:line: message", or "no error".
std::string error_of(const std::string& text) {
  const fs::path p = write_manifest("bad.yaml", text);
  try {
    plan_study(load_study_manifest(p.string()), (scratch().root() / "out").string());
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, p.string());
    return "line " + std::to_string(e.where().line) + ": " + e.message();
  }
  return "no error";
}

TEST(StudyManifest, GridExpandsToEveryPointAndMethodWithTheValueInTheConfig) {
  const fs::path p = write_manifest(
      "grid.yaml",
      sequence() + "methods: [lego, gpf]\ngrid:\n  mapping.keyframe_distance: [0.3, 1.5]\n");
  const StudyPlan plan =
      plan_study(load_study_manifest(p.string()), (scratch().root() / "out").string());
  ASSERT_EQ(plan.cells.size(), 4U);
  EXPECT_EQ(plan.cells[0].id, "s1/mapping.keyframe_distance=0.3/lego");
  EXPECT_EQ(plan.cells[3].id, "s1/mapping.keyframe_distance=1.5/gpf");
  EXPECT_NE(plan.cells[3].config_text.find("keyframe_distance: 1.5"), std::string::npos);
  EXPECT_NE(plan.cells[0].config_text.find("keyframe_distance: 0.3"), std::string::npos);
  // Relative paths are the manifest folder's.
  EXPECT_EQ(plan.cells[0].input, (scratch().root() / "seq").string());
}

TEST(StudyManifest, ErrorsNameTheKeyAndTheLine) {
  EXPECT_EQ(error_of(sequence("    fram: 3\n")), "line 6: unknown key 'sequences[0].fram'");
  EXPECT_EQ(error_of(sequence() + "method: [lego]\n"),
            "line 6: unknown key 'method' (known: sequences, methods, grid)");
  EXPECT_EQ(error_of(sequence() + "methods: [lego, ransac]\n"),
            "line 6: method 'ransac' is not one of lego, refined, gpf");
  EXPECT_EQ(error_of(sequence() + "grid:\n  mapping.keyframe_dist: [1]\n"),
            "line 7: grid key 'mapping.keyframe_dist' is not a config key");
  const std::string range = error_of(sequence() + "grid:\n  mapping.keyframe_distance: [1, -5]\n");
  EXPECT_EQ(range.rfind("line 7: grid point mapping.keyframe_distance=-5", 0), 0U) << range;
  EXPECT_NE(range.find("out of range"), std::string::npos) << range;
}

}  // namespace
}  // namespace lidar_slam
