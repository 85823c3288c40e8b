#include "lidar_slam/eval/clock_offset.h"

#include <cmath>
#include <limits>
#include <optional>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

struct Candidate {
  std::size_t matched = 0;
  double ate = std::numeric_limits<double>::infinity();
};

Candidate try_offset(const Trajectory& trajectory, const Reference& reference,
                     EvalSettings settings, double offset) {
  settings.association.clock_offset_s = offset;
  settings.align = "se3";
  Candidate c;
  c.matched = associate(trajectory, reference, settings.association).matched.size();
  if (c.matched < 3) return c;
  try {
    c.ate = evaluate(trajectory, reference, settings).ate.rmse_m;
  } catch (const Error&) {
    // A degenerate fit at this offset is simply not a candidate.
  }
  return c;
}

}  // namespace

ClockOffsetEstimate estimate_clock_offset(const Trajectory& trajectory, const Reference& reference,
                                          const EvalSettings& settings,
                                          const ClockOffsetSearch& search) {
  const double centre = settings.association.clock_offset_s;
  const double step = search.step_s > 0.0 ? search.step_s : 0.01;
  const auto n = static_cast<long>(std::ceil(search.range_s / step));
  ClockOffsetEstimate out;
  std::vector<std::pair<double, Candidate>> grid;
  std::size_t best_matched = 0;
  for (long k = -n; k <= n; ++k) {
    const double offset = centre + static_cast<double>(k) * step;
    grid.emplace_back(offset, try_offset(trajectory, reference, settings, offset));
    ++out.evaluations;
    best_matched = std::max(best_matched, grid.back().second.matched);
  }
  const auto enough = [&](const Candidate& c) {
    return static_cast<double>(c.matched) >=
               search.min_match_fraction * static_cast<double>(best_matched) &&
           std::isfinite(c.ate);
  };
  std::optional<double> best;
  double best_ate = std::numeric_limits<double>::infinity();
  for (const auto& [offset, c] : grid) {
    if (enough(c) && c.ate < best_ate) {
      best_ate = c.ate;
      best = offset;
    }
  }
  if (!best) {
    throw_input_error(reference.file, -1,
                      "no clock offset within +-" + std::to_string(search.range_s) +
                          " s matches at least three frames");
  }
  // Golden-section search between the grid neighbours of the best grid point.
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = *best - step, hi = *best + step;
  auto cost = [&](double offset) {
    ++out.evaluations;
    const Candidate c = try_offset(trajectory, reference, settings, offset);
    return enough(c) ? c.ate : std::numeric_limits<double>::infinity();
  };
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = cost(x1), f2 = cost(x2);
  while (hi - lo > search.tolerance_s) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = cost(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = cost(x2);
    }
  }
  const double refined = 0.5 * (lo + hi);
  const double refined_ate = cost(refined);
  if (refined_ate < best_ate) {
    out.offset_s = refined;
    out.ate_rmse_m = refined_ate;
  } else {
    out.offset_s = *best;
    out.ate_rmse_m = best_ate;
  }
  return out;
}

}  // namespace lidar_slam
