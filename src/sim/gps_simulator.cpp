#include "lidar_slam/sim/gps_simulator.h"

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>

namespace lidar_slam::sim {
namespace {

bool inside(const std::vector<StretchSpec>& stretches, double t) {
  for (const StretchSpec& s : stretches) {
    if (t >= s.start && t < s.end) return true;
  }
  return false;
}

}  // namespace

FixQuality fix_at(const GpsSpec& spec, double t) {
  if (inside(spec.lost_stretches, t)) return FixQuality::kNone;
  if (inside(spec.float_stretches, t)) return FixQuality::kRtkFloat;
  return FixQuality::kRtkFixed;
}

std::vector<GpsFix> simulate_gps(const GpsSpec& spec,
                                 const std::function<Eigen::Vector3d(double)>& antenna_at,
                                 double t_end, double epoch0, Rng& rng) {
  const GeographicLib::LocalCartesian enu(spec.origin.lat, spec.origin.lon, spec.origin.alt);
  const double period = 1.0 / spec.rate;
  // Float bias: first-order Gauss-Markov, so float epochs wander smoothly by about
  // float_sigma instead of jumping.
  const double decay = std::exp(-period / spec.float_correlation_s);
  const double drive = std::sqrt(1.0 - decay * decay);
  const Eigen::Vector3d bias_sigma(spec.float_sigma_horizontal, spec.float_sigma_horizontal,
                                   spec.float_sigma_vertical);
  Eigen::Vector3d bias(rng.normal(), rng.normal(), rng.normal());
  bias = bias.cwiseProduct(bias_sigma);

  std::vector<GpsFix> fixes;
  Eigen::Vector3d last = antenna_at(0.0);
  const auto count = static_cast<long>(std::floor(t_end / period + 1e-9));
  for (long k = 0; k <= count; ++k) {
    const double t = k * period;
    const Eigen::Vector3d white(rng.normal() * spec.sigma_horizontal,
                                rng.normal() * spec.sigma_horizontal,
                                rng.normal() * spec.sigma_vertical);
    const Eigen::Vector3d step(rng.normal(), rng.normal(), rng.normal());
    bias = decay * bias + drive * step.cwiseProduct(bias_sigma);

    GpsFix fix;
    fix.stamp = epoch0 + t + spec.clock_offset;
    fix.fix = fix_at(spec, t);
    Eigen::Vector3d position = antenna_at(t) + white;
    switch (fix.fix) {
      case FixQuality::kRtkFixed:
        fix.satellites = 16;
        fix.hdop = 0.7;
        fix.accuracy_m = spec.sigma_horizontal;
        break;
      case FixQuality::kRtkFloat:
        position += bias;
        fix.satellites = 11;
        fix.hdop = 1.2;
        fix.accuracy_m = spec.float_sigma_horizontal;
        break;
      default:
        // A receiver without a fix repeats its last position; readers drop these epochs.
        position = last;
        fix.satellites = 3;
        fix.hdop = 9.9;
        fix.accuracy_m = -1.0;
        break;
    }
    last = position;
    fix.enu = position;
    enu.Reverse(position.x(), position.y(), position.z(), fix.lat_deg, fix.lon_deg, fix.alt_m);
    fix.line = static_cast<std::size_t>(k) + 1;
    fixes.push_back(fix);
  }
  return fixes;
}

}  // namespace lidar_slam::sim
