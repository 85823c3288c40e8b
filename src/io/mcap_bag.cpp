#include "lidar_slam/io/mcap_bag.h"

#include <algorithm>
#include <cstring>
#include <tuple>

#include "lidar_slam/common/error.h"
#include "mcap_records.h"

namespace lidar_slam {
namespace {

using mcap::Fields;

/// Records the linear pass skips (attachments, say) are read through in pieces of this size
/// for the data section's CRC, so a large one is never held whole.
constexpr std::uint64_t kSkipPieceBytes = std::uint64_t{1} << 20;

std::string at_byte(std::uint64_t at) { return "byte " + std::to_string(at); }

}  // namespace

McapBag::McapBag(const std::string& path)
    : path_(path), file_(path, std::ios::binary), decoder_(std::make_unique<mcap::ChunkDecoder>()) {
  if (!file_) throw_input_error(path, -1, "cannot open for reading");
  file_.seekg(0, std::ios::end);
  file_size_ = static_cast<std::uint64_t>(file_.tellg());
  std::vector<std::uint8_t> head;
  if (file_size_ < mcap::kMagicBytes + mcap::kRecordHeadBytes) {
    throw_input_error_at_offset(path_, 0, "not an MCAP file (too short for its magic and Header)");
  }
  read_bytes(0, mcap::kMagicBytes + 1, head);
  if (std::memcmp(head.data(), mcap::kMagic, mcap::kMagicBytes) != 0) {
    throw_input_error_at_offset(path_, 0, "not an MCAP file (no magic \\x89MCAP0\\r\\n)");
  }
  if (head[mcap::kMagicBytes] != mcap::kHeader) {
    throw_input_error_at_offset(
        path_, mcap::kMagicBytes,
        "the first record is opcode " + std::to_string(head.back()) + ", not the Header (0x01)");
  }
  if (!index_from_summary()) index_linearly();
  std::stable_sort(messages_.begin(), messages_.end(), [](const Place& a, const Place& b) {
    const auto key = [](const Place& p) {
      return std::make_tuple(
          p.log_time, p.chunk >= 0 ? static_cast<std::uint64_t>(p.chunk) : p.offset, p.offset);
    };
    return key(a) < key(b);
  });
  make_topics();
}

McapBag::~McapBag() = default;

void McapBag::read_bytes(std::uint64_t at, std::uint64_t n, std::vector<std::uint8_t>& out) {
  if (at > file_size_ || n > file_size_ - at) {
    throw_input_error_at_offset(path_, static_cast<std::int64_t>(at),
                                std::to_string(n) + " bytes here run past the end of the file (" +
                                    std::to_string(file_size_) + " bytes)");
  }
  out.resize(n);
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(at));
  file_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(n));
  if (!file_) throw_input_error_at_offset(path_, static_cast<std::int64_t>(at), "read failed");
}

// The footer names the summary section; its Chunk Index records name every chunk and the
// Message Index records after it. False when the file has no usable index: no footer (a
// truncated file), no summary, or messages the index cannot reach.
bool McapBag::index_from_summary() {
  const std::uint64_t tail = mcap::kFooterBytes + mcap::kMagicBytes;
  if (file_size_ < mcap::kMagicBytes + mcap::kRecordHeadBytes + tail) return false;
  const std::uint64_t footer_at = file_size_ - tail;
  std::vector<std::uint8_t> end;
  read_bytes(footer_at, tail, end);
  if (std::memcmp(end.data() + mcap::kFooterBytes, mcap::kMagic, mcap::kMagicBytes) != 0 ||
      end[0] != mcap::kFooter) {
    return false;
  }
  Fields footer(end.data(), mcap::kFooterBytes, path_, footer_at);
  footer.get<std::uint8_t>();
  if (footer.get<std::uint64_t>() != 20) return false;
  const auto summary_at = footer.get<std::uint64_t>();
  const auto offsets_at = footer.get<std::uint64_t>();
  const auto summary_crc = footer.get<std::uint32_t>();
  if (summary_at == 0) return false;
  const std::uint64_t summary_end = offsets_at != 0 ? offsets_at : footer_at;
  if (summary_at < mcap::kMagicBytes || summary_end < summary_at || summary_end > footer_at) {
    footer.fail("the footer's summary section [" + std::to_string(summary_at) + ", " +
                std::to_string(summary_end) + ") is not inside the file");
  }
  std::vector<std::uint8_t> summary;
  read_bytes(summary_at, footer_at - summary_at, summary);
  // The CRC runs from the summary through the footer's summary_offset_start field.
  const std::uint32_t crc = mcap::crc32_of(mcap::crc32_of(0, summary.data(), summary.size()),
                                           end.data(), mcap::kRecordHeadBytes + 16);
  if (summary_crc != 0 && crc != summary_crc) {
    throw_input_error_at_offset(path_, static_cast<std::int64_t>(summary_at),
                                "the summary section's CRC-32 does not match the footer's");
  }
  Fields records(summary.data(), summary_end - summary_at, path_, summary_at);
  std::uint64_t stated_messages = 0, chunks = 0;
  bool unindexed = false;
  while (records.left() > 0) {
    const auto op = records.get<std::uint8_t>();
    Fields content = records.sub(records.get<std::uint64_t>());
    if (op == mcap::kSchema || op == mcap::kChannel) {
      add_record(op, content, -1, 0);
    } else if (op == mcap::kStatistics) {
      stated_messages = content.get<std::uint64_t>();
    } else if (op == mcap::kChunkIndex) {
      const std::size_t before = messages_.size();
      index_chunk(content, summary_at);
      unindexed = unindexed || messages_.size() == before;
      ++chunks;
    }
  }
  // Messages outside chunks, or chunks without message indexes: only a full pass finds them.
  if (chunks == 0 || messages_.size() < stated_messages || (unindexed && stated_messages == 0)) {
    messages_.clear();
    schemas_.clear();
    channels_.clear();
    return false;
  }
  return true;
}

