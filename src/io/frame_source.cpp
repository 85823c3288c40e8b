#include "lidar_slam/io/frame_source.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <optional>
#include <system_error>

#include "frame_times.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/io/point_cloud_io.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam {

namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Where the parts of a sequence live. `drive` is set for KITTI raw drives: the folder
// holding velodyne_points/ and oxts/, whether the input named it or its velodyne_points/data.
struct Layout {
  fs::path root;
  fs::path frames;
  std::optional<fs::path> drive;
};

Layout detect_layout(const fs::path& root) {
  if (is_dir(root / "velodyne_points" / "data")) {
    return {root, root / "velodyne_points" / "data", root};
  }
  if (is_dir(root / "frames")) return {root, root / "frames", std::nullopt};
  // The input may also name a drive's velodyne_points/data folder itself.
  fs::path normal = fs::absolute(root).lexically_normal();
  if (!normal.has_filename()) normal = normal.parent_path();
  if (normal.filename() == "data" && normal.parent_path().filename() == "velodyne_points") {
    return {root, root, normal.parent_path().parent_path()};
  }
  return {root, root, std::nullopt};
}

// The number in a frame's file name (its last run of digits), which orders the sequence.
std::optional<std::uint64_t> frame_number(const std::string& stem) {
  const std::size_t last = stem.find_last_of("0123456789");
  if (last == std::string::npos) return std::nullopt;
  std::size_t first = last;
  while (first > 0 && std::isdigit(static_cast<unsigned char>(stem[first - 1]))) --first;
  if (last - first + 1 > 18) return std::nullopt;  // more digits than a uint64 surely holds
  return std::stoull(stem.substr(first, last - first + 1));
}

struct FrameFiles {
  std::map<std::uint64_t, std::string> by_number;
  std::size_t bin = 0;
  std::size_t pcd = 0;
};

void add_frame_file(const fs::path& file, FrameFiles& files) {
  const std::optional<std::uint64_t> number = frame_number(file.stem().string());
  if (!number) throw_input_error(file.string(), -1, "frame file name has no number to sort by");
  const auto [it, inserted] = files.by_number.emplace(*number, file.string());
  if (!inserted) {
    throw_input_error(file.string(), -1,
                      "same frame number " + std::to_string(*number) + " as " + it->second);
  }
}

FrameFiles scan_frames_dir(const fs::path& dir) {
  FrameFiles files;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || !is_file(entry.path())) continue;
    const std::string ext = detail::lower_extension(name);
    if (ext != ".bin" && ext != ".pcd") continue;
    (ext == ".bin" ? files.bin : files.pcd) += 1;
    add_frame_file(entry.path(), files);
  }
  if (ec) throw_input_error(dir.string(), -1, "cannot list the folder: " + ec.message());
  return files;
}

std::vector<std::string> list_frames(const fs::path& dir) {
  const FrameFiles files = scan_frames_dir(dir);
  if (files.bin > 0 && files.pcd > 0) {
    throw_input_error(dir.string(), -1,
                      "mixes .bin and .pcd frames (" + std::to_string(files.bin) + " .bin, " +
                          std::to_string(files.pcd) + " .pcd); keep one kind");
  }
  if (files.by_number.empty()) throw_input_error(dir.string(), -1, "no .bin or .pcd frames");
  std::vector<std::string> paths;
  paths.reserve(files.by_number.size());
  for (const auto& [number, path] : files.by_number) paths.push_back(path);
  return paths;
}

struct TimesCandidate {
  fs::path path;
  std::string label;  // as shown in time_source()
};

std::vector<TimesCandidate> times_candidates(const Layout& layout,
                                             const FrameSourceOptions& options) {
  std::vector<TimesCandidate> candidates;
  if (!options.times_file.empty()) candidates.push_back({options.times_file, options.times_file});
  candidates.push_back({layout.root / "times.txt", "times.txt"});
  if (layout.drive) {
    const fs::path& drive = *layout.drive;
    candidates.push_back(
        {drive / "velodyne_points" / "timestamps.txt", "velodyne_points/timestamps.txt"});
    candidates.push_back({drive / "oxts" / "timestamps.txt", "oxts/timestamps.txt"});
  }
  return candidates;
}

struct ChosenTimes {
  std::vector<double> stamps;
  std::string source;
};

ChosenTimes times_from_file(const TimesCandidate& c, std::size_t frames) {
  const detail::FrameTimes times = detail::read_frame_times(c.path.string());
  if (times.stamps.size() != frames) {
    // The place is the first time without a frame, or the end where the missing ones belong.
    const std::int64_t line =
        times.stamps.size() > frames ? times.lines[frames] : times.last_line + 1;
    throw_input_error(c.path.string(), line,
                      std::to_string(times.stamps.size()) + " times for " + std::to_string(frames) +
                          " frames (one time per frame)");
  }
  const std::string kind = times.date_time ? " date-time lines)" : " lines of seconds)";
  return {times.stamps, c.label + " (" + std::to_string(frames) + kind};
}

