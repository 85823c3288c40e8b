// write_file_atomically: the final name holds a whole file or nothing, and no .part file
// outlives a failed write.
#include "lidar_slam/common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lidar_slam_atomic_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(AtomicFile, WritesTheTextUnderTheFinalNameOnly) {
  const fs::path file = scratch("ok") / "a.txt";
  write_text_atomically(file.string(), std::string("one\0two\n", 8));
  EXPECT_EQ(read(file), std::string("one\0two\n", 8));
  EXPECT_FALSE(fs::exists(partial_path(file.string())));
}

TEST(AtomicFile, ReplacesAnEarlierFile) {
  const fs::path file = scratch("replace") / "a.txt";
  write_text_atomically(file.string(), "a long first version\n");
  write_text_atomically(file.string(), "short\n");
  EXPECT_EQ(read(file), "short\n");
}

TEST(AtomicFile, AWriterThatThrowsLeavesNeitherFileAndTheEarlierOneIntact) {
  const fs::path file = scratch("throws") / "a.txt";
  write_text_atomically(file.string(), "earlier\n");
  EXPECT_THROW(write_file_atomically(file.string(),
                                     [](const std::string& partial) {
                                       std::ofstream(partial) << "half of it";
                                       throw std::runtime_error("disk full");
                                     }),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(partial_path(file.string())));
  EXPECT_EQ(read(file), "earlier\n");
}

TEST(AtomicFile, AFailedRenameIsAnInputErrorAndRemovesThePart) {
  // A non-empty folder under the final name: the rename cannot replace it.
  const fs::path target = scratch("rename") / "a.txt";
  fs::create_directories(target / "inside");
  try {
    write_text_atomically(target.string(), "text\n");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().file, target.string());
  }
  EXPECT_FALSE(fs::exists(partial_path(target.string())));
  EXPECT_TRUE(fs::is_directory(target / "inside"));
}

TEST(AtomicFile, AnUnwritableFolderIsAnInputErrorNamingTheFile) {
  const fs::path file = scratch("missing") / "no_such_folder" / "a.txt";
  try {
    write_text_atomically(file.string(), "text\n");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().file, file.string());
  }
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

}  // namespace
}  // namespace lidar_slam
