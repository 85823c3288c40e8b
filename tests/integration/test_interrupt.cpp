// Interrupted and failed runs of `lidar_slam run` and `compare`: Ctrl-C / SIGTERM mid-run
// leaves a results folder marked incomplete with the frames done so far; an output folder that
// cannot be written is a clear error (exit 2) that leaves no file presented as complete; the input
// is only read.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_process.h"
#include "hostile_scene.h"
#include "lidar_slam/common/error.h"
#include "output_files.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::CliProcess;
using testing::frames_done;

const std::string kSource = LIDAR_SLAM_SOURCE_DIR;
const fs::path kDrive = fs::path(LIDAR_SLAM_DATA_DIR) / "kitti_2011_09_26_drive_0005";
constexpr std::size_t kDriveFrames = 154;

fs::path scratch(const std::string& name) { return testing::scratch_dir("interrupt", name); }

// The signal goes once the bar says two frames are done; in a pipe the default is a line every
// 5 s, and the whole drive can finish in less, so these children draw the bar.
const testing::ChildOptions kBar{0, {"LIDAR_SLAM_PROGRESS=bar"}};

std::vector<std::string> run_args(const fs::path& input, const fs::path& out,
                                  const std::string& config = "configs/hdl64e_kitti.yaml") {
  return {"run",   "--config",  kSource + "/" + config, "--input", input.string(),
          "--out", out.string()};
}

std::size_t pose_lines(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

std::vector<fs::path> part_files(const fs::path& dir) {
  std::vector<fs::path> parts;
  if (!fs::is_directory(dir)) return parts;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".part") parts.push_back(e.path());
  }
  return parts;
}

// Starts a run on the real drive, sends `signal_number` once two frames are done and checks
// the folder it leaves.
void interrupt_after_two_frames(int signal_number, const std::string& name) {
  ASSERT_TRUE(fs::is_directory(kDrive)) << "real data missing: " << kDrive;
  const fs::path out = scratch(name) / "out";
  CliProcess child(run_args(kDrive, out), kBar);
  ASSERT_TRUE(child.started());
  ASSERT_TRUE(child.read_until([](const std::string& s) { return frames_done(s) >= 2; }, 300))
      << child.stderr_text();
  child.send(signal_number);
  const int code = child.wait(120);
  EXPECT_EQ(code, exit_code::kInterrupted) << child.stderr_text();

  std::ifstream json_file(out / "run.json");
  ASSERT_TRUE(json_file) << "no run.json after the interrupt";
  const nlohmann::json run = nlohmann::json::parse(json_file);
  EXPECT_EQ(run.at("complete"), false);
  const std::size_t frames = run.at("frames").get<std::size_t>();
  EXPECT_GE(frames, 2U);
  EXPECT_LT(frames, kDriveFrames) << "the run finished before the signal took effect";
  EXPECT_EQ(run.at("frames_requested").get<std::size_t>(), kDriveFrames);
  // The trajectory holds exactly the frames that finished, in every format.
  EXPECT_EQ(pose_lines(out / "trajectory.tum"), frames);
  EXPECT_EQ(pose_lines(out / "trajectory.kitti"), frames);
  EXPECT_EQ(pose_lines(out / "times.txt"), frames);
  EXPECT_TRUE(part_files(out).empty());
  EXPECT_NE(child.stderr_text().find("INTERRUPTED"), std::string::npos) << child.stderr_text();
}

TEST(Interrupt, SigintMidRunLeavesAnIncompleteFolderWithTheFinishedFrames) {
  interrupt_after_two_frames(SIGINT, "sigint");
}

TEST(Interrupt, SigtermMidRunLeavesAnIncompleteFolderWithTheFinishedFrames) {
  interrupt_after_two_frames(SIGTERM, "sigterm");
}

// SIGINT during the first method of a compare stops the whole compare: the later methods do
// not run, the exit code is 130, the cut run and compare.json say "complete": false, and no
// table or report is written (they would present the partial trajectory as a result).
TEST(Interrupt, SigintMidCompareStopsEveryMethodAndWritesNoTable) {
  ASSERT_TRUE(fs::is_directory(kDrive)) << "real data missing: " << kDrive;
  const fs::path out = scratch("compare") / "out";
  CliProcess child({"compare", "--config", kSource + "/configs/hdl64e_kitti.yaml", "--input",
                    kDrive.string(), "--gps", kDrive.string(), "--out", out.string()},
                   kBar);
  ASSERT_TRUE(child.started());
  ASSERT_TRUE(child.read_until([](const std::string& s) { return frames_done(s) >= 2; }, 300))
      << child.stderr_text();
  child.send(SIGINT);
  EXPECT_EQ(child.wait(300), exit_code::kInterrupted) << child.stderr_text();

  for (const char* name : {"table.md", "table.csv", "table.json", "report.md"}) {
    EXPECT_FALSE(fs::exists(out / name)) << name << " written by an interrupted compare";
  }
  EXPECT_FALSE(fs::exists(out / "refined")) << "the next method ran after the interrupt";
  EXPECT_FALSE(fs::exists(out / "gpf")) << "the next method ran after the interrupt";
  std::ifstream run_file(out / "lego" / "run.json");
  ASSERT_TRUE(run_file) << "no lego/run.json after the interrupt";
  const nlohmann::json run = nlohmann::json::parse(run_file);
  EXPECT_EQ(run.at("complete"), false);
  EXPECT_LT(run.at("frames").get<std::size_t>(), kDriveFrames);
  std::ifstream compare_file(out / "compare.json");
  ASSERT_TRUE(compare_file) << "no compare.json: the folder does not say it is incomplete";
  const nlohmann::json compare = nlohmann::json::parse(compare_file);
  EXPECT_EQ(compare.at("complete"), false);
  EXPECT_EQ(compare.at("interrupted"), "lego");
  EXPECT_TRUE(compare.at("finished").empty());
  EXPECT_NE(child.stderr_text().find("INTERRUPTED"), std::string::npos) << child.stderr_text();
  EXPECT_TRUE(part_files(out).empty());
}

