// The recordings end to end through the executable: info and run on the HDL-32E capture and
// the VLP-16 bag folder, exit 2 on a file that is no recording; KITTI frames in a PointCloud2
// bag written by tests/fixtures/write_ros2_bag.py (.db3) and by @mcap/core through
// tests/fixtures/write_mcap.js (.mcap) give the poses the PCD folder gives.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "cli_process.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

const std::string kSource = LIDAR_SLAM_SOURCE_DIR;
const std::string kRecordings = kSource + "/../shared/data/recordings";
const std::string kHdl32 = kRecordings + "/velodyne_pcap/hdl32_example.pcap";

using Outcome = testing::CliOutcome;

Outcome run_cli(const std::vector<std::string>& args) { return testing::run_to_end(args); }

std::size_t lines_in(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() || line[0] == '#' ? 0 : 1;
  return n;
}

/// `run` on the first 4 frames of `drive` from `bag`'s `topic` gives the trajectory, KITTI poses
/// and times of the same frames from the PCD folder, byte for byte (into out/bag and out/pcd).
void expect_bag_runs_as_the_pcd_frames(const std::string& bag, const std::string& topic,
                                       const std::string& drive, const fs::path& out) {
  const std::string config = kSource + "/configs/hdl64e_kitti.yaml";
  const Outcome from_bag = run_cli({"run", "--quiet", "--config", config, "--input", bag, "--topic",
                                    topic, "--out", (out / "bag").string()});
  ASSERT_EQ(from_bag.code, 0) << from_bag.err;
  const Outcome from_pcd = run_cli({"run", "--quiet", "--config", config, "--input", drive,
                                    "--frames", "0:4", "--out", (out / "pcd").string()});
  ASSERT_EQ(from_pcd.code, 0) << from_pcd.err;
  EXPECT_EQ(lines_in(out / "bag" / "trajectory.tum"), 4U);
  for (const char* file : {"trajectory.tum", "trajectory.kitti", "times.txt"}) {
    EXPECT_EQ(testing::bytes(out / "bag" / file), testing::bytes(out / "pcd" / file)) << file;
  }
}

