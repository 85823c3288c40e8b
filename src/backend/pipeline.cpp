#include "lidar_slam/backend/pipeline.h"

#include <chrono>
#include <utility>

#include "lidar_slam/backend/deskew.h"
#include "lidar_slam/backend/voxel_filter.h"
#include "lidar_slam/frontend/feature_extraction.h"

namespace lidar_slam {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

/// LeGO's map clouds: edges from the less-sharp points; surfaces from the less-flat points
/// plus the segmentation's outliers, with ground kept apart.
MapQuery split_for_map(const Features& features) {
  MapQuery q;
  q.edges = positions(features.less_sharp);
  for (const FeaturePoint& f : features.less_flat)
    (f.ground ? q.ground : q.surfaces).push_back(f.p);
  for (const FeaturePoint& f : features.outliers) q.surfaces.push_back(f.p);
  return q;
}

/// The same clouds with each point's sweep time, voxel filtered for matching; de-skewed anew
/// at every association (`corrected_query`).
struct TimedQuery {
  FeatureCloud edges, surfaces, ground;
};

TimedQuery timed_query(const Features& features, const MappingOptions& m) {
  TimedQuery q;
  FeatureCloud surfaces = features.outliers;
  for (const FeaturePoint& f : features.less_flat) (f.ground ? q.ground : surfaces).push_back(f);
  q.edges = voxel_filter(features.less_sharp, m.scan_corner_leaf);
  q.surfaces = voxel_filter(surfaces, m.scan_surf_leaf);
  q.ground = voxel_filter(q.ground, m.scan_surf_leaf);
  return q;
}

void corrected_query(const TimedQuery& timed, const Eigen::Isometry3d& sweep_motion,
                     MapQuery& out) {
  const std::pair<const FeatureCloud*, std::vector<Eigen::Vector3f>*> clouds[] = {
      {&timed.edges, &out.edges}, {&timed.surfaces, &out.surfaces}, {&timed.ground, &out.ground}};
  for (const auto& [in, positions] : clouds) {
    FeatureCloud c = *in;
    deskew(c, sweep_motion);
    *positions = lidar_slam::positions(c);
  }
}

}  // namespace

SlamPipeline::SlamPipeline(const Config& config)
    : config_(config), odometry_(config.odometry), map_(config.mapping), moving_(config.moving) {}

FrameEstimate SlamPipeline::process(const Features& scan) {
  FrameEstimate estimate;
  // Points moving with the vehicle are found against the recent whole scans, then kept out of
  // every registration and of the map.
  if (!config_.moving.enabled) return process_static(scan, estimate);
  Features input = scan;
  estimate.moving_share = moving_.remove_moving(input, last_pose_ * velocity_);
  process_static(input, estimate);
  moving_.keep_as_reference(scan, estimate.pose);
  return estimate;
}

FrameEstimate SlamPipeline::process_static(const Features& input, FrameEstimate& estimate) {
  // De-skew takes the velocity of the last mapped poses: scan-to-scan odometry alone is too
  // noisy for it (frame-to-frame errors of 20 % on VLP-16), and a sweep corrected with the
  // wrong velocity is deformed differently every frame, which hurts more than the steady
  // smear of not correcting at all.
  const bool deskewing = config_.odometry.deskew && frames_ > 0;
  auto start = std::chrono::steady_clock::now();
  Features corrected;
  if (deskewing) {
    corrected = input;
    deskew(corrected, velocity_);
  }
  run_odometry(deskewing ? corrected : input, estimate);
  estimate.odometry_ms = ms_since(start);
  if (first_sweep_) add_first_sweep(estimate.pose);

  start = std::chrono::steady_clock::now();
  const MappingOptions& m = config_.mapping;
  // Without de-skew the scan's map clouds serve both the map query and the keyframe: split
  // once.
  MapQuery clouds;
  if (m.enabled && !deskewing) clouds = split_for_map(input);
  if (m.enabled && map_.keyframe_count() > 0 &&
      frames_ % static_cast<std::size_t>(m.every_n_frames) == 0) {
    refine_with_map(input, clouds, deskewing, estimate);
  }
  if (!is_finite(estimate.pose)) {  // never expected; a NaN must not reach the trajectory
    estimate.pose = last_pose_;
    estimate.skipped = true;
    estimate.non_finite = true;
    correction_ = Eigen::Isometry3d::Identity();
    odom_pose_ = last_pose_;
    last_motion_ = Eigen::Isometry3d::Identity();
  }

  // What is kept (the next scan's reference, the map's keyframe) is corrected with this
  // frame's own final motion, not the prior: keeping the prior's correction feeds each
  // frame's velocity error into the next one with the opposite sign, and the estimates
  // oscillate.
  const Eigen::Isometry3d motion = last_pose_.inverse() * estimate.pose;
  if (deskewing) {
    corrected = input;
    deskew(corrected, motion);
  }
  const Features& kept = deskewing ? corrected : input;
  if (m.enabled && config_.odometry.deskew && frames_ == 0) {
    first_sweep_ = input;
  } else if (keyframe_due(estimate.pose)) {
    add_keyframe(deskewing ? split_for_map(kept) : clouds, estimate.pose);
  }
  estimate.mapping_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  odometry_.keep_as_reference(kept);
  estimate.odometry_ms += ms_since(start);

  velocity_ = motion;
  last_pose_ = estimate.pose;
  ++frames_;
  return estimate;
}

