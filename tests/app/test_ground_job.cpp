// `lidar_slam ground` end to end on short cuts of the simulator's scenarios (labelled), and
// its error handling.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "lidar_slam/app/ground_job.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

fs::path simulate(const std::string& scenario, int frames) {
  // One folder per test process: CTest runs tests in parallel.
  const fs::path out =
      fs::temp_directory_path() / ("ground_job_" + scenario + "_" + std::to_string(::getpid()));
  fs::remove_all(out);  // simulate refuses a non-empty folder (an earlier test's, same scenario)
  const std::string cmd = std::string(LIDAR_SLAM_BINARY) + " simulate --scenario " +
                          LIDAR_SLAM_SOURCE_DIR + "/data_samples/scenarios/" + scenario +
                          ".yaml --frames " + std::to_string(frames) + " --out " + out.string() +
                          " > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

const MethodGroundSummary& method(const GroundSummary& s, const std::string& name) {
  for (const auto& m : s.methods) {
    if (m.method == name) return m;
  }
  throw std::runtime_error("no method " + name);
}

GroundSummary score(const fs::path& sequence) {
  const Config config = load_config((sequence / "config.yaml").string());
  GroundRequest request;
  request.input = sequence.string();
  request.out_dir = (sequence / "ground").string();
  request.view_frame = 5;
  request.force = true;  // scored twice for the byte-identity check below
  return run_ground_job(config, request);
}

void print(const std::string& scenario, const GroundSummary& s) {
  for (const auto& m : s.methods) {
    std::printf("%s %-8s precision %.4f recall %.4f F1 %.4f (%zu frames)\n", scenario.c_str(),
                m.method.c_str(), m.precision, m.recall, m.f1, m.frames);
  }
}

TEST(GroundJob, OffroadAtvRefinedIsMorePreciseThanLegoAtComparableRecall) {
  const fs::path seq = simulate("offroad_atv", 40);
  const GroundSummary s = score(seq);
  print("offroad_atv", s);
  ASSERT_TRUE(s.labelled);
  const auto& lego = method(s, "lego");
  const auto& refined = method(s, "refined");
  EXPECT_EQ(lego.frames, 40U);
  EXPECT_GT(refined.precision, lego.precision);
  EXPECT_GT(refined.recall, lego.recall - 0.05);
  for (const char* f : {"table.md", "table.csv", "table.json", "frames.csv", "ground_refined.ply",
                        "range_image_lego.png", "config.yaml"}) {
    EXPECT_TRUE(fs::exists(seq / "ground" / f)) << f;
  }
  // Same input, byte-identical tables.
  std::ifstream first(seq / "ground" / "table.json");
  const std::string a((std::istreambuf_iterator<char>(first)), {});
  score(seq);
  std::ifstream second(seq / "ground" / "table.json");
  const std::string b((std::istreambuf_iterator<char>(second)), {});
  EXPECT_EQ(a, b);
}

TEST(GroundJob, IndoorCorridorRefinedIsMorePreciseThanLegoAtComparableRecall) {
  // The corridor's first 60 frames: walls and floor only. The walls' lowest centimetres are
  // level with the floor; refined's wall-foot rule keeps them out of the ground.
  const GroundSummary s = score(simulate("indoor_corridor", 60));
  print("indoor_corridor", s);
  ASSERT_TRUE(s.labelled);
  const auto& lego = method(s, "lego");
  const auto& refined = method(s, "refined");
  EXPECT_EQ(refined.frames, 60U);
  EXPECT_GT(refined.precision, lego.precision);
  EXPECT_GT(refined.recall, lego.recall - 0.05);
}

TEST(GroundJob, BadRequestsAreUsageOrInputErrors) {
  EXPECT_THROW(parse_ground_methods("lego,ransac"), Error);
  EXPECT_THROW(parse_ground_methods(""), Error);
  EXPECT_EQ(parse_ground_methods("gpf,lego,gpf"), (std::vector<std::string>{"gpf", "lego"}));
  const fs::path seq = simulate("offroad_atv", 3);
  const Config config = load_config((seq / "config.yaml").string());
  GroundRequest request;
  request.input = seq.string();
  request.out_dir = (seq / "ground_bad").string();
  request.view_frame = 7;  // outside the 3 frames
  try {
    run_ground_job(config, request);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kUsage);
  }
  // A label file with the wrong count names the file.
  request.view_frame.reset();
  const fs::path labels = seq / "bad_labels";
  fs::create_directories(labels);
  for (const auto& entry : fs::directory_iterator(seq / "labels")) {
    std::ofstream(labels / entry.path().filename(), std::ios::binary) << "abcd";
  }
  request.labels_dir = labels.string();
  try {
    run_ground_job(config, request);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_NE(e.where().file.find("bad_labels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lidar_slam