TEST(RecordingsCli, RunOnTheHdl32eCaptureGivesOnePosePerSweep) {
  const fs::path out = testing::scratch_dir("recordings_cli", "hdl32");
  const Outcome o = run_cli({"run", "--quiet", "--config", kSource + "/configs/hdl32e.yaml",
                             "--input", kHdl32, "--out", (out / "run").string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines_in(out / "run" / "trajectory.tum"), 6U);  // info: 6 sweeps
  const Outcome info = run_cli({"info", kHdl32});
  EXPECT_EQ(info.code, 0) << info.err;
}

TEST(RecordingsCli, RunOnTheBagFolderAndInfoOnANonRecording) {
  const fs::path out = testing::scratch_dir("recordings_cli", "bag");
  const Outcome o =
      run_cli({"run", "--quiet", "--config", kSource + "/configs/vlp16.yaml", "--input",
               kRecordings + "/velodyne_ros2_nebula/vlp16/1673400471837873222", "--out",
               (out / "run").string()});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines_in(out / "run" / "trajectory.tum"), 5U);
  const Outcome bad = run_cli({"info", kSource + "/README.md"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("README.md: not a recording"), std::string::npos) << bad.err;
}

TEST(RecordingsCli, KittiPointCloud2BagRunsToTheSamePosesAsThePcdFolder) {
  const fs::path out = testing::scratch_dir("recordings_cli", "kitti_bag");
  const std::string drive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
  const std::string bag = (out / "kitti.db3").string();
  const std::string write =
      "python3 " + kSource + "/tests/fixtures/write_ros2_bag.py kitti " + drive + " 4 " + bag;
  ASSERT_EQ(std::system(write.c_str()), 0) << write;
  ASSERT_NO_FATAL_FAILURE(expect_bag_runs_as_the_pcd_frames(bag, "/kitti/points", drive, out));
  const std::string config = kSource + "/configs/hdl64e_kitti.yaml";
  // The same frames in an MCAP bag folder written by @mcap/core (zstd chunks, indexed).
  const fs::path folder = out / "mcap_bag";
  fs::create_directories(folder);
  const std::string mcap_write =
      "python3 " + kSource + "/tests/fixtures/write_ros2_bag.py kitti " + drive + " 4 - > " +
      (out / "stream.bin").string() + " && node " + kSource + "/tests/fixtures/write_mcap.js " +
      (folder / "kitti.mcap").string() + " zstd 1048576 < " + (out / "stream.bin").string();
  ASSERT_EQ(std::system(mcap_write.c_str()), 0) << mcap_write;
  std::ofstream(folder / "metadata.yaml") << "rosbag2_bagfile_information:\n"
                                             "  storage_identifier: mcap\n"
                                             "  relative_file_paths: [kitti.mcap]\n";
  const Outcome from_mcap = run_cli({"run", "--quiet", "--config", config, "--input",
                                     folder.string(), "--out", (out / "mcap").string()});
  ASSERT_EQ(from_mcap.code, 0) << from_mcap.err;
  for (const char* file : {"trajectory.tum", "trajectory.kitti", "times.txt"}) {
    EXPECT_EQ(testing::bytes(out / "mcap" / file), testing::bytes(out / "pcd" / file)) << file;
  }
  const std::string info_command = std::string(LIDAR_SLAM_BINARY) + " info " +
                                   (folder / "kitti.mcap").string() + " > " +
                                   (out / "info.txt").string();
  ASSERT_EQ(std::system(info_command.c_str()), 0) << info_command;
  const std::string info = testing::bytes(out / "info.txt");
  EXPECT_NE(info.find("ROS 2 bag (mcap)"), std::string::npos) << info;
  // Four scans 0.1 s apart; the OXTS records span the drive.
  EXPECT_NE(info.find("topic /kitti/points  sensor_msgs/msg/PointCloud2  4 messages over 0.31"),
            std::string::npos)
      << info;
  EXPECT_NE(info.find("topic /kitti/fix  sensor_msgs/msg/NavSatFix  "), std::string::npos) << info;
  EXPECT_NE(info.find("  duration "), std::string::npos) << info;
  // A damaged MCAP file: exit 2 naming the file and the byte.
  std::string damaged = testing::bytes(folder / "kitti.mcap");
  damaged[3] = 'Q';
  std::ofstream(out / "damaged.mcap", std::ios::binary) << damaged;
  const Outcome bad = run_cli({"info", (out / "damaged.mcap").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("damaged.mcap (byte 0): not an MCAP file"), std::string::npos) << bad.err;
  const Outcome wrong = run_cli({"run", "--quiet", "--config", config, "--input", bag, "--topic",
                                 "/points", "--out", (out / "wrong").string()});
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("no topic /points; the bag holds: /kitti/points"), std::string::npos)
      << wrong.err;
}

// A ROS 1 bag written by Debian's python3-rosbag (tests/fixtures/write_ros1_bag.py): the run
// gives the PCD folder's poses byte for byte, info lists it, eval reads its NavSatFix topic,
// and a truncated copy is exit 2 naming the file and the offset.
TEST(RecordingsCli, KittiRos1BagRunsToTheSamePosesAsThePcdFolder) {
  const fs::path out = testing::scratch_dir("recordings_cli", "kitti_ros1");
  const std::string drive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";
  const std::string write = "/usr/bin/python3 " + kSource +
                            "/tests/fixtures/write_ros1_bag.py kitti " + drive + " " +
                            out.string() + " lz4:4";
  ASSERT_EQ(std::system(write.c_str()), 0) << write;
  const std::string bag = (out / "kitti_lz4.bag").string();
  ASSERT_NO_FATAL_FAILURE(expect_bag_runs_as_the_pcd_frames(bag, "/velodyne_points", drive, out));
  EXPECT_NE(testing::bytes(out / "bag" / "run.json")
                .find("PointCloud2 header stamps of "
                      "/velodyne_points (4 messages, "
                      "--stamp header)"),
            std::string::npos);
  const Outcome info = run_cli({"info", bag});
  EXPECT_EQ(info.code, 0) << info.err;
  const Outcome eval = run_cli({"eval", "--trajectory", (out / "bag" / "trajectory.tum").string(),
                                "--gps", bag, "--gps-topic", "/fix", "--first-metres", "1"});
  EXPECT_EQ(eval.code, 0) << eval.err;
  std::ofstream(out / "cut.bag", std::ios::binary)
      << testing::bytes(fs::path(bag)).substr(0, 100000);
  const Outcome cut = run_cli({"info", (out / "cut.bag").string()});
  EXPECT_EQ(cut.code, 2);
  EXPECT_NE(cut.err.find("cut.bag (byte 13): bag header's index_pos"), std::string::npos)
      << cut.err;
}

}  // namespace
}  // namespace lidar_slam
