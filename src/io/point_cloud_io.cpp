#include "lidar_slam/io/point_cloud_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <pcl/console/print.h>

#include "lidar_slam/common/error.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

namespace detail {

std::uint64_t file_size_or_throw(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw_input_error(path, -1, "no such file");
  if (!fs::is_regular_file(status)) throw_input_error(path, -1, "not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw_input_error(path, -1, "cannot read the file size: " + ec.message());
  return static_cast<std::uint64_t>(size);
}

void check_scan_size(const std::string& path, std::int64_t line, std::uint64_t points,
                     std::uint64_t bytes, const std::string& what) {
  if (points <= kMaxScanPoints && bytes <= kMaxScanBytes) return;
  throw_input_error(path, line,
                    what + ": " + std::to_string(points) + " points in " + std::to_string(bytes) +
                        " bytes, more than a scan can hold (" + std::to_string(kMaxScanPoints) +
                        " points, " + std::to_string(kMaxScanBytes) +
                        " bytes): a corrupt file or not a single scan");
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void silence_pcl() {
  static const bool silenced = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)silenced;
}

}  // namespace detail

Scan read_scan(const std::string& path) {
  Scan scan;
  read_scan(path, scan);
  return scan;
}

void read_scan(const std::string& path, Scan& scan) {
  const std::string ext = detail::lower_extension(path);
  if (ext == ".bin") return read_kitti_bin(path, scan);
  if (ext == ".pcd") {
    scan = read_pcd(path);
    return;
  }
  throw_input_error(path, -1, "unknown scan format '" + ext + "' (expected .bin or .pcd)");
}

}  // namespace lidar_slam
