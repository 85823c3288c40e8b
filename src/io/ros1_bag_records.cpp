#include "lidar_slam/io/ros1_bag_records.h"

#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include <bzlib.h>
#include <roslz4/lz4s.h>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicBytes = sizeof(kMagic) - 1;
// Record ops of format 2.0.
constexpr std::uint8_t kMessageData = 2, kBagHeader = 3, kIndexData = 4, kChunk = 5, kChunkInfo = 6,
                       kConnection = 7;
// rosbag writes chunks of about 768 KB; a chunk that claims more than this is not a bag's.
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 28;

using Fields = std::map<std::string, std::string>;

std::uint32_t le32(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
         std::uint32_t{p[3]} << 24;
}

// A view of the bytes of one record or of a whole uncompressed chunk, with file offsets.
struct Bytes {
  const std::uint8_t* data;
  std::uint64_t size;
  std::uint64_t base;  // file offset of data[0]
};

[[noreturn]] void fail(const std::string& path, std::uint64_t offset, const std::string& what) {
  throw_input_error_at_offset(path, static_cast<std::int64_t>(offset), what);
}

// The fields of a record header: each a uint32 length, then name=value.
Fields parse_header(const std::string& path, const Bytes& b) {
  Fields fields;
  std::uint64_t at = 0;
  while (at < b.size) {
    if (b.size - at < 4) fail(path, b.base + at, "record header ends inside a field length");
    const std::uint32_t n = le32(b.data + at);
    if (n > b.size - at - 4) {
      fail(path, b.base + at,
           "record header field of " + std::to_string(n) + " bytes runs past the header's end");
    }
    const char* text = reinterpret_cast<const char*>(b.data + at + 4);
    const void* eq = std::memchr(text, '=', n);
    if (eq == nullptr) fail(path, b.base + at, "record header field without '='");
    const std::size_t name_len = static_cast<std::size_t>(static_cast<const char*>(eq) - text);
    fields[std::string(text, name_len)] = std::string(text + name_len + 1, n - name_len - 1);
    at += 4 + std::uint64_t{n};
  }
  return fields;
}

const std::string& field(const std::string& path, std::uint64_t offset, const Fields& f,
                         const std::string& name, std::size_t bytes) {
  const auto it = f.find(name);
  if (it == f.end()) fail(path, offset, "record without its " + name + " field");
  if (bytes > 0 && it->second.size() != bytes) {
    fail(path, offset,
         "field " + name + " of " + std::to_string(it->second.size()) + " bytes, not " +
             std::to_string(bytes));
  }
  return it->second;
}

std::uint64_t number(const std::string& path, std::uint64_t offset, const Fields& f,
                     const std::string& name, std::size_t bytes) {
  const std::string& v = field(path, offset, f, name, bytes);
  std::uint64_t n = 0;
  for (std::size_t i = bytes; i-- > 0;) n = n << 8 | static_cast<std::uint8_t>(v[i]);
  return n;
}

struct Record {
  std::uint64_t offset = 0;  // of header_len
  std::uint8_t op = 0;
  Fields fields;
  Bytes data{nullptr, 0, 0};
  std::uint64_t end = 0;  // offset just past the record
};

// The record at b.base + at, with its data in `storage` when `load` (else data.data null).
Record read_record(const std::string& path, std::ifstream& in, std::uint64_t at,
                   std::uint64_t file_size, std::vector<std::uint8_t>& storage, bool load) {
  Record r;
  r.offset = at;
  std::uint8_t len[4];
  auto read_at = [&](std::uint64_t pos, std::uint8_t* into, std::uint64_t n) {
    in.clear();
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(reinterpret_cast<char*>(into), static_cast<std::streamsize>(n));
    if (!in) fail(path, pos, "read error");
  };
  if (file_size - at < 4) fail(path, at, "file ends inside a record's header length (truncated)");
  read_at(at, len, 4);
  const std::uint32_t header_len = le32(len);
  if (header_len > file_size - at - 4) {
    fail(path, at,
         "record header of " + std::to_string(header_len) +
             " bytes runs past the end of the file (truncated)");
  }
  std::vector<std::uint8_t> header(header_len);
  if (header_len > 0) read_at(at + 4, header.data(), header_len);
  r.fields = parse_header(path, {header.data(), header_len, at + 4});
  r.op = static_cast<std::uint8_t>(field(path, at, r.fields, "op", 1)[0]);
  const std::uint64_t data_at = at + 4 + header_len;
  if (file_size - data_at < 4) fail(path, data_at, "file ends inside a record's data length");
  read_at(data_at, len, 4);
  const std::uint32_t data_len = le32(len);
  if (data_len > file_size - data_at - 4) {
    fail(path, at,
         "record data of " + std::to_string(data_len) +
             " bytes runs past the end of the file (truncated)");
  }
  r.data = {nullptr, data_len, data_at + 4};
  if (load) {
    storage.resize(data_len);
    if (data_len > 0) read_at(data_at + 4, storage.data(), data_len);
    r.data.data = storage.data();
  }
  r.end = data_at + 4 + data_len;
  return r;
}

