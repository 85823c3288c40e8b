#include "lidar_slam/io/labels.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "lidar_slam/common/error.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

bool is_ground_label(std::uint32_t label) {
  // The high 16 bits are SemanticKITTI's instance id; the class is in the low 16.
  switch (label & 0xFFFFU) {
    case label_id::kRoad:
    case label_id::kParking:
    case label_id::kSidewalk:
    case label_id::kOtherGround:
    case label_id::kTerrain:
      return true;
    default:
      return false;
  }
}

bool is_moving_label(std::uint32_t label) {
  // SemanticKITTI numbers its moving classes 252..259 (255 is moving-motorcyclist).
  const std::uint32_t id = label & 0xFFFFU;
  return id >= label_id::kMovingCar && id <= label_id::kMovingOtherVehicle;
}

std::vector<std::uint32_t> read_labels(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) throw_input_error(path, -1, "cannot read the label file: " + ec.message());
  if (bytes % sizeof(std::uint32_t) != 0) {
    throw_input_error_at_offset(path, static_cast<std::int64_t>(bytes - bytes % 4),
                                "incomplete label: the file size " + std::to_string(bytes) +
                                    " is not a multiple of 4 (one uint32 per point)");
  }
  detail::check_scan_size(path, -1, bytes / sizeof(std::uint32_t), bytes,
                          "the file size " + std::to_string(bytes));
  std::vector<std::uint32_t> labels(bytes / sizeof(std::uint32_t));
  std::ifstream in(path, std::ios::binary);
  const auto wanted = static_cast<std::streamsize>(bytes);
  in.read(reinterpret_cast<char*>(labels.data()), wanted);
  if (in.gcount() != wanted) {
    throw_input_error_at_offset(path, in.gcount(), "file ended early while reading");
  }
  return labels;
}

void write_labels(const std::string& path, const std::vector<std::uint32_t>& labels) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw_input_error(path, -1, "cannot open for writing");
  out.write(reinterpret_cast<const char*>(labels.data()),
            static_cast<std::streamsize>(labels.size() * sizeof(std::uint32_t)));
  out.close();
  if (!out) throw_input_error(path, -1, "write failed");
}

}  // namespace lidar_slam
