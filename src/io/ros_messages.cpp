// sensor_msgs/msg/PointCloud2 and NavSatFix from CDR, to the message definitions of
// common_interfaces (sensor_msgs/msg/PointField.msg gives the datatype codes).
#include "lidar_slam/io/ros_messages.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "lidar_slam/common/error.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {
namespace {

// PointField datatypes: INT8 1, UINT8 2, INT16 3, UINT16 4, INT32 5, UINT32 6, FLOAT32 7,
// FLOAT64 8. 0 marks a field the cloud does not have.
std::size_t datatype_bytes(std::uint8_t type) {
  static constexpr std::array<std::size_t, 9> kBytes{0, 1, 1, 2, 2, 4, 4, 4, 8};
  return type < kBytes.size() ? kBytes[type] : 0;
}

bool is_integer(std::uint8_t type) { return type >= 1 && type <= 6; }

struct Slot {
  std::size_t offset = 0;
  std::uint8_t type = 0;
  bool present() const { return type != 0; }
};

template <class T>
double load(const std::uint8_t* p, bool swap) {
  std::uint8_t b[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = swap ? p[sizeof(T) - 1 - i] : p[i];
  T v;
  std::memcpy(&v, b, sizeof(T));
  return static_cast<double>(v);
}

// A field's value at `point` (the host is little-endian, as cdr_reader.cpp states).
double value_at(const std::uint8_t* point, const Slot& s, bool swap) {
  const std::uint8_t* p = point + s.offset;
  switch (s.type) {
    case 1:
      return load<std::int8_t>(p, false);
    case 2:
      return load<std::uint8_t>(p, false);
    case 3:
      return load<std::int16_t>(p, swap);
    case 4:
      return load<std::uint16_t>(p, swap);
    case 5:
      return load<std::int32_t>(p, swap);
    case 6:
      return load<std::uint32_t>(p, swap);
    case 7:
      return load<float>(p, swap);
    default:
      return load<double>(p, swap);
  }
}

// A value as float; NaN (a dropped point) beyond float's range, where the cast is undefined.
float to_float(double v) {
  return std::fabs(v) <= std::numeric_limits<float>::max()
             ? static_cast<float>(v)
             : std::numeric_limits<float>::quiet_NaN();
}

/// A sweep lasts well under a second; times spread wider are not one sweep's.
constexpr double kMaxTimeSpreadS = 3600.0;

struct Layout {
  Slot x, y, z, intensity, ring, time;
  std::string time_name;
  std::uint32_t height = 0, width = 0, point_step = 0, row_step = 0;
  bool swap = false;
};

// The slot a field of this name fills, or nullptr; the first field of a name wins.
Slot* slot_for(const std::string& name, Layout& l) {
  Slot* s = nullptr;
  if (name == "x") s = &l.x;
  if (name == "y") s = &l.y;
  if (name == "z") s = &l.z;
  if (name == "intensity" || name == "i") s = &l.intensity;
  if (name == "ring") s = &l.ring;
  if (name == "time" || name == "t" || name == "timestamp") s = &l.time;
  return s != nullptr && !s->present() ? s : nullptr;
}

void read_fields(CdrReader& cdr, Layout& l) {
  const std::uint32_t n = cdr.sequence_count(13);  // name length, offset, datatype, count
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::string name = cdr.string();
    const std::uint32_t offset = cdr.u32();
    const std::uint8_t type = cdr.u8();
    const std::uint32_t count = cdr.u32();
    Slot* slot = slot_for(name, l);
    if (slot == nullptr) continue;
    if (datatype_bytes(type) == 0) {
      cdr.fail("field " + name + " has datatype " + std::to_string(type) + " (PointField has 1-8)");
    }
    if (count < 1) cdr.fail("field " + name + " has count 0");
    slot->offset = offset;
    slot->type = type;
    if (slot == &l.time) l.time_name = name;
  }
}

void check_layout(CdrReader& cdr, const Layout& l, std::size_t data_bytes) {
  const char* names[] = {"x", "y", "z", "intensity", "ring", "time"};
  const Slot* slots[] = {&l.x, &l.y, &l.z, &l.intensity, &l.ring, &l.time};
  if (!l.x.present() || !l.y.present() || !l.z.present()) {
    cdr.fail("a PointCloud2 without fields x, y and z");
  }
  for (int i = 0; i < 6; ++i) {
    if (slots[i]->present() &&
        std::uint64_t{slots[i]->offset} + datatype_bytes(slots[i]->type) > l.point_step) {
      cdr.fail(std::string("field ") + names[i] + " at offset " + std::to_string(slots[i]->offset) +
               " does not fit in point_step " + std::to_string(l.point_step));
    }
  }
  const std::uint64_t points = std::uint64_t{l.height} * l.width;
  if (points == 0) return;
  if (std::uint64_t{l.width} * l.point_step > l.row_step) {
    cdr.fail("row_step " + std::to_string(l.row_step) + " is less than width " +
             std::to_string(l.width) + " x point_step " + std::to_string(l.point_step));
  }
  const std::uint64_t needed =
      std::uint64_t{l.height - 1} * l.row_step + std::uint64_t{l.width} * l.point_step;
  if (needed > data_bytes) {
    cdr.fail(std::to_string(data_bytes) + " data bytes for " + std::to_string(l.height) +
             " rows of " + std::to_string(l.row_step) + " bytes");
  }
}

std::int16_t ring_value(CdrReader& cdr, double v) {
  if (!(v >= 0 && v <= std::numeric_limits<std::int16_t>::max())) {
    cdr.fail("ring value " + std::to_string(v) + " is not a laser index");
  }
  return static_cast<std::int16_t>(v);
}

// Appends the returns of one row; `times` gets the raw time of each kept point.
void decode_row(CdrReader& cdr, const Layout& l, const std::uint8_t* row, Scan& scan,
                std::vector<double>& times) {
  for (std::uint32_t c = 0; c < l.width; ++c) {
    const std::uint8_t* at = row + std::size_t{c} * l.point_step;
    Point p;
    p.x = to_float(value_at(at, l.x, l.swap));
    p.y = to_float(value_at(at, l.y, l.swap));
    p.z = to_float(value_at(at, l.z, l.swap));
    if (l.intensity.present()) p.intensity = to_float(value_at(at, l.intensity, l.swap));
    const double t = l.time.present() ? value_at(at, l.time, l.swap) : 0.0;
    if (l.time.present() && !std::isfinite(t)) p.x = std::numeric_limits<float>::quiet_NaN();
    const std::size_t before = scan.points.size();
    detail::add_return(scan, p);
    if (scan.points.size() == before) continue;
    if (l.ring.present()) scan.points.back().ring = ring_value(cdr, value_at(at, l.ring, l.swap));
    if (l.time.present()) times.push_back(t);
  }
}

// Seconds since the earliest kept point; integer times are nanoseconds (Ouster's t).
void set_times(const Layout& l, const std::vector<double>& times, Scan& scan) {
  if (times.empty()) return;
  const double scale = is_integer(l.time.type) ? 1e-9 : 1.0;
  const auto [low, high] = std::minmax_element(times.begin(), times.end());
  const double first = *low;
  if ((*high - first) * scale > kMaxTimeSpreadS) {
    throw_input_error(scan.path, -1,
                      "per-point times spread over " + std::to_string((*high - first) * scale) +
                          " s: not the times of one sweep");
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    scan.points[i].time = static_cast<float>((times[i] - first) * scale);
  }
}

}  // namespace

