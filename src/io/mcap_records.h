#pragma once
// The pieces of the MCAP format (mcap.dev/spec) that McapBag assembles: bounds-checked
// little-endian fields of one record, the records of a chunk decompressed (none, zstd, lz4)
// and CRC-checked, and the message index of a chunk.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

struct ZSTD_DCtx_s;
struct LZ4F_dctx_s;

namespace lidar_slam::mcap {

inline constexpr char kMagic[] = "\x89MCAP0\r\n";
inline constexpr std::uint64_t kMagicBytes = 8;
inline constexpr std::uint64_t kRecordHeadBytes = 9;  // opcode, uint64 content length
inline constexpr std::uint64_t kFooterBytes = kRecordHeadBytes + 20;

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kDataEnd = 0x0F,
};

/// Channel id, sequence, log time and publish time before a message's data.
inline constexpr std::uint64_t kMessageHeaderBytes = 2 + 4 + 8 + 8;

/// Little-endian fields of a span of bytes. Errors name the file and a byte offset: `origin`
/// is where data[0] is in the file, or, for bytes decompressed from the chunk record at file
/// offset `chunk` (>= 0), where it is in that chunk's records.
class Fields {
 public:
  Fields(const std::uint8_t* data, std::uint64_t size, const std::string& path,
         std::uint64_t origin, std::int64_t chunk = -1)
      : data_(data), size_(size), path_(path), origin_(origin), chunk_(chunk) {}

  template <class T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));  // the hosts built for are little-endian
    return v;
  }
  /// A uint32-length-prefixed string.
  std::string str();
  const std::uint8_t* take(std::uint64_t n);
  std::uint64_t at() const { return at_; }
  /// Where the next byte is: in the file, or in the chunk's records.
  std::uint64_t offset() const { return origin_ + at_; }
  std::uint64_t left() const { return size_ - at_; }
  /// The Fields of the next `n` bytes, as a span of their own.
  Fields sub(std::uint64_t n);
  [[noreturn]] void fail(const std::string& message) const;

 private:
  const std::uint8_t* data_;
  std::uint64_t size_;
  std::uint64_t at_ = 0;
  const std::string& path_;
  std::uint64_t origin_;
  std::int64_t chunk_;
};

/// The fixed fields of a Chunk record, and where its `records` bytes are.
struct ChunkHead {
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;  ///< 0: not stated
  std::string compression;             ///< "", "zstd" or "lz4"
  std::uint64_t records_at = 0;        ///< offset of the records in the chunk record's content
  std::uint64_t records_size = 0;      ///< stored (compressed) bytes
};

/// Reads a Chunk record's content up to its records (`f` may hold no more than that; the
/// content is `content_length` bytes); an input Error on an unknown compression or sizes that
/// cannot be.
ChunkHead read_chunk_head(Fields& f, std::uint64_t content_length);

/// The decompressors of chunks, kept from chunk to chunk (a zstd context holds a window).
class ChunkDecoder {
 public:
  ChunkDecoder();
  ~ChunkDecoder();
  ChunkDecoder(const ChunkDecoder&) = delete;
  ChunkDecoder& operator=(const ChunkDecoder&) = delete;

  /// The first `limit` bytes of the chunk's records (all of them when `limit` covers them),
  /// decompressed from `stored` (its records_size bytes); `f` names those bytes in errors.
  void records(const ChunkHead& head, const std::uint8_t* stored, std::uint64_t limit,
               const Fields& f, std::vector<std::uint8_t>& out);

 private:
  ZSTD_DCtx_s* zstd_;
  LZ4F_dctx_s* lz4_;
};

/// Checks that `out`, the first records of a chunk, is as long as asked (`limit`, or the
/// whole) and, when it is the whole, that its CRC-32 is the stated one.
void check_records(const ChunkHead& head, std::uint64_t limit, const std::vector<std::uint8_t>& out,
                   const Fields& f);

/// CRC-32 (zlib's, as MCAP uses) of `size` bytes, continuing `crc`.
std::uint32_t crc32_of(std::uint32_t crc, const std::uint8_t* data, std::uint64_t size);

/// One message of a Message Index record: its log time and the offset of its Message record
/// in the chunk's uncompressed records.
struct IndexEntry {
  std::uint64_t log_time = 0;
  std::uint64_t offset = 0;
};

/// The entries of one Message Index record's content; `channel` gets its channel id.
std::vector<IndexEntry> read_message_index(Fields& content, std::uint16_t& channel);

}  // namespace lidar_slam::mcap