// What a chunk holds, for the index records that point into it.
struct ChunkContents {
  std::uint64_t size = 0;            // uncompressed bytes
  std::set<std::uint64_t> messages;  // offsets of its message data records
};

// Ids the records name, checked against the index section's connections at the end.
using ConnIds = std::set<std::uint32_t>;

// The records inside a chunk's uncompressed bytes (`base` is the chunk record's file offset:
// errors name the chunk and the offset inside it): message data (op 2) and connections (7).
void check_chunk_records(const std::string& path, const Bytes& b, ChunkContents& contents,
                         ConnIds& named) {
  auto bad = [&](std::uint64_t at, const std::string& what) {
    fail(path, b.base, "chunk, at byte " + std::to_string(at) + " of its data: " + what);
  };
  std::uint64_t at = 0;
  while (at < b.size) {
    const std::uint64_t left = b.size - at;
    if (left < 4) bad(at, "ends inside a record's header length");
    const std::uint32_t header_len = le32(b.data + at);
    if (header_len > left - 4) bad(at, "record header runs past its chunk");
    const Fields f = parse_header(path, {b.data + at + 4, header_len, b.base});
    const std::uint8_t op = static_cast<std::uint8_t>(field(path, b.base, f, "op", 1)[0]);
    if (op != kMessageData && op != kConnection) bad(at, "record op " + std::to_string(op));
    named.insert(static_cast<std::uint32_t>(number(path, b.base, f, "conn", 4)));
    if (op == kMessageData) contents.messages.insert(at);
    const std::uint64_t data_at = at + 4 + header_len;
    if (b.size - data_at < 4) bad(at, "ends inside a data length");
    const std::uint32_t data_len = le32(b.data + data_at);
    if (data_len > b.size - data_at - 4) bad(at, "record data runs past its chunk");
    at = data_at + 4 + data_len;
  }
}

// The bytes of a record's data (for records whose data is small: index and connections).
std::vector<std::uint8_t> data_of(const std::string& path, std::ifstream& in, const Record& r) {
  std::vector<std::uint8_t> bytes(r.data.size);
  in.clear();
  in.seekg(static_cast<std::streamoff>(r.data.base));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!in) fail(path, r.data.base, "read error");
  return bytes;
}

// A compressed chunk's bytes, decompressed with the decoders rosbag_storage itself uses
// (roslz4, libbz2): the library trusts the index's offsets into a chunk, so every record in
// it is checked here first. It costs one more decompression at open (see docs).
std::vector<std::uint8_t> decompress(const std::string& path, const Record& r, bool lz4,
                                     std::vector<std::uint8_t>& compressed, std::uint64_t size) {
  std::vector<std::uint8_t> out(size);
  unsigned int out_size = static_cast<unsigned int>(size);
  char* from = reinterpret_cast<char*>(compressed.data());
  const auto from_size = static_cast<unsigned int>(compressed.size());
  char* into = reinterpret_cast<char*>(out.data());
  const int rc = lz4 ? roslz4_buffToBuffDecompress(from, from_size, into, &out_size)
                     : BZ2_bzBuffToBuffDecompress(into, &out_size, from, from_size, 0, 0);
  const bool ok = lz4 ? rc >= 0 : rc == BZ_OK;
  if (!ok || out_size != size) {
    fail(path, r.offset,
         std::string(lz4 ? "lz4" : "bz2") + " chunk does not decompress to its " + "size " +
             std::to_string(size) + " (code " + std::to_string(rc) + ")");
  }
  return out;
}