// A short synthetic sequence for the failure cases (they end before the first frame or at
// the first write, so the scene does not matter).
fs::path small_sequence(const fs::path& dir, int frames = 30) {
  hostile::Sequence seq = hostile::drive(hostile::street(), frames, 0.5);
  hostile::write_sequence(seq, dir);
  return dir;
}

void expect_clear_failure(CliProcess& child, const std::string& what) {
  const int code = child.wait(120);
  EXPECT_EQ(code, exit_code::kBadInput) << what << ": " << child.stderr_text();
  EXPECT_NE(child.stderr_text().find("lidar_slam: error"), std::string::npos)
      << what << ": " << child.stderr_text();
}

TEST(FailedRun, OutputUnderProcCannotBeCreated) {
  const fs::path input = small_sequence(scratch("proc") / "input");
  // /proc refuses new entries even for root, where a chmod 0555 folder would not.
  CliProcess child(run_args(input, "/proc/lidar_slam_test/out", "configs/vlp16.yaml"));
  expect_clear_failure(child, "/proc");
  EXPECT_NE(child.stderr_text().find("/proc/lidar_slam_test/out"), std::string::npos);
}

TEST(FailedRun, OutputNamingAFileIsRefusedAndTheFileKept) {
  const fs::path dir = scratch("file_as_out");
  const fs::path input = small_sequence(dir / "input");
  const fs::path file = dir / "notes.txt";
  std::ofstream(file) << "keep me\n";
  CliProcess child(run_args(input, file, "configs/vlp16.yaml"));
  expect_clear_failure(child, "file as --out");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "keep me\n");
}

TEST(FailedRun, OutputBelowAFileCannotBeCreated) {
  const fs::path dir = scratch("below_file");
  const fs::path input = small_sequence(dir / "input");
  std::ofstream(dir / "blocker") << "x";
  CliProcess child(run_args(input, dir / "blocker" / "out", "configs/vlp16.yaml"));
  expect_clear_failure(child, "--out below a file");
}

// RLIMIT_FSIZE makes every write past 2000 bytes fail with EFBIG, as a full disk would (the
// trajectory of 30 frames is larger). The run must fail loudly, present nothing as done and
// leave no .part file (test_failed_writes.cpp fails each write in turn, for every command).
TEST(FailedRun, FullDiskIsAClearErrorAndNothingIsPresentedAsComplete) {
  const fs::path dir = scratch("full_disk");
  const fs::path input = small_sequence(dir / "input");
  const fs::path out = dir / "out";
  testing::ChildOptions options;
  options.file_size_limit = 2000;
  CliProcess child(run_args(input, out, "configs/vlp16.yaml"), options);
  expect_clear_failure(child, "full disk");
  // run.json is written (incomplete) before the first frame, so the folder says what it is.
  std::ifstream json_file(out / "run.json");
  ASSERT_TRUE(json_file) << "no run.json: the folder is not marked incomplete";
  const nlohmann::json run = nlohmann::json::parse(json_file, nullptr, false);
  ASSERT_FALSE(run.is_discarded()) << "run.json is half-written";
  EXPECT_EQ(run.at("complete"), false);
  EXPECT_TRUE(part_files(out).empty()) << part_files(out).front() << " left behind";
  // A file under its final name must be whole: the trajectory is too big for the limit, so it
  // may not exist at all (a truncated trajectory.tum would read as a shorter run).
  EXPECT_FALSE(fs::exists(out / "trajectory.tum"));
  EXPECT_FALSE(fs::exists(out / "trajectory.kitti"));
}

// The run only reads its input: nothing in the sequence folder changes, nothing is added.
TEST(FailedRun, InputIsOnlyRead) {
  const fs::path dir = scratch("read_only_input");
  const fs::path input = small_sequence(dir / "input", 4);
  auto snapshot = [&] {
    std::ostringstream s;
    for (const auto& e : fs::recursive_directory_iterator(input)) {
      struct stat st {};
      stat(e.path().c_str(), &st);
      s << e.path().string() << ' ' << st.st_size << ' ' << st.st_mtim.tv_sec << '.'
        << st.st_mtim.tv_nsec << ' ' << (st.st_mode & 07777) << '\n';
    }
    return s.str();
  };
  for (const auto& e : fs::recursive_directory_iterator(input)) {
    fs::permissions(e.path(),
                    fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                    fs::perm_options::remove);
  }
  const std::string before = snapshot();
  CliProcess child(run_args(input, dir / "out", "configs/vlp16.yaml"));
  EXPECT_EQ(child.wait(300), 0) << child.stderr_text();
  EXPECT_EQ(snapshot(), before);
  EXPECT_EQ(pose_lines(dir / "out" / "trajectory.tum"), 4U);
  for (const auto& e : fs::recursive_directory_iterator(input)) {
    fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  }
}

}  // namespace
}  // namespace lidar_slam