// One Chunk Index record: the chunk must lie in the data section (before `data_end`), and
// each Message Index record it names lies in the block after the chunk.
void McapBag::index_chunk(Fields& f, std::uint64_t data_end) {
  f.get<std::uint64_t>();  // message_start_time
  f.get<std::uint64_t>();  // message_end_time
  const auto chunk_at = f.get<std::uint64_t>();
  const auto chunk_length = f.get<std::uint64_t>();
  std::map<std::uint16_t, std::uint64_t> index_at;
  Fields map = f.sub(f.get<std::uint32_t>());
  while (map.left() > 0) {
    const auto channel = map.get<std::uint16_t>();
    index_at[channel] = map.get<std::uint64_t>();
  }
  const auto index_length = f.get<std::uint64_t>();
  const std::uint64_t block_at = chunk_at + chunk_length;
  if (chunk_at < mcap::kMagicBytes || chunk_length < mcap::kRecordHeadBytes ||
      chunk_length > data_end || chunk_at > data_end - chunk_length ||
      index_length > data_end - block_at) {
    f.fail("chunk index names bytes [" + std::to_string(chunk_at) + ", " +
           std::to_string(block_at) + ") + " + std::to_string(index_length) +
           " of message index, not inside the data section");
  }
  if (index_at.empty()) return;
  std::vector<std::uint8_t> block;
  read_bytes(block_at, index_length, block);
  for (const auto& [channel, at] : index_at) {
    if (at < block_at || at - block_at >= index_length) {
      f.fail("message index of channel " + std::to_string(channel) + " at " + at_byte(at) +
             ", outside the block after its chunk");
    }
    Fields records(block.data() + (at - block_at), index_length - (at - block_at), path_, at);
    if (records.get<std::uint8_t>() != mcap::kMessageIndex) records.fail("not a Message Index");
    Fields content = records.sub(records.get<std::uint64_t>());
    std::uint16_t stated = 0;
    const std::vector<mcap::IndexEntry> entries = mcap::read_message_index(content, stated);
    if (stated != channel || channels_.count(channel) == 0) {
      content.fail("message index of channel " + std::to_string(stated) +
                   " where the chunk index says " + std::to_string(channel) +
                   (channels_.count(channel) == 0 ? ", which the summary does not define" : ""));
    }
    for (const mcap::IndexEntry& e : entries) {
      messages_.push_back({channel, static_cast<std::int64_t>(chunk_at), e.offset, e.log_time});
    }
  }
}

// Schema, Channel and Message records; any other is passed over (the spec lets chunks and
// later versions add records).
void McapBag::add_record(std::uint8_t op, Fields& content, std::int64_t chunk, std::uint64_t at) {
  if (op == mcap::kSchema) {
    const auto id = content.get<std::uint16_t>();
    if (id != 0) schemas_.emplace(id, content.str());  // id 0 is invalid: ignored
  } else if (op == mcap::kChannel) {
    const auto id = content.get<std::uint16_t>();
    Channel c;
    c.schema = content.get<std::uint16_t>();
    c.topic = content.str();
    c.encoding = content.str();
    channels_.emplace(id, c);
  } else if (op == mcap::kMessage) {
    Place m;
    m.channel = content.get<std::uint16_t>();
    content.get<std::uint32_t>();  // sequence
    m.log_time = content.get<std::uint64_t>();
    content.get<std::uint64_t>();  // publish_time
    if (channels_.count(m.channel) == 0) {
      content.fail("message on channel " + std::to_string(m.channel) +
                   ", which no Channel record before it defines");
    }
    m.chunk = chunk;
    m.offset = at;
    messages_.push_back(m);
  }
}

