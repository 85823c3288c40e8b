// MCAP files written by @mcap/core (tests/fixtures/write_mcap.js, the MCAP maintainers' own
// writer) from the messages tests/fixtures/write_ros2_bag.py encodes: with and without chunks,
// plain, zstd and lz4, with and without the summary's index, they must read as the same .db3
// bag reads; a truncated file gives its complete messages and says so; a damaged one is an
// input error at its byte.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "expect_input_error.h"
#include "lidar_slam/io/frame_source.h"
#include "lidar_slam/io/gps_log.h"
#include "lidar_slam/io/mcap_bag.h"
#include "lidar_slam/io/ros2_bag.h"
#include "lidar_slam/io/ros2_frames.h"
#include "lidar_slam/io/ros_messages.h"
#include "scratch_dir.h"

namespace lidar_slam {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::input_error_of;

const std::string kFixtures = std::string(LIDAR_SLAM_SOURCE_DIR) + "/tests/fixtures";
const std::string kDrive = std::string(LIDAR_SLAM_DATA_DIR) + "/kitti_2011_09_26_drive_0005";

struct Layout {
  std::string compression;  ///< none, zstd, lz4
  int chunk_bytes;          ///< 0: no chunks
  std::string index;        ///< index or noindex
};

// The messages of `source` ("layouts", "kitti DRIVE N") framed for write_mcap.js.
std::string write_stream(const fs::path& dir, const std::string& source) {
  const std::string out = (dir / "messages.bin").string();
  const std::string command =
      "python3 " + kFixtures + "/write_ros2_bag.py " + source + " - > " + out;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

// Those messages as an MCAP file written by @mcap/core.
std::string write_mcap(const fs::path& dir, const std::string& stream, const Layout& l) {
  EXPECT_TRUE(fs::is_directory(kFixtures + "/node_modules/@mcap/core"))
      << "the MCAP writer is missing: bash scripts/install_deps.sh installs it";
  const std::string out =
      (dir / (l.compression + std::to_string(l.chunk_bytes) + l.index + ".mcap")).string();
  const std::string command = "node " + kFixtures + "/write_mcap.js " + out + " " + l.compression +
                              " " + std::to_string(l.chunk_bytes) + " " + l.index + " < " + stream;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

std::string write_db3(const fs::path& dir, const std::string& source) {
  const std::string out = (dir / "bag.db3").string();
  const std::string command = "python3 " + kFixtures + "/write_ros2_bag.py " + source + " " + out;
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// What a bag gives, as text: per PointCloud2 topic its stamps and points (or its error's
// message); then the NavSatFix fixes. Equal texts: the two bags read the same.
std::string clouds(const std::string& bag, const std::vector<BagTopic>& topics) {
  std::string out;
  for (const BagTopic& t : topics) {
    if (t.type != kPointCloud2Type) continue;
    out += t.name + ":";
    try {
      const auto frames = open_ros2_frames(bag, t.name);
      for (std::size_t i = 0; i < frames->size(); ++i) {
        Scan s;
        frames->read(i, s);
        out += " " + std::to_string(frames->stamps()[i]) + " " + std::to_string(s.points.size());
        for (const Point& p : s.points) {  // field by field: Point has padding bytes
          for (const float v : {p.x, p.y, p.z, p.intensity, p.time}) out += testing::bytes_of(v);
          out += testing::bytes_of(p.ring);
        }
      }
    } catch (const Error& e) {
      out += e.message();
    }
    out += "\n";
  }
  return out;
}

std::string everything(const std::string& bag, const std::vector<BagTopic>& topics) {
  std::string out = clouds(bag, topics);
  GpsReadOptions options(FixQuality::kNone);
  for (const GpsFix& f : read_gps_log(bag, options).fixes) {
    out += std::to_string(f.stamp) + " " + std::to_string(f.lat_deg) + " " +
           std::to_string(f.lon_deg) + " " + std::to_string(f.alt_m) + "\n";
  }
  return out;
}

// Where two texts of everything() part, shown printably ("" when they are equal).
std::string difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  const auto printable = [](std::string s) {
    for (char& c : s) c = (c >= 32 && c < 127) ? c : '.';
    return s;
  };
  const std::size_t from = i > 40 ? i - 40 : 0;
  return "at character " + std::to_string(i) + ": '" + printable(a.substr(from, 120)) + "' vs '" +
         printable(b.substr(from, 120)) + "'";
}

TEST(Mcap, EveryChunkingAndCompressionReadsAsTheDb3Bag) {
  const fs::path dir = testing::scratch_dir();
  const std::string db3 = write_db3(dir, "layouts");
  const Ros2Db3 reference(db3);
  const std::string want = everything(db3, reference.topics());
  const std::string stream = write_stream(dir, "layouts");
  for (const Layout& l : std::vector<Layout>{{"none", 0, "index"},
                                             {"none", 0, "noindex"},
                                             {"none", 4096, "index"},
                                             {"zstd", 4096, "index"},
                                             {"zstd", 4096, "noindex"},
                                             {"lz4", 2000, "index"},
                                             {"lz4", 2000, "noindex"}}) {
    const std::string mcap = write_mcap(dir, stream, l);
    const McapBag bag(mcap);
    EXPECT_EQ(bag.note(), "") << mcap;
    ASSERT_EQ(bag.topics().size(), reference.topics().size()) << mcap;
    for (std::size_t i = 0; i < bag.topics().size(); ++i) {
      EXPECT_EQ(bag.topics()[i].name, reference.topics()[i].name) << mcap;
      EXPECT_EQ(bag.topics()[i].type, reference.topics()[i].type) << mcap;
      EXPECT_EQ(bag.topics()[i].messages, reference.topics()[i].messages) << mcap;
      EXPECT_EQ(bag.topics()[i].first_ns, reference.topics()[i].first_ns) << mcap;
      EXPECT_EQ(bag.topics()[i].last_ns, reference.topics()[i].last_ns) << mcap;
    }
    EXPECT_EQ(difference(everything(mcap, bag.topics()), want), "") << mcap;
  }
}

// KITTI frames stored in each compression give the very points the PCD reader gives.
TEST(Mcap, KittiFramesInEachCompressionEqualTheSameFramesAsPcd) {
  const fs::path dir = testing::scratch_dir();
  const FrameSource from_pcd = FrameSource::open(kDrive);
  const std::string stream = write_stream(dir, "kitti " + kDrive + " 2");
  for (const char* compression : {"none", "zstd", "lz4"}) {
    const std::string mcap = write_mcap(dir, stream, {compression, 1 << 20, "index"});
    const FrameSource from_bag = FrameSource::open(mcap);
    ASSERT_EQ(from_bag.size(), 2U) << compression;
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(from_bag.stamps()[i], from_pcd.stamps()[i]) << compression << " frame " << i;
      const Scan a = from_bag.read(i), b = from_pcd.read(i);
      ASSERT_EQ(a.points.size(), b.points.size()) << compression;
      for (std::size_t k = 0; k < a.points.size(); ++k) {
        ASSERT_EQ(std::memcmp(&a.points[k], &b.points[k], 4 * sizeof(float)), 0) << k;
      }
    }
  }
}

// A top-level record of a file: opcode, offset, content length.
struct Record {
  std::uint8_t op;
  std::size_t at;
  std::uint64_t length;
};

// The test's own walk over the records (magic, then opcode + uint64 length each).
std::vector<Record> records_of(const std::string& bytes) {
  std::vector<Record> out;
  for (std::size_t at = 8; at + 9 <= bytes.size();) {
    Record r{static_cast<std::uint8_t>(bytes[at]), at, 0};
    std::memcpy(&r.length, bytes.data() + at + 1, 8);
    out.push_back(r);
    at += 9 + r.length;
  }
  return out;
}

const Record& first_of(const std::vector<Record>& records, std::uint8_t op) {
  for (const Record& r : records) {
    if (r.op == op) return r;
  }
  ADD_FAILURE() << "no record of opcode " << int{op};
  return records.front();
}

// Every message of every topic of an MCAP file, read through the bag alone.
void read_all(const std::string& path) {
  McapBag bag(path);
  BagMessage m;
  for (const BagTopic& t : bag.topics()) {
    bag.start(t);
    while (bag.next(m)) {
    }
  }
}

// The index lets opening skip the chunks: a damaged chunk is found when it is read (and by
// the linear pass of the unindexed file at once).
TEST(Mcap, TheIndexOpensAFileWithoutDecompressingItsChunks) {
  const fs::path dir = testing::scratch_dir();
  const std::string stream = write_stream(dir, "layouts");
  for (const char* index : {"index", "noindex"}) {
    std::string bytes = file_bytes(write_mcap(dir, stream, {"zstd", 4096, index}));
    const Record chunk = first_of(records_of(bytes), 0x06);
    bytes[chunk.at + chunk.length / 2] ^= 0x5A;
    const fs::path damaged = dir / (std::string(index) + "_damaged.mcap");
    testing::write_file(damaged, bytes);
    if (std::string(index) == "index") {
      const McapBag bag(damaged.string());  // no error yet
      const Error e = input_error_of([&] { read_all(damaged.string()); });
      EXPECT_TRUE(contains(e.what(), "index_damaged.mcap (byte ")) << e.what();
    } else {
      const Error e = input_error_of([&] { McapBag bag(damaged.string()); });
      EXPECT_TRUE(contains(e.what(), "noindex_damaged.mcap (byte ")) << e.what();
    }
  }
}

TEST(Mcap, ATruncatedFileGivesItsCompleteMessagesAndSaysSo) {
  const fs::path dir = testing::scratch_dir();
  const std::string db3 = write_db3(dir, "layouts");
  const std::string whole = write_mcap(dir, write_stream(dir, "layouts"), {"lz4", 2000, "index"});
  const std::string bytes = file_bytes(whole);
  const std::vector<Record> records = records_of(bytes);
  // Cut inside the third chunk: the first two chunks' messages remain.
  std::vector<Record> chunks;
  for (const Record& r : records) {
    if (r.op == 0x06) chunks.push_back(r);
  }
  ASSERT_GE(chunks.size(), 4U);
  const fs::path cut = dir / "cut.mcap";
  testing::write_file(cut, bytes.substr(0, chunks[2].at + 20));
  const McapBag bag(cut.string());
  EXPECT_TRUE(contains(
      bag.note(), "truncated: it ends inside the record at byte " + std::to_string(chunks[2].at)))
      << bag.note();
  const McapBag full(whole);
  std::uint64_t kept = 0, all = 0;
  for (const BagTopic& t : full.topics()) all += t.messages;
  for (const BagTopic& t : bag.topics()) {
    EXPECT_LE(t.messages, full.find_topic(t.name, "").messages) << t.name;
    kept += t.messages;
  }
  EXPECT_GT(kept, 0U);
  EXPECT_LT(kept, all);
  EXPECT_TRUE(contains(bag.note(), std::to_string(kept) + " complete messages")) << bag.note();
  // FrameSource hands the note on (run prints it as a warning and keeps it in run.json).
  FrameSourceOptions plain;
  plain.topic = "/plain";
  const FrameSource frames = FrameSource::open(cut.string(), plain);
  EXPECT_EQ(frames.note(), bag.note());
  EXPECT_TRUE(contains(frames.time_source(), bag.note())) << frames.time_source();
  // What remains reads as the same messages of the whole file (one cloud a topic).
  std::size_t clouds_kept = 0;
  for (const BagTopic& t : bag.topics()) {
    if (t.type != kPointCloud2Type || t.messages == 0) continue;
    EXPECT_EQ(difference(clouds(cut.string(), {t}), clouds(db3, {t})), "") << t.name;
    ++clouds_kept;
  }
  EXPECT_GT(clouds_kept, 0U);
  // A cut inside the Header leaves nothing: an error at the magic, not an empty bag.
  testing::write_file(dir / "header.mcap", bytes.substr(0, 12));
  const Error e = input_error_of([&] { McapBag b((dir / "header.mcap").string()); });
  EXPECT_TRUE(contains(e.what(), "header.mcap (byte 0)")) << e.what();
}

// Each damage as its own file: the error names the file and the byte.
TEST(Mcap, DamagedFilesAreInputErrorsAtTheirByte) {
  const fs::path dir = testing::scratch_dir();
  const std::string stream = write_stream(dir, "layouts");
  const std::string bytes = file_bytes(write_mcap(dir, stream, {"none", 4096, "noindex"}));
  const Record chunk = first_of(records_of(bytes), 0x06);
  const std::size_t content = chunk.at + 9;
  const std::size_t records_length_at = content + 8 + 8 + 8 + 4 + 4;  // compression ""
  struct Damage {
    std::string name, expected;
    std::string bytes;
  };
  std::vector<Damage> damages;
  damages.push_back({"magic", "(byte 0): not an MCAP file", "\x89MCAQ0\r\n" + bytes.substr(8)});
  std::string crc = bytes;
  crc[content + 24] ^= 0x01;  // uncompressed_crc
  damages.push_back({"crc", "the CRC-32 of the chunk's records does not match", crc});
  std::string size = bytes;
  size[records_length_at + 2] ^= 0x01;  // the records' stored size, 65536 bytes more
  damages.push_back({"size",
                     "(byte " + std::to_string(records_length_at + 8) + "): the chunk's records of",
                     size});
  std::string inner = bytes;
  inner.replace(content + 24, 4, testing::bytes_of(std::uint32_t{0}));  // no CRC to check first
  inner[records_length_at + 8 + 1 + 6] = 0x7F;  // the first inner record's length, 2^55 more
  damages.push_back({"inner",
                     "(byte " + std::to_string(chunk.at) + "): in the chunk's records at byte 9",
                     inner});
  std::string method = file_bytes(write_mcap(dir, stream, {"lz4", 4096, "noindex"}));
  const std::size_t name_at = first_of(records_of(method), 0x06).at + 9 + 28 + 4;
  ASSERT_EQ(method.substr(name_at, 3), "lz4");
  method[name_at + 2] = '5';
  damages.push_back({"method", "unknown chunk compression 'lz5'", method});
  for (const Damage& d : damages) {
    const fs::path file = dir / (d.name + ".mcap");
    testing::write_file(file, d.bytes);
    const Error e = input_error_of([&] { read_all(file.string()); });
    EXPECT_TRUE(contains(e.what(), file.string() + " (byte ")) << d.name << ": " << e.what();
    EXPECT_TRUE(contains(e.what(), d.expected)) << d.name << ": " << e.what();
  }
}

}  // namespace
}  // namespace lidar_slam
