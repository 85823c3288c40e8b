#include "mcap_records.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>

#include "lidar_slam/common/error.h"

namespace lidar_slam::mcap {
namespace {

/// A stated chunk size beyond this is a corrupt field (rosbag2 writes chunks of ~768 KiB; a
/// chunk grows past that only by one large message).
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{1} << 31;
/// Output is grown as the decompressor fills it, from this size, so a size field the data
/// does not confirm never sizes an allocation.
constexpr std::uint64_t kFirstOutputBytes = std::uint64_t{1} << 20;

// One call of a streaming decompressor: fills out[*produced..capacity) from src[*consumed..),
// true once its frame is complete.
using Step = bool (*)(void* ctx, const std::uint8_t* src, std::size_t n, std::size_t& consumed,
                      std::uint8_t* out, std::size_t capacity, std::size_t& produced,
                      std::string& error);

bool zstd_step(void* ctx, const std::uint8_t* src, std::size_t n, std::size_t& consumed,
               std::uint8_t* out, std::size_t capacity, std::size_t& produced, std::string& error) {
  ZSTD_inBuffer in{src, n, consumed};
  ZSTD_outBuffer o{out, capacity, produced};
  const std::size_t rc = ZSTD_decompressStream(static_cast<ZSTD_DCtx*>(ctx), &o, &in);
  consumed = in.pos;
  produced = o.pos;
  if (ZSTD_isError(rc)) error = std::string("zstd: ") + ZSTD_getErrorName(rc);
  return rc == 0;
}

bool lz4_step(void* ctx, const std::uint8_t* src, std::size_t n, std::size_t& consumed,
              std::uint8_t* out, std::size_t capacity, std::size_t& produced, std::string& error) {
  std::size_t in_n = n - consumed, out_n = capacity - produced;
  const std::size_t rc = LZ4F_decompress(static_cast<LZ4F_dctx*>(ctx), out + produced, &out_n,
                                         src + consumed, &in_n, nullptr);
  consumed += in_n;
  produced += out_n;
  if (LZ4F_isError(rc)) error = std::string("lz4: ") + LZ4F_getErrorName(rc);
  return rc == 0;
}

// Runs `step` until `target` bytes are out, the frame ends, the input ends or it fails.
void run_decompressor(Step step, void* ctx, const std::uint8_t* src, std::uint64_t n,
                      std::uint64_t target, const Fields& f, std::vector<std::uint8_t>& out) {
  out.resize(std::min(target, kFirstOutputBytes));
  std::size_t consumed = 0, produced = 0;
  std::string error;
  for (;;) {
    const std::size_t before_in = consumed, before_out = produced;
    const bool done = step(ctx, src, n, consumed, out.data(), out.size(), produced, error);
    if (!error.empty()) f.fail(error);
    if (done || produced == target) break;
    if (produced == out.size()) out.resize(std::min<std::uint64_t>(target, 2 * out.size()));
    if (consumed == before_in && produced == before_out) break;  // the input ran out
  }
  out.resize(produced);
}

}  // namespace

std::string Fields::str() {
  const auto n = get<std::uint32_t>();
  const std::uint8_t* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

const std::uint8_t* Fields::take(std::uint64_t n) {
  if (n > size_ - at_) {
    fail("a field of " + std::to_string(n) + " bytes runs past its record (" +
         std::to_string(size_ - at_) + " bytes left)");
  }
  const std::uint8_t* p = data_ + at_;
  at_ += n;
  return p;
}

Fields Fields::sub(std::uint64_t n) {
  const std::uint64_t start = at_;
  const std::uint8_t* p = take(n);
  return Fields(p, n, path_, origin_ + start, chunk_);
}

void Fields::fail(const std::string& message) const {
  if (chunk_ >= 0) {
    throw_input_error_at_offset(
        path_, chunk_,
        "in the chunk's records at byte " + std::to_string(origin_ + at_) + ": " + message);
  }
  throw_input_error_at_offset(path_, static_cast<std::int64_t>(origin_ + at_), message);
}

ChunkHead read_chunk_head(Fields& f, std::uint64_t content_length) {
  ChunkHead h;
  f.get<std::uint64_t>();  // message_start_time
  f.get<std::uint64_t>();  // message_end_time
  h.uncompressed_size = f.get<std::uint64_t>();
  h.uncompressed_crc = f.get<std::uint32_t>();
  h.compression = f.str();
  if (h.compression != "" && h.compression != "zstd" && h.compression != "lz4") {
    f.fail("unknown chunk compression '" + h.compression + "' (MCAP has none, zstd and lz4)");
  }
  h.records_size = f.get<std::uint64_t>();
  h.records_at = f.at();
  if (h.records_size > content_length - h.records_at) {
    f.fail("the chunk's records of " + std::to_string(h.records_size) + " bytes run past it (" +
           std::to_string(content_length - h.records_at) + " bytes left)");
  }
  if (h.uncompressed_size > kMaxChunkBytes) {
    f.fail("chunk of " + std::to_string(h.uncompressed_size) + " uncompressed bytes");
  }
  if (h.compression.empty() && h.uncompressed_size != h.records_size) {
    f.fail("uncompressed chunk of " + std::to_string(h.records_size) + " bytes says it has " +
           std::to_string(h.uncompressed_size));
  }
  return h;
}

ChunkDecoder::ChunkDecoder() : zstd_(ZSTD_createDCtx()), lz4_(nullptr) {
  if (LZ4F_isError(LZ4F_createDecompressionContext(&lz4_, LZ4F_VERSION))) lz4_ = nullptr;
}

ChunkDecoder::~ChunkDecoder() {
  ZSTD_freeDCtx(zstd_);
  if (lz4_ != nullptr) LZ4F_freeDecompressionContext(lz4_);
}

void ChunkDecoder::records(const ChunkHead& h, const std::uint8_t* stored, std::uint64_t limit,
                           const Fields& f, std::vector<std::uint8_t>& out) {
  const std::uint64_t target = std::min(limit, h.uncompressed_size);
  if (h.compression.empty()) {
    out.assign(stored, stored + target);
  } else if (h.compression == "zstd") {
    if (zstd_ == nullptr) f.fail("zstd: no memory");
    ZSTD_DCtx_reset(zstd_, ZSTD_reset_session_only);
    run_decompressor(zstd_step, zstd_, stored, h.records_size, target, f, out);
  } else {
    if (lz4_ == nullptr) f.fail("lz4: no memory");
    LZ4F_resetDecompressionContext(lz4_);
    run_decompressor(lz4_step, lz4_, stored, h.records_size, target, f, out);
  }
  check_records(h, limit, out, f);
}

void check_records(const ChunkHead& h, std::uint64_t limit, const std::vector<std::uint8_t>& out,
                   const Fields& f) {
  const std::uint64_t target = std::min(limit, h.uncompressed_size);
  if (out.size() != target) {
    f.fail((h.compression.empty() ? std::string("plain") : h.compression) + " records give " +
           std::to_string(out.size()) + " bytes where the chunk says " +
           std::to_string(h.uncompressed_size));
  }
  if (target == h.uncompressed_size && h.uncompressed_crc != 0 &&
      crc32_of(0, out.data(), out.size()) != h.uncompressed_crc) {
    f.fail("the CRC-32 of the chunk's records does not match its uncompressed_crc");
  }
}

std::uint32_t crc32_of(std::uint32_t crc, const std::uint8_t* data, std::uint64_t size) {
  while (size > 0) {  // zlib takes an unsigned int length
    const auto n = static_cast<uInt>(std::min<std::uint64_t>(size, 1U << 30));
    crc = static_cast<std::uint32_t>(crc32(crc, data, n));
    data += n;
    size -= n;
  }
  return crc;
}

std::vector<IndexEntry> read_message_index(Fields& f, std::uint16_t& channel) {
  channel = f.get<std::uint16_t>();
  const auto bytes = f.get<std::uint32_t>();
  if (bytes % 16 != 0) f.fail("message index of " + std::to_string(bytes) + " bytes, not 16 each");
  Fields entries = f.sub(bytes);
  std::vector<IndexEntry> out(bytes / 16);
  for (IndexEntry& e : out) {
    e.log_time = entries.get<std::uint64_t>();
    e.offset = entries.get<std::uint64_t>();
  }
  return out;
}

}  // namespace lidar_slam::mcap
