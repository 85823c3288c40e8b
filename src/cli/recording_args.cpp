#include "recording_args.h"

#include <map>

namespace lidar_slam::cli {

void add_recording_options(CLI::App* sub, std::string& topic, FrameStamp& stamp) {
  sub->add_option("--topic", topic,
                  "bag topic of the frames (default: the bag's only PointCloud2 topic)");
  sub->add_option("--stamp", stamp,
                  "a bag frame's time: header (its header stamp, default) or bag (the time the "
                  "recorder received it)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, FrameStamp>{
          {"header", FrameStamp::kHeader}, {"bag", FrameStamp::kBag}}));
}

}  // namespace lidar_slam::cli
