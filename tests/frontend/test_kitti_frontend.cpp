// The front end on the 154 real KITTI HDL-64E frames in shared/data (unpacked by the
// unpack_data CTest fixture into LIDAR_SLAM_DATA_DIR).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "lidar_slam/config/config.h"
#include "lidar_slam/frontend/front_end.h"
#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"
#include "lidar_slam/io/point_cloud_io.h"

namespace lidar_slam {
namespace {

std::vector<std::string> kitti_frames() {
  const std::filesystem::path dir = std::filesystem::path(LIDAR_SLAM_DATA_DIR) /
                                    "kitti_2011_09_26_drive_0005/velodyne_points/data";
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".pcd") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

Config kitti_config() {
  return load_config(std::string(LIDAR_SLAM_SOURCE_DIR) + "/configs/hdl64e_kitti.yaml");
}

/// Height at the sensor of the least-squares plane through the ground cells 3-20 m away.
double ground_plane_height(const RangeImage& image, const GroundLabels& labels) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double n = 0;
  for (std::size_t cell = 0; cell < labels.cells.size(); ++cell) {
    if (labels.cells[cell] != GroundLabel::kGround) continue;
    const Eigen::Vector3d p = image.point[cell].cast<double>();
    const double r = std::hypot(p.x(), p.y());
    if (r < 3.0 || r > 20.0) continue;
    sum += p;
    outer += p * p.transpose();
    ++n;
  }
  if (n < 3) return NAN;
  const Eigen::Vector3d mean = sum / n;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(outer / n - mean * mean.transpose());
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);
  return normal.dot(mean) / normal.z();  // z where the plane meets the vertical through 0
}

class KittiFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    frames_ = kitti_frames();
    if (frames_.empty()) GTEST_SKIP() << "real data not unpacked in " << LIDAR_SLAM_DATA_DIR;
    ASSERT_EQ(frames_.size(), 154U);
  }
  std::vector<std::string> frames_;
};

TEST_F(KittiFrames, ScanOrderGivesAll64RowsWithTheGroundAtTheBottom) {
  const Config config = kitti_config();
  int least_filled_row = 1 << 30;
  for (const std::string& path : frames_) {
    const Scan scan = read_pcd(path);
    const RangeImage image = project_scan(scan, config.sensor);
    ASSERT_STREQ(image.row_source, "scan-order") << path;
    std::vector<double> elevation_sum(64, 0.0);
    std::vector<int> filled(64, 0);
    std::vector<float> near_ahead_z;  // returns 5-15 m straight ahead, bottom 16 rows
    for (int row = 0; row < image.rows; ++row) {
      for (int col = 0; col < image.cols; ++col) {
        const int cell = image.index(row, col);
        if (!image.valid(cell)) continue;
        const Eigen::Vector3f& p = image.point[static_cast<std::size_t>(cell)];
        ++filled[static_cast<std::size_t>(row)];
        elevation_sum[static_cast<std::size_t>(row)] += std::atan2(p.z(), std::hypot(p.x(), p.y()));
        if (row < 16 && p.x() > 5.F && p.x() < 15.F && std::abs(p.y()) < 2.F) {
          near_ahead_z.push_back(p.z());
        }
      }
    }
    // Frame 153's file is cut short: its last 11 lasers (the bottom rows) are missing.
    const int lowest_row = path.find("0000000153.pcd") != std::string::npos ? 11 : 0;
    for (int row = 0; row < lowest_row; ++row) ASSERT_EQ(filled[static_cast<std::size_t>(row)], 0);
    for (int row = lowest_row; row < 64; ++row) {
      if (row > lowest_row || lowest_row == 0) {
        least_filled_row = std::min(least_filled_row, filled[static_cast<std::size_t>(row)]);
      }
      // (frame 153's last laser, row 11, is cut off after a fifth of its turn)
      ASSERT_GT(filled[static_cast<std::size_t>(row)], row == lowest_row && row > 0 ? 300 : 500)
          << path << " row " << row;
      if (row > lowest_row) {
        // Rows are ordered bottom to top: each row's mean elevation is above the previous one.
        ASSERT_GT(
            elevation_sum[static_cast<std::size_t>(row)] / filled[static_cast<std::size_t>(row)],
            elevation_sum[static_cast<std::size_t>(row) - 1] /
                filled[static_cast<std::size_t>(row) - 1])
            << path << " row " << row;
      }
    }
    // The road ahead is seen by the bottom rows, 1.73 m below the sensor.
    ASSERT_GT(near_ahead_z.size(), 100U) << path;
    std::nth_element(near_ahead_z.begin(), near_ahead_z.begin() + near_ahead_z.size() / 2,
                     near_ahead_z.end());
    EXPECT_NEAR(near_ahead_z[near_ahead_z.size() / 2], -1.73, 0.15) << path;
  }
  std::printf("least filled row over 154 frames: %d cells of 1800\n", least_filled_row);
}

TEST_F(KittiFrames, EveryMethodFindsTheRoadPlane173mBelowTheSensor) {
  const Config config = kitti_config();
  for (const std::string method : {"lego", "refined", "gpf"}) {
    const FrontEnd front_end(config, method);
    double min_height = 1e9, max_height = -1e9, sum = 0;
    std::size_t min_ground = SIZE_MAX;
    for (const std::string& path : frames_) {
      const FrontEndResult r = front_end.process(read_pcd(path));
      const double height = ground_plane_height(r.image, r.ground);
      ASSERT_TRUE(std::isfinite(height)) << method << " " << path;
      EXPECT_NEAR(height, -1.73, 0.2) << method << " " << path;
      min_height = std::min(min_height, height);
      max_height = std::max(max_height, height);
      sum += height;
      const auto ground = static_cast<std::size_t>(
          std::count(r.ground.cells.begin(), r.ground.cells.end(), GroundLabel::kGround));
      min_ground = std::min(min_ground, ground);
      EXPECT_GT(ground, 10000U) << method << " " << path;
      // Ground never becomes an edge, flats always come from the ground.
      for (const FeaturePoint& f : r.features.sharp) ASSERT_FALSE(f.ground);
      for (const FeaturePoint& f : r.features.flat) ASSERT_TRUE(f.ground);
      EXPECT_GT(r.features.sharp.size(), 100U);
      EXPECT_GT(r.features.flat.size(), 100U);
    }
    EXPECT_NEAR(sum / static_cast<double>(frames_.size()), -1.73, 0.06) << method;
    std::printf("%-8s plane height mean %.3f m, range [%.3f, %.3f]; fewest ground cells %zu\n",
                method.c_str(), sum / static_cast<double>(frames_.size()), min_height, max_height,
                min_ground);
  }
}

}  // namespace
}  // namespace lidar_slam