ChunkContents check_chunk(const std::string& path, std::ifstream& in, const Record& r,
                          std::uint64_t file_size, Ros1BagLayout& layout, ConnIds& named) {
  const std::string& compression = field(path, r.offset, r.fields, "compression", 0);
  if (compression != "none" && compression != "bz2" && compression != "lz4") {
    fail(path, r.offset, "chunk compression '" + compression + "' (format 2.0 has none, bz2, lz4)");
  }
  if (layout.compression.find(compression) == std::string::npos) {
    layout.compression += (layout.compression.empty() ? "" : ", ") + compression;
  }
  ChunkContents contents;
  contents.size = number(path, r.offset, r.fields, "size", 4);
  if (contents.size > kMaxChunkBytes) {
    fail(path, r.offset, "chunk of " + std::to_string(contents.size) + " bytes uncompressed");
  }
  if (compression == "none" && contents.size != r.data.size) {
    fail(path, r.offset,
         "uncompressed chunk of size " + std::to_string(contents.size) + " holds " +
             std::to_string(r.data.size) + " bytes");
  }
  std::vector<std::uint8_t> bytes;
  const Record loaded = read_record(path, in, r.offset, file_size, bytes, true);
  if (compression != "none")
    bytes = decompress(path, r, compression == "lz4", bytes, contents.size);
  check_chunk_records(path, {bytes.data(), contents.size, loaded.offset}, contents, named);
  return contents;
}

// Index data (op 4) after a chunk: count entries of (time, offset) into that chunk.
void check_index_data(const std::string& path, const Record& r, std::ifstream& in,
                      const ChunkContents* chunk, ConnIds& named) {
  if (chunk == nullptr) fail(path, r.offset, "index data record before any chunk");
  named.insert(static_cast<std::uint32_t>(number(path, r.offset, r.fields, "conn", 4)));
  const std::vector<std::uint8_t> entries = data_of(path, in, r);
  for (std::size_t e = 0; e + 12 <= entries.size(); e += 12) {
    const std::uint32_t offset = le32(entries.data() + e + 8);
    if (chunk->messages.count(offset) == 0) {
      fail(path, r.offset,
           "index entry " + std::to_string(e / 12) + " points at byte " + std::to_string(offset) +
               " of its chunk, where no message starts");
    }
  }
}

// Index data (op 4) holds count entries of 12 bytes; chunk info (op 6) count of 8.
void check_counted(const std::string& path, const Record& r, const char* counted,
                   std::uint64_t entry_bytes) {
  if (number(path, r.offset, r.fields, "ver", 4) != 1) fail(path, r.offset, "record version not 1");
  const std::uint64_t count = number(path, r.offset, r.fields, "count", 4);
  if (count * entry_bytes != r.data.size) {
    fail(path, r.offset,
         std::string(counted) + " record of " + std::to_string(count) + " entries in " +
             std::to_string(r.data.size) + " data bytes");
  }
}

std::uint64_t file_size_of(const std::string& path, std::ifstream& in) {
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw_input_error(path, -1, "cannot read the file");
  return static_cast<std::uint64_t>(size);
}

// The bag header record, first after the magic; index_pos must name a later record.
std::uint64_t read_bag_header(const std::string& path, std::ifstream& in, std::uint64_t size,
                              Record& r) {
  std::vector<std::uint8_t> unused;
  r = read_record(path, in, kMagicBytes, size, unused, false);
  if (r.op != kBagHeader) fail(path, r.offset, "first record is not the bag header (op 3)");
  const std::uint64_t index_pos = number(path, r.offset, r.fields, "index_pos", 8);
  if (r.fields.count("encryptor") == 1) {
    fail(path, r.offset, "encrypted bag (" + r.fields.at("encryptor") + "): not read");
  }
  if (index_pos == 0) {
    fail(path, r.offset,
         "bag header has index_pos 0: the recording was not closed (run rosbag reindex)");
  }
  if (index_pos < r.end || index_pos >= size) {
    fail(path, r.offset,
         "bag header's index_pos " + std::to_string(index_pos) + " is outside the records (" +
             std::to_string(r.end) + " to " + std::to_string(size) + "): truncated?");
  }
  return index_pos;
}

