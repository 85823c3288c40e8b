#pragma once
// MCAP files (ROS 2's default bag storage since Iron), read to the published specification
// (mcap.dev/spec): the magic, then records of a 1-byte opcode and a uint64 length; messages
// in the data section or inside Chunk records (stored plain, zstd- or lz4-compressed, with a
// CRC-32 of their records). Opening indexes the messages: from the summary section's Chunk
// Index and the Message Index records after each chunk when the file has them (no chunk is
// decompressed), else by one pass over the data section, which also recovers the complete
// messages of a truncated file and says so (note()). A message is read when asked for, its
// chunk decompressed once and kept until a message of another chunk is read.
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lidar_slam/io/bag_reader.h"

namespace lidar_slam {

namespace mcap {
class Fields;
class ChunkDecoder;
}  // namespace mcap

class McapBag : public BagReader {
 public:
  explicit McapBag(const std::string& path);
  ~McapBag() override;
  McapBag(const McapBag&) = delete;
  McapBag& operator=(const McapBag&) = delete;

  const std::string& path() const override { return path_; }
  const std::vector<BagTopic>& topics() const override { return topics_; }
  const std::string& note() const override { return note_; }
  void start(const BagTopic& topic, std::size_t prefix_bytes = 0) override;
  bool next(BagMessage& message) override;
  void read_message(std::int64_t id, BagMessage& message) override;

 private:
  /// Where one Message record is: in the file, or in the records of a chunk.
  struct Place {
    std::uint16_t channel = 0;
    std::int64_t chunk = -1;     ///< file offset of the Chunk record; -1: in the data section
    std::uint64_t offset = 0;    ///< of the Message record: in the file, or in the chunk's records
    std::uint64_t log_time = 0;  ///< nanoseconds since the epoch
  };
  struct Channel {
    std::string topic, encoding;
    std::uint16_t schema = 0;
  };
  bool index_from_summary();
  void index_chunk(mcap::Fields& chunk_index, std::uint64_t data_end);
  void index_linearly();
  std::uint32_t scan_record(std::uint8_t opcode, std::uint64_t at, std::uint64_t length,
                            std::uint32_t crc);
  void add_records(mcap::Fields& records, std::int64_t chunk);
  void add_record(std::uint8_t opcode, mcap::Fields& content, std::int64_t chunk, std::uint64_t at);
  void make_topics();
  void read_bytes(std::uint64_t at, std::uint64_t n, std::vector<std::uint8_t>& out);
  void load_chunk(std::int64_t at, std::uint64_t limit);
  void read_place(const Place& place, std::size_t prefix, BagMessage& message);

  std::string path_;
  std::ifstream file_;
  std::uint64_t file_size_ = 0;
  std::string note_;
  std::map<std::uint16_t, std::string> schemas_;  ///< id -> name (the message type)
  std::map<std::uint16_t, Channel> channels_;
  std::vector<Place> messages_;  ///< in log time order, then file order: the id is the index
  std::vector<BagTopic> topics_;
  std::vector<std::int64_t> order_;  ///< the started topic's messages
  std::size_t cursor_ = 0;
  std::size_t prefix_ = 0;
  std::int64_t chunk_at_ = -1;  ///< the chunk whose records chunk_ holds (a prefix of them
  bool chunk_whole_ = false;    ///< unless chunk_whole_)
  std::vector<std::uint8_t> chunk_;
  std::unique_ptr<mcap::ChunkDecoder> decoder_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace lidar_slam
