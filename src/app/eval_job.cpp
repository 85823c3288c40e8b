#include "lidar_slam/app/eval_job.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/common/fixed_text.h"
#include "lidar_slam/eval/drift_table.h"
#include "lidar_slam/eval/reference_export.h"
#include "lidar_slam/eval/result_json.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/kitti_calib.h"
#include "lidar_slam/io/trajectory_io.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

std::string vec_text(const Eigen::Vector3d& v) {
  return "(" + fixed(v.x(), 3) + ", " + fixed(v.y(), 3) + ", " + fixed(v.z(), 3) + ") m";
}

Eigen::Isometry3d extrinsic(const ExtrinsicOptions& e) {
  const double k = M_PI / 180.0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(k * e.yaw_deg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(k * e.pitch_deg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(k * e.roll_deg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(e.x, e.y, e.z);
  return t;
}

Eigen::Vector3d antenna(const Config& c) {
  return {c.sensor.gps_antenna.x, c.sensor.gps_antenna.y, c.sensor.gps_antenna.z};
}

/// The KITTI drive folder an OXTS path belongs to: DRIVE/oxts -> DRIVE.
std::string drive_folder_of(const std::string& gps) {
  fs::path p = fs::path(gps).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  if (p.filename() == "oxts") return p.parent_path().string();
  return fs::is_directory(p) ? p.string() : p.parent_path().string();
}

std::optional<std::string> find_calib(const ReferenceRequest& request) {
  std::vector<std::string> dirs{drive_folder_of(request.gps)};
  dirs.insert(dirs.end(), request.calib_search.begin(), request.calib_search.end());
  for (const auto& dir : dirs) {
    if (dir.empty()) continue;
    if (auto found = find_kitti_calib(dir, "calib_imu_to_velo.txt")) return found;
  }
  return std::nullopt;
}

/// OXTS: the IMU's pose -> the vehicle's: vehicle = imu * imu_T_vehicle.
void place_oxts(const Config& config, const ReferenceRequest& request, Reference& ref) {
  const Eigen::Isometry3d lidar_T_vehicle = extrinsic(config.sensor.mount).inverse();
  if (const auto calib = find_calib(request)) {
    // calib_imu_to_velo maps IMU points into the Velodyne frame: it is velo_T_imu.
    const Eigen::Isometry3d imu_T_velo = read_kitti_rigid_calib(*calib).inverse();
    move_reference_to_body(ref, imu_T_velo * lidar_T_vehicle,
                           "IMU-to-LiDAR extrinsic from " + *calib + " (LiDAR at " +
                               vec_text(imu_T_velo.translation()) +
                               " in the IMU frame), then sensor.mount");
    return;
  }
  Eigen::Isometry3d vehicle_T_imu = Eigen::Isometry3d::Identity();
  vehicle_T_imu.translation() = antenna(config);
  move_reference_to_body(ref, vehicle_T_imu.inverse(),
                         "no calib_imu_to_velo.txt found: IMU taken at sensor.gps_antenna " +
                             vec_text(antenna(config)) + " in the vehicle frame, axes aligned");
}

/// True when the first pose line has the 12 numbers of a KITTI pose file.
bool is_kitti_pose_file(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string field;
    std::size_t count = 0;
    while (fields >> field) ++count;
    if (count == 0 || line.find_first_not_of(" \t") == line.find('#')) continue;
    return count == 12;
  }
  return false;
}

}  // namespace

void apply_eval_overrides(Config& config, const EvalOverrides& o) {
  EvalOptions& e = config.eval;
  if (o.reference) e.reference = *o.reference;
  if (o.align) e.align = *o.align;
  if (o.first_metres) e.first_metres = *o.first_metres;
  if (o.start_attitude) e.start_attitude = *o.start_attitude;
  if (o.clock_offset_s) e.clock_offset_s = *o.clock_offset_s;
  if (o.max_gap_s) e.max_gap_s = *o.max_gap_s;
  if (o.rpe_delta_m) e.rpe_delta_m = *o.rpe_delta_m;
  if (e.reference != "ins" && e.reference != "gps") {
    throw_usage_error("--reference must be ins or gps");
  }
  parse_align_mode(e.align, true);  // throws on an unknown name
  if (!(e.first_metres > 0.0)) throw_usage_error("--first-metres must be > 0");
  if (!e.start_attitude.empty()) parse_given_attitude(e.start_attitude);  // throws when malformed
  if (!(e.rpe_delta_m > 0.0)) throw_usage_error("--rpe-delta must be > 0");
  if (!(e.max_gap_s >= 0.0)) throw_usage_error("--max-gap must be >= 0");
  if (!std::isfinite(e.clock_offset_s)) throw_usage_error("--clock-offset must be finite");
}

EvalSettings eval_settings(const Config& config) {
  EvalSettings s;
  s.association.clock_offset_s = config.eval.clock_offset_s;
  s.association.max_gap_s = config.eval.max_gap_s;
  s.align = config.eval.align;
  s.first_metres.metres = config.eval.first_metres;
  s.start_attitude.min_window_m = config.eval.first_metres;
  s.start_attitude.max_window_m = config.eval.start_window_max_m;
  if (!config.eval.start_attitude.empty()) {
    s.given_attitude = parse_given_attitude(config.eval.start_attitude);
  }
  s.rpe_delta_m = config.eval.rpe_delta_m;
  s.antenna_in_body = antenna(config);
  return s;
}

Reference load_reference(const Config& config, const ReferenceRequest& request,
                         EvalSettings& settings) {
  if (request.gps.empty() == request.gt_poses.empty()) {
    throw_usage_error("give exactly one reference: --gps LOG or --gt-poses FILE");
  }
  if (!request.gt_poses.empty()) {
    Reference ref =
        pose_reference(read_trajectory(request.gt_poses, request.gt_times), request.gt_poses);
    ref.body_note = "ground-truth poses taken as vehicle poses";
    // A KITTI pose file has no stamps of its own: never assume a rate.
    ref.row_stamps = request.gt_times.empty() && is_kitti_pose_file(request.gt_poses);
    return ref;
  }
  GpsReadOptions options;
  options.min_fix = parse_fix_name(config.eval.min_fix);
  options.topic = request.gps_topic;
  const GpsLog probe = read_gps_log(request.gps, options);
  if (probe.format == "oxts") {
    Reference ref;
    if (config.eval.reference == "ins") {
      // Velocities stay valid whatever the GPS fix, and integration must not skip records.
      ref = oxts_ins_reference(read_gps_log(request.gps, {FixQuality::kNone}));
    } else {
      ref = oxts_gps_reference(probe);
    }
    place_oxts(config, request, ref);
    return ref;
  }
  Reference ref = position_reference(probe);
  settings.antenna_in_body = antenna(config);
  ref.body_note = "positions of the GPS antenna, at sensor.gps_antenna " +
                  vec_text(settings.antenna_in_body) +
                  " in the vehicle frame (carried by the estimated pose)";
  return ref;
}

std::string summarize(const std::string& method, const EvalResult& r) {
  std::ostringstream out;
  out << method << ": distance " << fixed(r.drift.distance_m, 2) << " m, final drift "
      << with_uncertainty(r.drift.final_drift_m, r.drift_uncertainty.sigma_m, 3) << " m ("
      << with_uncertainty(r.drift.drift_pct, r.drift_uncertainty.sigma_pct, 3) << " %), horizontal "
      << with_uncertainty(r.drift.horizontal_drift_m, r.drift_uncertainty.horizontal_sigma_m, 3)
      << " m, vertical "
      << with_uncertainty(r.drift.vertical_drift_m, r.drift_uncertainty.vertical_sigma_m, 3)
      << " m, ATE RMSE " << fixed(r.ate.rmse_m, 3) << " m\n";
  out << "  reference " << r.reference_kind << " (" << r.reference_file << "); " << r.frames.size()
      << " of " << r.trajectory_frames << " frames matched";
  for (const auto& [reason, count] : r.association.reasons) out << ", " << count << " " << reason;
  out << "\n  alignment " << align_mode_name(r.alignment.mode) << ": " << r.alignment.detail
      << "\n";
  if (r.start_attitude)
    out << "  start attitude: " << start_attitude_text(*r.start_attitude) << "\n";
  if (!r.reference_body_note.empty()) out << "  body: " << r.reference_body_note << "\n";
  out << "  " << r.accuracy_note << "\n";
  if (!r.kitti.note.empty()) out << "  KITTI segments: " << r.kitti.note << "\n";
  return out.str();
}

std::string summarize_gate(const GateResult& gate) {
  std::ostringstream out;
  for (const auto& c : gate.checks) {
    out << (c.passed ? "gate ok: " : "REGRESSION: ") << c.message << "\n";
  }
  for (const auto& n : gate.notes) out << "gate note: " << n << "\n";
  return out.str();
}

std::string result_json_text(const NamedResult& result, const GateResult& gate) {
  nlohmann::ordered_json j = result_to_json(*result.result);
  j["method"] = result.method;
  if (gate.enabled) {
    nlohmann::ordered_json checks = nlohmann::ordered_json::array();
    for (const auto& c : gate.checks) {
      checks.push_back({{"method", c.method},
                        {"drift_pct", c.drift_pct},
                        {"limit_pct", c.limit_pct},
                        {"limit", c.limit_source},
                        {"passed", c.passed},
                        {"margin_pct", c.margin_pct}});
    }
    j["gate"] = {{"passed", gate.passed()}, {"checks", checks}, {"notes", gate.notes}};
  }
  return j.dump(2) + "\n";
}

void write_result_files(const std::string& dir, const NamedResult& result, const GateResult& gate,
                        const std::string& title) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw_input_error(dir, -1, "cannot create the output folder: " + ec.message());
  const fs::path d(dir);
  write_text_atomically((d / "result.json").string(), result_json_text(result, gate));
  write_text_atomically((d / "errors.csv").string(), errors_csv(*result.result));
  write_text_atomically((d / "trajectories.svg").string(), trajectories_svg({result}, title));
  write_text_atomically((d / "error_over_distance.svg").string(),
                        error_over_distance_svg({result}, title));
  write_text_atomically((d / "error_along_path.svg").string(), error_along_path_svg(result, title));
  write_text_atomically((d / "axis_error.svg").string(), axis_error_svg({result}, title));
}

