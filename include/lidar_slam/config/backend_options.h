#pragma once
// Options of the back end: two-step odometry and scan-to-map mapping.
// The defaults are ours (`backend: lidar_slam`); `backend: lego_loam` sets LeGO-LOAM's values
// (shared/reference/lego_loam.md sections 5-6) through backend_preset.h. Why each default
// differs from LeGO's, with the figure that decided it: docs/ALGORITHMS.md, "Back-end presets".
#include <string>

#include "lidar_slam/config/field.h"

namespace lidar_slam {

struct OdometryOptions {
  int max_iterations = 25;              ///< Levenberg-Marquardt iterations per step, in all
  int reassociate_every = 5;            ///< iterations between correspondence searches
  int min_residuals = 10;               ///< a step with fewer residuals keeps its prior
  double nearest_sq_dist = 25.0;        ///< m^2, k-d tree gate
  double degeneracy_eigenvalue = 10.0;  ///< directions weaker than this are not moved along
  bool deskew = false;                  ///< constant-velocity de-skew (off for KITTI, pre-deskewed)
  std::string robust_loss = "huber";    ///< none | huber | cauchy | geman_mcclure
  double robust_loss_scale = 0.1;       ///< metres
  /// Minimiser of each step: normal_equations (Ceres' Levenberg-Marquardt written on the 6x6
  /// normal equations, the same steps: test_pose_solver) or ceres itself.
  std::string solver = "normal_equations";
  /// At a re-association a point ranks the k-d tree neighbours kept from its last search
  /// again instead of searching, when they provably hold its nearest (FeatureSearches): the
  /// same correspondences. false searches every time.
  bool reuse_searches = true;
};

template <class V>
void visit(V& v, OdometryOptions& o) {
  v.field("max_iterations", o.max_iterations, "iterations per step", 1.0, 1000.0);
  v.field("reassociate_every", o.reassociate_every, "iterations between re-association", 1.0,
          1000.0);
  v.field("min_residuals", o.min_residuals, "fewer residuals keep the motion prior", 1.0, 1e6);
  v.field("nearest_sq_dist", o.nearest_sq_dist, "m^2, correspondence gate", 0.0, 1e6);
  v.field("degeneracy_eigenvalue", o.degeneracy_eigenvalue, "weak-direction threshold", 0.0, 1e9);
  v.field("deskew", o.deskew, "constant-velocity de-skew");
  v.field("robust_loss", o.robust_loss, "none | huber | cauchy | geman_mcclure");
  v.field("robust_loss_scale", o.robust_loss_scale, "metres", 0.0, 100.0);
  v.field("solver", o.solver, "ceres | normal_equations");
  v.field("reuse_searches", o.reuse_searches, "rank kept k-d tree neighbours again (same results)");
}

struct MappingOptions {
  bool enabled = true;
  int every_n_frames = 1;  ///< scan-to-map cadence: every N-th frame is refined against the map
  /// Metres the vehicle moves between keyframes (a keyframe every frame or two at off-road
  /// speeds).
  double keyframe_distance = 0.6;
  double keyframe_radius = 50.0;  ///< metres, local map from keyframes within this
  int max_keyframes = 50;         ///< most keyframes in the local map (the newest are kept)
  double corner_leaf = 0.4;       ///< metres, voxel of the edge map
  double surf_leaf = 0.4;         ///< metres, voxel of the surface and ground maps
  /// Leaves of the current scan's clouds matched against the map. Coarser than the map's:
  /// the map keeps detail, the scan only needs enough well-spread residuals, and matching
  /// cost grows with their number (HDL-64E gives ~17k less-flat points a sweep).
  double scan_corner_leaf = 0.4;  ///< metres
  double scan_surf_leaf = 1.0;    ///< metres
  /// Ground planes are fitted over this many map neighbours within ground_max_sq_dist (other
  /// surfaces use LOAM's 5 within 1 m^2): ground is smooth, and five points on a sparse
  /// sensor often lie on one ring, which leaves the plane's tilt undetermined.
  int ground_neighbours = 10;
  double ground_max_sq_dist = 4.0;  ///< m^2
  /// A plane's neighbours must spread in two directions: middle covariance eigenvalue over
  /// the largest at least this (0 accepts collinear neighbourhoods, as LOAM does).
  double plane_min_spread = 0.1;
  /// Metres: edge points farther than this from their map line at the current estimate are
  /// not matched (0: LOAM's ungated matching). See MapMatchOptions::max_line_distance.
  double max_line_distance = 0.3;
  /// Weight of a ground plane residual against the others (1: all weighed alike, as LeGO).
  /// Ground is the one surface seen all around the vehicle at every frame and, after ground
  /// extraction, the cleanest; the other surfaces (crowns, wall-ring traces) carry small
  /// viewpoint-dependent biases that add up to pitch drift.
  double ground_weight = 10.0;
  /// Robust loss of the scan-to-map solve (none | huber | cauchy) and its scale, metres.
  /// Tighter than the odometry's: the map match starts close, so a residual of several
  /// centimetres is more likely a wrong correspondence than a pose error.
  std::string robust_loss = "huber";
  double robust_loss_scale = 0.05;
  /// Levenberg-Marquardt iterations of a scan-to-map solve, in all: with reassociate_every 2,
  /// three associations of two.
  int max_iterations = 6;
  int reassociate_every = 2;  ///< LM iterations between map correspondence searches
  /// At a re-association a scan point ranks the map candidates of its last search again
  /// instead of searching, whenever they provably hold its k nearest (CloudMatcher): the
  /// results are the same bits. false searches every point at every association, to check
  /// that.
  bool reuse_searches = true;
  int min_residuals = 50;                ///< a frame with fewer residuals keeps its odometry pose
  double degeneracy_eigenvalue = 100.0;  ///< directions weaker than this are not moved along
  /// Minimiser of each association: normal_equations (the same Levenberg-Marquardt steps as
  /// Ceres on the 6x6 normal equations) or ceres.
  std::string solver = "normal_equations";
};

template <class V>
void visit(V& v, MappingOptions& o) {
  v.field("enabled", o.enabled, "scan-to-map refinement on/off");
  v.field("every_n_frames", o.every_n_frames, "scan-to-map cadence", 1.0, 1000.0);
  v.field("keyframe_distance", o.keyframe_distance, "metres", 0.0, 100.0);
  v.field("keyframe_radius", o.keyframe_radius, "metres", 0.0, 10000.0);
  v.field("max_keyframes", o.max_keyframes, "local map bound", 1.0, 100000.0);
  v.field("corner_leaf", o.corner_leaf, "metres", 0.0, 10.0);
  v.field("surf_leaf", o.surf_leaf, "metres", 0.0, 10.0);
  v.field("scan_corner_leaf", o.scan_corner_leaf, "metres, current scan edges", 0.0, 10.0);
  v.field("scan_surf_leaf", o.scan_surf_leaf, "metres, current scan surfaces", 0.0, 10.0);
  v.field("ground_neighbours", o.ground_neighbours, "map neighbours of a ground plane", 3.0, 100.0);
  v.field("ground_max_sq_dist", o.ground_max_sq_dist, "m^2, ground neighbourhood gate", 0.0, 1e6);
  v.field("plane_min_spread", o.plane_min_spread, "reject line-like plane neighbourhoods", 0.0,
          1.0);
  v.field("max_line_distance", o.max_line_distance, "metres, edge-to-line gate", 0.0, 100.0);
  v.field("ground_weight", o.ground_weight, "ground residual weight", 0.0, 1000.0);
  v.field("robust_loss", o.robust_loss, "none | huber | cauchy | geman_mcclure");
  v.field("robust_loss_scale", o.robust_loss_scale, "metres", 0.0, 100.0);
  v.field("max_iterations", o.max_iterations, "scan-to-map iterations", 1.0, 1000.0);
  v.field("reassociate_every", o.reassociate_every, "iterations between re-association", 1.0,
          1000.0);
  v.field("reuse_searches", o.reuse_searches, "rank kept map candidates again (same results)");
  v.field("min_residuals", o.min_residuals, "fewer residuals skip the update", 0.0, 1e6);
  v.field("degeneracy_eigenvalue", o.degeneracy_eigenvalue, "weak-direction threshold", 0.0, 1e9);
  v.field("solver", o.solver, "ceres | normal_equations");
}

/// Points that move with the vehicle (a truck alongside, a car queueing ahead) fit the last
/// scan with no motion at all and outnumber the static world in dense traffic: left in, they
/// pull every registration towards standing still (issue 24). A non-ground point is taken as
/// moving when it lies on the last scan where it was (no motion) but not where the constant-
/// velocity prediction puts it; the prediction must move it far enough for the two to differ.
/// Off by default: it is not better on every sequence (docs/ALGORITHMS.md, "Points moving with
/// the vehicle").
struct MovingOptions {
  bool enabled = false;  ///< drop moving points from odometry, map matching and keyframes
  /// Metres: a point "lies on" the last scan when its nearest point there is this close.
  double match_distance = 0.1;
  /// The prediction must move the point at least this many times match_distance; slower,
  /// the two hypotheses cannot be told apart and every point is kept.
  double min_shift_ratio = 3.0;
  /// Scans kept to compare with (frames): the newest one the prediction has moved far enough
  /// from is used, so slow starts are judged over several frames instead of never.
  int window = 10;
};

template <class V>
void visit(V& v, MovingOptions& o) {
  v.field("enabled", o.enabled, "drop points that move with the vehicle");
  v.field("match_distance", o.match_distance, "metres, nearest-point gate", 0.0, 10.0);
  v.field("min_shift_ratio", o.min_shift_ratio, "prediction shift over match_distance", 1.0, 100.0);
  v.field("window", o.window, "frames kept to compare with", 1.0, 1000.0);
}

}  // namespace lidar_slam