double ros_time_seconds(std::int32_t sec, std::uint32_t nanosec) {
  return static_cast<double>(sec) + static_cast<double>(nanosec) / 1e9;
}

double read_ros_header(CdrReader& cdr) {
  if (cdr.is_ros1()) cdr.u32();  // seq
  const std::int32_t sec = cdr.i32();
  const std::uint32_t nanosec = cdr.u32();
  if (nanosec >= 1000000000U)
    cdr.fail("header stamp nanosec " + std::to_string(nanosec) + " >= 1e9");
  cdr.string();  // frame_id
  return ros_time_seconds(sec, nanosec);
}

CloudTimeField decode_point_cloud2(CdrReader& cdr, Scan& scan) {
  Layout l;
  l.height = cdr.u32();
  l.width = cdr.u32();
  read_fields(cdr, l);
  l.swap = cdr.u8() != 0;  // is_bigendian
  l.point_step = cdr.u32();
  l.row_step = cdr.u32();
  const std::uint32_t bytes = cdr.sequence_count(1);
  const std::uint8_t* data = cdr.bytes(bytes);
  cdr.u8();  // is_dense: non-finite points are dropped whatever it says
  detail::check_scan_size(scan.path, -1, std::uint64_t{l.height} * l.width, bytes,
                          "the PointCloud2's height x width");
  check_layout(cdr, l, bytes);
  scan.points.clear();
  scan.points.reserve(std::size_t{l.height} * l.width);
  scan.has_ring = l.ring.present();
  scan.has_time = l.time.present();
  thread_local std::vector<double> times;
  times.clear();
  // A cloud of width 0 has no rows to visit, however large its height (fuzz_point_cloud2
  // finding: height 2^32 - 1 of width 0 looped for minutes).
  const std::uint32_t rows = l.width == 0 ? 0 : l.height;
  for (std::uint32_t r = 0; r < rows; ++r) {
    decode_row(cdr, l, data + std::size_t{r} * l.row_step, scan, times);
  }
  set_times(l, times, scan);
  const bool absolute =
      !times.empty() && std::fabs(times.front()) * (is_integer(l.time.type) ? 1e-9 : 1.0) > 1e5;
  return {l.time_name, absolute};
}

GpsFix decode_nav_sat_fix(CdrReader& cdr) {
  GpsFix fix;
  const auto status = static_cast<std::int8_t>(cdr.u8());
  cdr.u16();  // service: which constellations
  fix.lat_deg = cdr.f64();
  fix.lon_deg = cdr.f64();
  fix.alt_m = cdr.f64();
  std::array<double, 9> cov{};
  for (double& c : cov) c = cdr.f64();
  const std::uint8_t cov_type = cdr.u8();
  fix.fix = status < 0 ? FixQuality::kNone : status == 0 ? FixQuality::kSingle : FixQuality::kDgps;
  // COVARIANCE_TYPE_UNKNOWN is 0; the others give east and north variances on the diagonal.
  if (cov_type > 0 && std::isfinite(cov[0]) && std::isfinite(cov[4]) && cov[0] >= 0 &&
      cov[4] >= 0) {
    fix.accuracy_m = std::sqrt(0.5 * (cov[0] + cov[4]));
  }
  return fix;
}

}  // namespace lidar_slam
