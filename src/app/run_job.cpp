#include "lidar_slam/app/run_job.h"

#include "lidar_slam/common/error.h"

namespace lidar_slam {

RunSummary run_slam(const Config&, const RunRequest&) {
  throw Error(ErrorKind::kInternal, "run_slam is not built yet");
}

}  // namespace lidar_slam
