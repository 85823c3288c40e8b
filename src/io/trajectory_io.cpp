// TUM and KITTI trajectory files. Positions and matrices are printed so that they read back
// exactly, and reading then re-writing a written file gives the same bytes.
#include "lidar_slam/io/trajectory_io.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/time_parse.h"
#include "trajectory_rotation.h"

namespace lidar_slam {
namespace {

constexpr std::size_t kTumColumns = 8;
constexpr std::size_t kKittiColumns = 12;
// A rotation read from a file may be off by its print precision; beyond this it is not one.
constexpr double kMaxRotationDeviation = 1e-2;

std::vector<double> parse_numbers(const std::vector<std::string_view>& fields,
                                  const std::string& path, std::size_t line) {
  std::vector<double> values;
  values.reserve(fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto v = csv_text::parse_number(fields[k]);
    if (!v) {
      throw_input_error(
          path, static_cast<std::int64_t>(line),
          "column " + std::to_string(k + 1) + " '" + std::string(fields[k]) + "' is not a number");
    }
    values.push_back(*v);
  }
  return values;
}

// The reader's quaternion -> rotation step, shared with the writer below.
Eigen::Matrix3d rotation_from_tum(const Eigen::Quaterniond& q) {
  return q.normalized().toRotationMatrix();
}

// Quaternions are written in fixed point, in units of 1e-12 (about 2e-12 rad): coarse enough
// that the ~1e-16 noise of converting to a matrix and back never shows, fine enough for any
// trajectory. Positions keep every bit.
constexpr double kQuaternionUnitsPerOne = 1e12;
using QuaternionDigits = std::array<long long, 4>;  // x, y, z, w in those units

std::string format_quaternion_component(long long units) {
  const long long magnitude = units < 0 ? -units : units;
  const auto per_one = static_cast<long long>(kQuaternionUnitsPerOne);
  return csv_text::format("%s%lld.%012lld", units < 0 ? "-" : "", magnitude / per_one,
                          magnitude % per_one);
}

// The quaternion a reader gets from the printed digits, before it normalises.
Eigen::Quaterniond parsed_quaternion(const QuaternionDigits& d) {
  double v[4];
  for (int i = 0; i < 4; ++i) v[i] = *csv_text::parse_number(format_quaternion_component(d[i]));
  return Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
}

QuaternionDigits rounded_digits(const Eigen::Matrix3d& rotation) {
  Eigen::Quaterniond q(rotation);
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // q and -q are the same rotation
  return {
      std::llround(q.x() * kQuaternionUnitsPerOne), std::llround(q.y() * kQuaternionUnitsPerOne),
      std::llround(q.z() * kQuaternionUnitsPerOne), std::llround(q.w() * kQuaternionUnitsPerOne)};
}

// Rounding leaves a printed quaternion slightly off unit length, and the reader's
// normalisation can then move a digit, so a naive re-write could differ. Following
// digits -> reader's rotation -> digits until it repeats, and writing the smallest digits of
// that loop, picks digits that a read + write maps back onto themselves: re-writing a written
// file gives the same bytes.
QuaternionDigits tum_quaternion_digits(const Eigen::Matrix3d& rotation) {
  std::vector<QuaternionDigits> seen;
  QuaternionDigits digits = rounded_digits(rotation);
  for (int step = 0; step < 64; ++step) {
    const auto repeat = std::find(seen.begin(), seen.end(), digits);
    if (repeat != seen.end()) return *std::min_element(repeat, seen.end());
    seen.push_back(digits);
    digits = rounded_digits(rotation_from_tum(parsed_quaternion(digits)));
  }
  return digits;  // not reached in practice: the loop closes within a few steps
}

/// The times of a KITTI poses file, with the line of each, so that a count mismatch names
/// the first time without a pose or the end of the file where the missing ones belong.
struct PoseTimes {
  std::vector<double> seconds;
  std::vector<std::int64_t> lines;
  std::int64_t last_line = 0;
};

PoseTimes read_times(const std::string& path) {
  PoseTimes times;
  for (const auto& line : csv_text::read_text_lines(path)) {
    times.last_line = static_cast<std::int64_t>(line.number);
    if (csv_text::is_blank_or_comment(line.text)) continue;
    times.lines.push_back(times.last_line);
    if (const auto v = csv_text::parse_number(line.text)) {
      times.seconds.push_back(*v);
    } else if (const auto t = parse_datetime_seconds(line.text)) {
      times.seconds.push_back(*t);
    } else {
      throw_input_error(path, static_cast<std::int64_t>(line.number),
                        "expected one time (seconds or YYYY-MM-DD HH:MM:SS) per line");
    }
  }
  return times;
}

}  // namespace

Trajectory read_tum(const std::string& path) {
  Trajectory trajectory;
  for (const auto& line : csv_text::read_text_lines(path)) {
    if (csv_text::is_blank_or_comment(line.text)) continue;
    const auto fields = csv_text::split_whitespace(line.text);
    const auto at = static_cast<std::int64_t>(line.number);
    if (fields.size() != kTumColumns) {
      throw_input_error(
          path, at,
          "expected 8 columns (t x y z qx qy qz qw), found " + std::to_string(fields.size()));
    }
    const std::vector<double> v = parse_numbers(fields, path, line.number);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (!(norm > 1e-6 && norm < 1e6)) {
      throw_input_error(path, at, "quaternion has length " + csv_text::format("%g", norm));
    }
    StampedPose pose;
    pose.stamp = v[0];
    pose.pose.linear() = rotation_from_tum(q);
    pose.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    trajectory.push_back(pose);
  }
  return trajectory;
}

std::string tum_text(const Trajectory& trajectory) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  for (const StampedPose& p : trajectory) {
    const Eigen::Vector3d t = p.pose.translation();
    text += csv_text::format("%.9f", p.stamp);
    for (const double value : {t.x(), t.y(), t.z()}) text += ' ' + csv_text::format_exact(value);
    for (const long long units : tum_quaternion_digits(p.pose.linear())) {
      text += ' ' + format_quaternion_component(units);
    }
    text += '\n';
  }
  return text;
}

