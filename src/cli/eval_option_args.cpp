#include "eval_option_args.h"

namespace lidar_slam::cli {

void EvalOptionArgs::add_to(CLI::App& sub) {
  reference_option = sub.add_option("--reference", reference, "OXTS: ins (velocities) | gps")
                         ->check(CLI::IsMember({"ins", "gps"}));
  align_option =
      sub.add_option("--align", align,
                     "auto | origin | start-attitude | first-metres | se3 | sim3 | none (as given)")
          ->check(CLI::IsMember(
              {"auto", "origin", "start-attitude", "first-metres", "se3", "sim3", "none"}));
  first_metres_option = sub.add_option(
      "--first-metres", first_metres,
      "path length fitted by first-metres alignment (m; default: the config's eval.first_metres)");
  attitude_option = sub.add_option(
      "--start-attitude", attitude,
      "roll,pitch[,yaw] of the vehicle at the start (deg), for a position-only reference");
  clock_offset_option =
      sub.add_option("--clock-offset", clock_offset,
                     "added to trajectory times (s; default: the config's eval.clock_offset_s)");
  max_gap_option = sub.add_option(
      "--max-gap", max_gap,
      "reject frames between fixes farther apart (s; default: the config's eval.max_gap_s)");
  sub.add_option("--export-reference", export_reference,
                 "write the reference as scored (one pose per matched frame, at its frame time, "
                 "body-placed, local ENU) to this TUM file, for evo");
}

EvalOverrides EvalOptionArgs::given() const {
  EvalOverrides o;
  if (*reference_option) o.reference = reference;
  if (*align_option) o.align = align;
  if (*first_metres_option) o.first_metres = first_metres;
  if (*attitude_option) o.start_attitude = attitude;
  if (*clock_offset_option) o.clock_offset_s = clock_offset;
  if (*max_gap_option) o.max_gap_s = max_gap;
  return o;
}

}  // namespace lidar_slam::cli
