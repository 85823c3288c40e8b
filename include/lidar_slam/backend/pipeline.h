#pragma once
// The back end of one run: odometry for every frame, scan-to-map refinement every N frames,
// and the odometry between map updates composed with the latest map correction, so every
// frame gets a pose T_world_vehicle (first frame = world origin).
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lidar_slam/backend/local_map.h"
#include "lidar_slam/backend/moving_points.h"
#include "lidar_slam/backend/scan_to_map.h"
#include "lidar_slam/backend/two_step_odometry.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {

struct FrameEstimate {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  OdometryResult odometry;
  ScanToMapResult mapping;
  bool mapped = false;      ///< scan-to-map ran this frame
  bool degenerate = false;  ///< weak directions were projected out
  bool skipped = false;     ///< a registration kept its prior (too few features, bad solve)
  bool non_finite = false;  ///< the estimate was not finite: the last pose was kept
  /// Share of the scan's non-ground feature points dropped as moving with the vehicle
  /// (MovingPointFilter), in [0, 1].
  double moving_share = 0.0;
  double odometry_ms = 0.0;
  double mapping_ms = 0.0;
};

class SlamPipeline {
 public:
  explicit SlamPipeline(const Config& config);

  FrameEstimate process(const Features& features);

  const LocalMap& map() const { return map_; }
  std::size_t frames() const { return frames_; }

 private:
  /// process() of the scan without its moving points.
  FrameEstimate process_static(const Features& input, FrameEstimate& estimate);
  /// Scan-to-scan motion from the odometry's prior; the pose it gives with the map correction.
  void run_odometry(const Features& matched, FrameEstimate& estimate);
  /// Scan-to-map refinement of estimate.pose: of `clouds` (the split of `input`), or with
  /// de-skew of `input` re-corrected at every association.
  void refine_with_map(const Features& input, const MapQuery& clouds, bool deskewing,
                       FrameEstimate& estimate);
  bool keyframe_due(const Eigen::Isometry3d& pose) const;
  /// Adds the scan's map clouds, voxel filtered to the map's leaves, as a keyframe at pose.
  void add_keyframe(const MapQuery& clouds, const Eigen::Isometry3d& pose);
  /// With de-skew, the first sweep enters the map once the second frame's odometry gives its
  /// motion (see process()).
  void add_first_sweep(const Eigen::Isometry3d& second_pose);

  Config config_;
  TwoStepOdometry odometry_;
  LocalMap map_;
  MovingPointFilter moving_;
  std::size_t frames_ = 0;
  Eigen::Isometry3d last_motion_ = Eigen::Isometry3d::Identity();  ///< odometry's prior
  Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();     ///< last pose step, for de-skew
  Eigen::Isometry3d odom_pose_ = Eigen::Isometry3d::Identity();    ///< odometry only
  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();   ///< map * odom^-1
  Eigen::Isometry3d last_pose_ = Eigen::Isometry3d::Identity();
  std::optional<Features> first_sweep_;  ///< with de-skew, until its motion is known
};

}  // namespace lidar_slam