void write_tum(const std::string& path, const Trajectory& trajectory) {
  write_text_atomically(path, tum_text(trajectory));
}

Trajectory read_kitti_poses(const std::string& path, const std::string& times_path, double period) {
  Trajectory trajectory;
  for (const auto& line : csv_text::read_text_lines(path)) {
    if (csv_text::is_blank_or_comment(line.text)) continue;
    const auto fields = csv_text::split_whitespace(line.text);
    const auto at = static_cast<std::int64_t>(line.number);
    if (fields.size() != kKittiColumns) {
      throw_input_error(
          path, at,
          "expected 12 numbers (3x4 pose, row-major), found " + std::to_string(fields.size()));
    }
    const std::vector<double> v = parse_numbers(fields, path, line.number);
    Eigen::Matrix3d m;
    Eigen::Vector3d t;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m(r, c) = v[static_cast<std::size_t>(4 * r + c)];
      t(r) = v[static_cast<std::size_t>(4 * r + 3)];
    }
    const RotationFit fit = nearest_rotation(m);
    if (fit.deviation > kMaxRotationDeviation) {
      throw_input_error(path, at,
                        "rotation part is not a rotation (off by " +
                            csv_text::format("%.3g", fit.deviation) + ")");
    }
    StampedPose pose;
    pose.stamp = static_cast<double>(trajectory.size()) * period;
    pose.pose.linear() = fit.rotation;
    pose.pose.translation() = t;
    trajectory.push_back(pose);
  }
  if (!times_path.empty()) {
    const PoseTimes times = read_times(times_path);
    const std::size_t n = times.seconds.size();
    if (n != trajectory.size()) {
      const std::int64_t line =
          n > trajectory.size() ? times.lines[trajectory.size()] : times.last_line + 1;
      throw_input_error(times_path, line,
                        "has " + std::to_string(n) + " times but " + path + " has " +
                            std::to_string(trajectory.size()) + " poses");
    }
    for (std::size_t i = 0; i < n; ++i) trajectory[i].stamp = times.seconds[i];
  }
  return trajectory;
}

void write_kitti_poses(const std::string& path, const Trajectory& trajectory) {
  std::string text;
  for (const StampedPose& p : trajectory) {
    const Eigen::Matrix<double, 3, 4> m = p.pose.matrix().topRows<3>();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        if (r + c > 0) text += ' ';
        text += csv_text::format_exact(m(r, c));
      }
    }
    text += '\n';
  }
  write_text_atomically(path, text);
}

void write_times(const std::string& path, const Trajectory& trajectory) {
  std::string text;
  for (const StampedPose& p : trajectory) text += csv_text::format("%.9f\n", p.stamp);
  write_text_atomically(path, text);
}

Trajectory read_trajectory(const std::string& path, const std::string& times_path) {
  for (const auto& line : csv_text::read_text_lines(path)) {
    if (csv_text::is_blank_or_comment(line.text)) continue;
    const std::size_t columns = csv_text::split_whitespace(line.text).size();
    if (columns == kTumColumns) return read_tum(path);
    if (columns == kKittiColumns) return read_kitti_poses(path, times_path);
    throw_input_error(
        path, static_cast<std::int64_t>(line.number),
        "expected 8 columns (TUM) or 12 (KITTI poses), found " + std::to_string(columns));
  }
  throw_input_error(path, -1, "no poses in the file");
}

}  // namespace lidar_slam