ChosenTimes choose_times(const Layout& layout, const FrameSourceOptions& options,
                         std::size_t frames) {
  if (!options.times_file.empty() && !is_file(options.times_file)) {
    throw_input_error(options.times_file, -1, "times file not found");
  }
  for (const TimesCandidate& c : times_candidates(layout, options)) {
    if (is_file(c.path)) return times_from_file(c, frames);
  }
  if (!(options.scan_period > 0.0)) {
    throw_usage_error("scan_period must be positive, got " + std::to_string(options.scan_period));
  }
  ChosenTimes chosen;
  for (std::size_t i = 0; i < frames; ++i) chosen.stamps.push_back(i * options.scan_period);
  chosen.source = "frame index x scan period " + std::to_string(options.scan_period) +
                  " s (no times file found)";
  return chosen;
}

// KITTI raw puts calib_*.txt in the date folder above the drive; copies keep them in calib/.
std::string find_calib_dir(const Layout& layout) {
  const fs::path base = layout.drive ? *layout.drive : layout.root;
  fs::path above = fs::absolute(base).lexically_normal();
  if (!above.has_filename()) above = above.parent_path();
  for (const fs::path& dir : {base / "calib", above.parent_path(), base}) {
    if (is_file(dir / "calib_imu_to_velo.txt")) return dir.string();
  }
  return {};
}

std::string find_labels_dir(const Layout& layout) {
  if (layout.drive) return {};
  const fs::path labels = layout.root / "labels";
  return is_dir(labels) ? labels.string() : std::string();
}

template <typename T>
std::vector<T> every_nth(const std::vector<T>& all, std::size_t stride) {
  std::vector<T> kept;
  kept.reserve((all.size() + stride - 1) / stride);
  for (std::size_t i = 0; i < all.size(); i += stride) kept.push_back(all[i]);
  return kept;
}

}  // namespace

FrameSource FrameSource::open(const std::string& input, const FrameSourceOptions& options) {
  if (options.stride == 0) throw_usage_error("--stride must be at least 1");
  FrameSource source = open_every_frame(input, options);
  if (options.stride == 1) return source;
  source.stride_ = options.stride;
  source.paths_ = every_nth(source.paths_, options.stride);
  source.stamps_ = every_nth(source.stamps_, options.stride);
  const std::string n = std::to_string(options.stride);
  source.time_source_ += ", stride " + n + " (frames 0, " + n + ", 2x" + n + ", ...)";
  return source;
}

FrameSource FrameSource::open_every_frame(const std::string& input,
                                          const FrameSourceOptions& options) {
  const fs::path root(input);
  std::error_code ec;
  if (!fs::exists(root, ec)) throw_input_error(input, -1, "no such folder");
  {
    if (std::shared_ptr<const RecordingFrames> r =
            open_recording_frames(input, {options.topic, options.stamp})) {
      FrameSource source;
      for (std::size_t i = 0; i < r->size(); ++i) source.paths_.push_back(r->frame_name(i));
      source.stamps_ = r->stamps();
      source.time_source_ = r->time_source();
      source.note_ = r->note();
      source.frames_dir_ = input;
      source.recording_ = std::move(r);
      return source;
    }
  }
  if (!is_dir(root)) throw_input_error(input, -1, "not a folder (give the folder of the frames)");
  if (options.stamp == FrameStamp::kBag) {
    throw_usage_error("--stamp bag is for bags; " + input + " is a folder of frame files");
  }
  const Layout layout = detect_layout(root);
  FrameSource source;
  source.paths_ = list_frames(layout.frames);
  ChosenTimes times = choose_times(layout, options, source.paths_.size());
  source.stamps_ = std::move(times.stamps);
  source.time_source_ = std::move(times.source);
  source.labels_dir_ = find_labels_dir(layout);
  source.calib_dir_ = find_calib_dir(layout);
  source.frames_dir_ = layout.frames.string();
  return source;
}

Scan FrameSource::read(std::size_t i) const {
  Scan scan;
  read(i, scan);
  return scan;
}

void FrameSource::read(std::size_t i, Scan& scan) const {
  if (i >= paths_.size()) {
    throw Error(ErrorKind::kInternal, "frame " + std::to_string(i) + " of " +
                                          std::to_string(paths_.size()) + " requested");
  }
  if (recording_) {
    recording_->read(i * stride_, scan);
  } else {
    read_scan(paths_[i], scan);
  }
  scan.index = i;
  scan.stamp = stamps_[i];
}

}  // namespace lidar_slam
