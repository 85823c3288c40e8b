// KITTI rigid calibrations (calib_imu_to_velo.txt, calib_velo_to_cam.txt): "R:" with 9
// numbers row-major and "T:" with 3; other keys (calib_time, delta_f...) are ignored.
#include "lidar_slam/io/kitti_calib.h"

#include <filesystem>
#include <string>
#include <vector>

#include "csv_text.h"
#include "lidar_slam/common/error.h"
#include "trajectory_rotation.h"

namespace lidar_slam {
namespace {

std::vector<double> key_values(const std::string& path, std::size_t line, std::string_view rest,
                               std::size_t expected, const char* key) {
  const auto fields = csv_text::split_whitespace(rest);
  const auto at = static_cast<std::int64_t>(line);
  if (fields.size() != expected) {
    throw_input_error(path, at,
                      std::string(key) + " needs " + std::to_string(expected) + " numbers, found " +
                          std::to_string(fields.size()));
  }
  std::vector<double> values;
  for (const auto& f : fields) {
    const auto v = csv_text::parse_number(f);
    if (!v)
      throw_input_error(path, at,
                        std::string(key) + " value '" + std::string(f) + "' is not a number");
    values.push_back(*v);
  }
  return values;
}

}  // namespace

Eigen::Isometry3d read_kitti_rigid_calib(const std::string& path) {
  std::vector<double> r, t;
  std::size_t r_line = 0;
  for (const auto& line : csv_text::read_text_lines(path)) {
    const std::string_view text = csv_text::trim(line.text);
    if (text.rfind("R:", 0) == 0) {
      r = key_values(path, line.number, text.substr(2), 9, "R");
      r_line = line.number;
    } else if (text.rfind("T:", 0) == 0) {
      t = key_values(path, line.number, text.substr(2), 3, "T");
    }
  }
  if (r.empty()) throw_input_error(path, -1, "no 'R:' line");
  if (t.empty()) throw_input_error(path, -1, "no 'T:' line");

  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i) m(i / 3, i % 3) = r[static_cast<std::size_t>(i)];
  // KITTI prints R to 7 digits; a rotation that far off is a broken file, not rounding.
  const RotationFit fit = nearest_rotation(m);
  if (fit.deviation > 1e-2) {
    throw_input_error(
        path, static_cast<std::int64_t>(r_line),
        "R is not a rotation (off by " + csv_text::format("%.3g", fit.deviation) + ")");
  }
  Eigen::Isometry3d calib = Eigen::Isometry3d::Identity();
  calib.linear() = fit.rotation;
  calib.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return calib;
}

std::optional<std::string> find_kitti_calib(const std::string& drive_dir,
                                            const std::string& file_name) {
  namespace fs = std::filesystem;
  const fs::path dir(drive_dir);
  // KITTI keeps calibrations per date, one level above the drive; repackaged drives carry
  // them in calib/ or next to the data.
  for (const fs::path& candidate :
       {dir / "calib" / file_name, dir / file_name, (dir / ".." / file_name).lexically_normal()}) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return std::nullopt;
}

}  // namespace lidar_slam