// The walk over the top-level records: chunks with their index data, then the index section
// (connections and chunk infos) from index_pos on.
struct Walk {
  const std::string& path;
  std::ifstream& in;
  std::uint64_t size;
  Ros1BagLayout layout;
  std::set<std::uint64_t> chunk_offsets;
  std::optional<ChunkContents> last_chunk;
  ConnIds named, defined;

  void record(const Record& rec) {
    const bool in_index = rec.offset >= layout.index_pos;
    if (rec.op == kChunk && !in_index) {
      last_chunk = check_chunk(path, in, rec, size, layout, named);
      chunk_offsets.insert(rec.offset);
      ++layout.chunks;
    } else if (rec.op == kIndexData && !in_index) {
      check_counted(path, rec, "index data", 12);
      check_index_data(path, rec, in, last_chunk ? &*last_chunk : nullptr, named);
    } else if (rec.op == kConnection && in_index) {
      connection(rec);
    } else if (rec.op == kChunkInfo && in_index) {
      chunk_info(rec);
    } else {
      fail(path, rec.offset,
           "record op " + std::to_string(rec.op) +
               (in_index ? " in the index section" : " among the chunks"));
    }
  }

  // A connection's data is a header of its own: topic, type, md5sum, message_definition.
  void connection(const Record& rec) {
    defined.insert(static_cast<std::uint32_t>(number(path, rec.offset, rec.fields, "conn", 4)));
    field(path, rec.offset, rec.fields, "topic", 0);
    const std::vector<std::uint8_t> data = data_of(path, in, rec);
    const Fields f = parse_header(path, {data.data(), data.size(), rec.data.base});
    field(path, rec.offset, f, "type", 0);
    field(path, rec.offset, f, "md5sum", 0);
    ++layout.connections;
  }

  // Chunk info: the chunk it describes, and count entries of (conn, messages).
  void chunk_info(const Record& rec) {
    check_counted(path, rec, "chunk info", 8);
    if (chunk_offsets.count(number(path, rec.offset, rec.fields, "chunk_pos", 8)) == 0) {
      fail(path, rec.offset, "chunk info names no chunk record");
    }
    const std::vector<std::uint8_t> data = data_of(path, in, rec);
    for (std::size_t e = 0; e + 8 <= data.size(); e += 8) named.insert(le32(data.data() + e));
  }

  void check_totals(const Record& header) const {
    const std::uint64_t chunks = number(path, header.offset, header.fields, "chunk_count", 4);
    const std::uint64_t conns = number(path, header.offset, header.fields, "conn_count", 4);
    if (chunks != layout.chunks || conns != layout.connections) {
      fail(path, header.offset,
           "bag header counts " + std::to_string(chunks) + " chunks and " + std::to_string(conns) +
               " connections; the file holds " + std::to_string(layout.chunks) + " and " +
               std::to_string(layout.connections));
    }
    for (const std::uint32_t id : named) {
      if (defined.count(id) == 0) {
        fail(path, layout.index_pos,
             "records name connection " + std::to_string(id) + ", which the index lacks");
      }
    }
  }
};

}  // namespace

Ros1BagLayout check_ros1_bag_records(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open the file");
  Walk walk{path, in, file_size_of(path, in), {}, {}, {}, {}, {}};
  char magic[kMagicBytes] = {};
  in.seekg(0);
  in.read(magic, kMagicBytes);
  if (!in || std::memcmp(magic, kMagic, kMagicBytes) != 0) {
    fail(path, 0, "not a ROS 1 bag of format 2.0 (no '#ROSBAG V2.0' line)");
  }
  Record header;
  walk.layout.index_pos = read_bag_header(path, in, walk.size, header);
  std::vector<std::uint8_t> unused;
  bool index_seen = false;
  for (std::uint64_t at = header.end; at < walk.size;) {
    index_seen = index_seen || at == walk.layout.index_pos;
    if (at > walk.layout.index_pos && !index_seen) {
      fail(path, walk.layout.index_pos, "bag header's index_pos is not at a record");
    }
    const Record rec = read_record(path, in, at, walk.size, unused, false);
    walk.record(rec);
    at = rec.end;
  }
  if (!index_seen) fail(path, walk.layout.index_pos, "bag header's index_pos is not at a record");
  walk.check_totals(header);
  return walk.layout;
}

}  // namespace lidar_slam