// The records of a chunk (or of a span of the data section) one after another.
void McapBag::add_records(Fields& records, std::int64_t chunk) {
  while (records.left() > 0) {
    const std::uint64_t at = records.offset();
    const auto op = records.get<std::uint8_t>();
    Fields content = records.sub(records.get<std::uint64_t>());
    add_record(op, content, chunk, at);
  }
}

// The data section from the Header to Data End, every record read and its CRC kept. A record
// that runs past the end of the file ends the pass: the messages before it are kept.
void McapBag::index_linearly() {
  std::vector<std::uint8_t> bytes;
  read_bytes(0, mcap::kMagicBytes, bytes);
  std::uint32_t crc = mcap::crc32_of(0, bytes.data(), bytes.size());
  std::uint64_t at = mcap::kMagicBytes;
  for (;;) {
    const std::uint64_t left = file_size_ - at;
    std::uint64_t length = 0;
    std::uint8_t head[mcap::kRecordHeadBytes] = {0};
    if (left >= sizeof head) {
      read_bytes(at, sizeof head, bytes);
      std::memcpy(head, bytes.data(), sizeof head);
      std::memcpy(&length, head + 1, sizeof length);
    }
    if (left < sizeof head || length > left - sizeof head) {
      note_ = "the file is truncated: it ends inside the record at " + at_byte(at) +
              " (no Data End record); the " + std::to_string(messages_.size()) +
              " complete messages before it are read";
      return;
    }
    if (head[0] == mcap::kDataEnd || head[0] == mcap::kFooter) {
      read_bytes(at + sizeof head, std::min<std::uint64_t>(length, 4), bytes);
      std::uint32_t stated = 0;
      if (head[0] == mcap::kDataEnd && bytes.size() == 4) std::memcpy(&stated, bytes.data(), 4);
      if (stated != 0 && stated != crc) {
        throw_input_error_at_offset(
            path_, static_cast<std::int64_t>(at),
            "the data section's CRC-32 does not match its Data End record's");
      }
      return;
    }
    crc = scan_record(head[0], at, length, mcap::crc32_of(crc, head, sizeof head));
    at += sizeof head + length;
  }
}

// One record of the linear pass, its messages indexed; returns `crc` continued over its
// content. A record of no interest is read through in pieces.
std::uint32_t McapBag::scan_record(std::uint8_t op, std::uint64_t at, std::uint64_t length,
                                   std::uint32_t crc) {
  const std::uint64_t content_at = at + mcap::kRecordHeadBytes;
  if (op != mcap::kChunk && op != mcap::kSchema && op != mcap::kChannel && op != mcap::kMessage) {
    for (std::uint64_t done = 0; done < length;) {
      const std::uint64_t n = std::min(kSkipPieceBytes, length - done);
      read_bytes(content_at + done, n, buffer_);
      crc = mcap::crc32_of(crc, buffer_.data(), n);
      done += n;
    }
    return crc;
  }
  std::vector<std::uint8_t> content;
  read_bytes(content_at, length, content);
  crc = mcap::crc32_of(crc, content.data(), length);
  Fields f(content.data(), length, path_, content_at);
  if (op != mcap::kChunk) {
    add_record(op, f, -1, at);
    return crc;
  }
  const mcap::ChunkHead head = mcap::read_chunk_head(f, length);
  Fields stored(content.data() + head.records_at, head.records_size, path_,
                content_at + head.records_at);
  decoder_->records(head, content.data() + head.records_at, head.uncompressed_size, stored,
                    buffer_);
  Fields records(buffer_.data(), buffer_.size(), path_, 0, static_cast<std::int64_t>(at));
  add_records(records, static_cast<std::int64_t>(at));
  return crc;
}

void McapBag::make_topics() {
  for (const auto& [id, c] : channels_) {
    const auto schema = schemas_.find(c.schema);
    BagTopic t{c.topic, schema != schemas_.end() ? schema->second : "", c.encoding, id, 0};
    topics_.push_back(t);
  }
  for (const Place& m : messages_) {
    for (BagTopic& t : topics_) {
      if (t.id != m.channel) continue;
      const auto stamp = static_cast<std::int64_t>(m.log_time);
      if (t.messages == 0) t.first_ns = stamp;
      t.last_ns = stamp;
      ++t.messages;
    }
  }
}