void SlamPipeline::run_odometry(const Features& matched, FrameEstimate& estimate) {
  estimate.odometry = odometry_.estimate(matched, last_motion_);
  last_motion_ = estimate.odometry.motion;
  odom_pose_ = odom_pose_ * last_motion_;
  estimate.degenerate = estimate.odometry.degenerate();
  estimate.skipped = estimate.odometry.kept_prior || estimate.odometry.fell_back;
  // Between map updates the odometry carries the latest map correction forward.
  estimate.pose = correction_ * odom_pose_;
}

void SlamPipeline::refine_with_map(const Features& input, const MapQuery& clouds, bool deskewing,
                                   FrameEstimate& estimate) {
  const MappingOptions& m = config_.mapping;
  map_.update(estimate.pose.translation());
  if (deskewing) {
    // The sweep's motion is the step from the last pose to the estimate, so the query is
    // corrected again at every association. Correcting it once with the prior feeds each
    // frame's velocity error back with the opposite sign (a cloud corrected 0.5 d too far
    // moves the pose 0.5 d back): with the prior alone the pipeline diverged.
    const TimedQuery timed = timed_query(input, m);
    MapQuery query;
    estimate.mapping = refine_against_map(
        estimate.pose,
        [&](const Eigen::Isometry3d& pose) -> const MapQuery& {
          corrected_query(timed, last_pose_.inverse() * pose, query);
          return query;
        },
        map_, m);
  } else {
    const MapQuery query{voxel_filter(clouds.edges, m.scan_corner_leaf),
                         voxel_filter(clouds.surfaces, m.scan_surf_leaf),
                         voxel_filter(clouds.ground, m.scan_surf_leaf)};
    estimate.mapping = refine_against_map(estimate.pose, query, map_, m);
  }
  estimate.mapped = true;
  if (estimate.mapping.updated) {
    estimate.pose = estimate.mapping.pose;
    correction_ = estimate.pose * odom_pose_.inverse();
  } else {
    estimate.skipped = true;
  }
  estimate.degenerate = estimate.degenerate || estimate.mapping.weak_directions > 0;
}

bool SlamPipeline::keyframe_due(const Eigen::Isometry3d& pose) const {
  return config_.mapping.enabled && map_.wants_keyframe(pose);
}

void SlamPipeline::add_first_sweep(const Eigen::Isometry3d& second_pose) {
  // The first sweep's own motion is unknown when it arrives, so with de-skew it waits for the
  // second frame's odometry and enters the map corrected with that step (constant velocity).
  // Leaving it out instead made the second frame, posed by scan-to-scan odometry alone, the
  // map's anchor: its pitch error (0.11 deg on the distorted demo) tilted the whole map, and
  // the trajectory sank 0.4 mm a frame. The first pose is exact by definition.
  Features corrected = std::move(*first_sweep_);
  first_sweep_.reset();
  deskew(corrected, last_pose_.inverse() * second_pose);
  add_keyframe(split_for_map(corrected), last_pose_);
}

void SlamPipeline::add_keyframe(const MapQuery& full, const Eigen::Isometry3d& pose) {
  const MappingOptions& m = config_.mapping;
  map_.add_keyframe(pose, voxel_filter(full.edges, m.corner_leaf),
                    voxel_filter(full.surfaces, m.surf_leaf),
                    voxel_filter(full.ground, m.surf_leaf));
}

}  // namespace lidar_slam