EvalOutcome run_eval(const Config& config, const EvalRequest& request) {
  if (request.trajectory.empty()) throw_usage_error("--trajectory FILE is required");
  EvalSettings settings = eval_settings(config);
  const Reference reference = load_reference(config, request.reference, settings);
  const Trajectory trajectory = read_trajectory(request.trajectory, request.times);
  if (trajectory.empty()) throw_input_error(request.trajectory, -1, "the trajectory has no pose");

  EvalOutcome out;
  if (request.estimate_clock_offset) {
    out.clock = estimate_clock_offset(trajectory, reference, settings, request.clock_search);
    settings.association.clock_offset_s = out.clock->offset_s;
  }
  out.result = evaluate(trajectory, reference, settings);
  if (!request.export_reference.empty()) {
    write_text_atomically(request.export_reference, reference_export_tum(trajectory, out.result));
  }

  std::optional<Baseline> baseline;
  if (!request.baseline.empty()) baseline = load_baseline(request.baseline);
  out.gate = check_drift({{request.method, out.result.drift.drift_pct}}, request.max_drift_pct,
                         baseline ? &*baseline : nullptr, request.sequence);

  std::ostringstream summary;
  if (out.clock) {
    summary << "estimated clock offset " << fixed(out.clock->offset_s, 4) << " s (ATE RMSE "
            << fixed(out.clock->ate_rmse_m, 3) << " m after an SE(3) fit, "
            << out.clock->evaluations << " evaluations)\n";
  }
  summary << summarize(request.method, out.result) << summarize_gate(out.gate);
  if (!request.export_reference.empty()) {
    summary << "wrote the reference as associated (" << out.result.frames.size()
            << " poses, TUM) to " << request.export_reference << "\n";
  }
  out.json = result_json_text({request.method, &out.result}, out.gate);

  if (!request.out_dir.empty()) {
    // Written beside --out and swapped in when whole (common/atomic_file.h).
    StagedFolder staged(request.out_dir, request.force, "result.json", UnfinishedFolder::kDiscard);
    const std::string& dir = staged.dir();
    const NamedResult named{request.method, &out.result, {}};
    const std::string title = "eval: " + fs::path(request.trajectory).filename().string();
    write_result_files(dir, named, out.gate, title);
    write_text_atomically((fs::path(dir) / "config.yaml").string(), dump_config(config));
    ReportContext ctx;
    ctx.title = title;
    ctx.command_line = request.command_line;
    ctx.settings = {{"trajectory", request.trajectory},
                    {"config", request.config_file.empty() ? "defaults" : request.config_file},
                    {"eval.align", config.eval.align},
                    {"eval.reference (OXTS)", config.eval.reference},
                    {"eval.first_metres", fixed(config.eval.first_metres, 1) + " m"},
                    {"eval.max_gap_s", fixed(settings.association.max_gap_s, 3) + " s"},
                    {"clock offset", fixed(settings.association.clock_offset_s, 4) + " s" +
                                         (out.clock ? " (estimated)" : "")},
                    {"eval.rpe_delta_m", fixed(config.eval.rpe_delta_m, 1) + " m"}};
    ctx.files = {{"result.json", "all metrics, alignment, reference and frame counts"},
                 {"errors.csv", "position error of every matched frame over distance"},
                 {"trajectories.svg", "top view of the reference and the trajectory"},
                 {"error_over_distance.svg", "position error over distance"},
                 {"error_along_path.svg", "top view, the trajectory coloured by its error"},
                 {"axis_error.svg", "x, y and z error over distance"}};
    write_text_atomically((fs::path(dir) / "report.md").string(),
                          eval_report_markdown(named, out.gate, ctx));
    staged.commit();
    summary << "wrote " << request.out_dir << "/{result.json, errors.csv, report.md, "
            << "trajectories.svg, error_along_path.svg, error_over_distance.svg, axis_error.svg, "
               "config.yaml}\n";
  }
  out.summary = summary.str();
  return out;
}

}  // namespace lidar_slam