// Keeps the chunk at file offset `at` decompressed to at least `limit` bytes of its records.
void McapBag::load_chunk(std::int64_t at, std::uint64_t limit) {
  if (chunk_at_ == at && (chunk_whole_ || chunk_.size() >= limit)) return;
  const auto offset = static_cast<std::uint64_t>(at);
  std::vector<std::uint8_t> head;
  read_bytes(offset, mcap::kRecordHeadBytes, head);
  std::uint64_t length = 0;
  std::memcpy(&length, head.data() + 1, 8);
  if (head[0] != mcap::kChunk) {
    throw_input_error_at_offset(
        path_, at,
        "the index names a chunk here, but the record is opcode " + std::to_string(head[0]));
  }
  chunk_at_ = -1;  // until the new one is loaded
  // The head first (its compression name sets where the records start), then the records:
  // plain ones straight into chunk_, only as far as `limit`.
  const std::uint64_t content_at = offset + mcap::kRecordHeadBytes;
  read_bytes(content_at, std::min<std::uint64_t>(length, 32), buffer_);
  std::uint32_t name = 0;
  if (buffer_.size() >= 32) std::memcpy(&name, buffer_.data() + 28, 4);
  read_bytes(content_at, std::min<std::uint64_t>(length, 40 + std::uint64_t{name}), buffer_);
  Fields f(buffer_.data(), buffer_.size(), path_, content_at);
  const mcap::ChunkHead h = mcap::read_chunk_head(f, length);
  const std::uint64_t records_at = content_at + h.records_at;
  const Fields stored(nullptr, h.records_size, path_, records_at);
  if (h.compression.empty()) {
    read_bytes(records_at, std::min(limit, h.records_size), chunk_);
    mcap::check_records(h, limit, chunk_, stored);
  } else {
    read_bytes(records_at, h.records_size, buffer_);
    decoder_->records(h, buffer_.data(), limit, stored, chunk_);
  }
  chunk_whole_ = chunk_.size() == h.uncompressed_size;
  chunk_at_ = at;
}

// The Message record at `p`: all of its data, or with `prefix` > 0 that many bytes at most.
void McapBag::read_place(const Place& p, std::size_t prefix, BagMessage& m) {
  const std::uint64_t wanted =
      prefix > 0 ? mcap::kRecordHeadBytes + mcap::kMessageHeaderBytes + prefix : ~std::uint64_t{0};
  if (p.chunk >= 0) {
    load_chunk(p.chunk, p.offset > ~std::uint64_t{0} - wanted ? wanted : p.offset + wanted);
  } else {
    read_bytes(p.offset, std::min(wanted, file_size_ - std::min(p.offset, file_size_)), buffer_);
  }
  const std::vector<std::uint8_t>& bytes = p.chunk >= 0 ? chunk_ : buffer_;
  Fields all(bytes.data(), bytes.size(), path_, p.chunk >= 0 ? 0 : p.offset, p.chunk);
  if (p.chunk >= 0) all.take(p.offset);
  const auto op = all.get<std::uint8_t>();
  const auto length = all.get<std::uint64_t>();
  if (op != mcap::kMessage || length < mcap::kMessageHeaderBytes) {
    all.fail("the index names a message here, but the record is opcode " + std::to_string(op) +
             " of " + std::to_string(length) + " bytes");
  }
  Fields content = all.sub(prefix > 0 ? std::min(length, all.left()) : length);
  const auto channel = content.get<std::uint16_t>();
  content.get<std::uint32_t>();  // sequence
  const auto log_time = content.get<std::uint64_t>();
  content.get<std::uint64_t>();  // publish_time
  if (channel != p.channel || log_time != p.log_time) {
    content.fail("message of channel " + std::to_string(channel) + " at " +
                 std::to_string(log_time) + " ns where the index says channel " +
                 std::to_string(p.channel) + " at " + std::to_string(p.log_time) + " ns");
  }
  const std::uint64_t n =
      prefix > 0 ? std::min<std::uint64_t>(prefix, content.left()) : content.left();
  const std::uint8_t* data = content.take(n);
  m.data.assign(data, data + n);
  m.stamp_ns = static_cast<std::int64_t>(p.log_time);
}

void McapBag::start(const BagTopic& topic, std::size_t prefix_bytes) {
  order_.clear();
  for (std::size_t i = 0; i < messages_.size(); ++i) {
    if (messages_[i].channel == topic.id) order_.push_back(static_cast<std::int64_t>(i));
  }
  cursor_ = 0;
  prefix_ = prefix_bytes;
}

bool McapBag::next(BagMessage& m) {
  if (cursor_ >= order_.size()) return false;
  m.id = order_[cursor_++];
  read_place(messages_[static_cast<std::size_t>(m.id)], prefix_, m);
  return true;
}

void McapBag::read_message(std::int64_t id, BagMessage& m) {
  if (id < 0 || static_cast<std::uint64_t>(id) >= messages_.size()) {
    throw_input_error(path_, -1, "message " + std::to_string(id) + " is not in the file");
  }
  m.id = id;
  read_place(messages_[static_cast<std::size_t>(id)], 0, m);
}

}  // namespace lidar_slam
