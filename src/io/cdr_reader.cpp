#include "lidar_slam/io/cdr_reader.h"

#include <cstring>

#include "lidar_slam/common/error.h"

namespace lidar_slam {

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size, std::string file,
                     std::string where, std::int64_t base)
    : data_(data), size_(size), file_(std::move(file)), where_(std::move(where)), base_(base) {
  if (size < 4) {
    at_ = 0;
    fail("shorter than the 4-byte CDR encapsulation header");
  }
  if (data[0] != 0 || data[1] > 1) {
    at_ = 0;
    fail("encapsulation " + std::to_string(data[0]) + " " + std::to_string(data[1]) +
         " is not plain CDR (00 00 or 00 01)");
  }
  big_endian_ = data[1] == 0;
}

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size, std::string file,
                     std::string where, std::int64_t base, bool ros1)
    : data_(data),
      size_(size),
      at_(0),
      ros1_(ros1),
      file_(std::move(file)),
      where_(std::move(where)),
      base_(base) {}

CdrReader CdrReader::ros1(const std::uint8_t* data, std::size_t size, std::string file,
                          std::string where, std::int64_t base) {
  return CdrReader(data, size, std::move(file), std::move(where), base, true);
}

void CdrReader::fail(const std::string& message) const {
  const std::string text = where_ + " at byte " + std::to_string(at_) + " of its " +
                           (ros1_ ? "ROS 1 serialisation" : "CDR") + ": " + message;
  if (base_ >= 0) throw_input_error_at_offset(file_, base_ + static_cast<std::int64_t>(at_), text);
  throw_input_error(file_, -1, text);
}

void CdrReader::align(std::size_t n) {
  if (ros1_) return;
  const std::size_t body = at_ - 4;
  const std::size_t pad = (n - body % n) % n;
  if (pad > size_ - at_) fail("ends inside alignment padding");
  at_ += pad;
}

const std::uint8_t* CdrReader::take(std::size_t n, const char* what) {
  if (n > size_ - at_) {
    fail(std::string("ends inside a ") + what + " (" + std::to_string(n) + " bytes needed, " +
         std::to_string(size_ - at_) + " left)");
  }
  const std::uint8_t* p = data_ + at_;
  at_ += n;
  return p;
}

template <class T>
T CdrReader::primitive(const char* what) {
  align(sizeof(T));
  const std::uint8_t* p = take(sizeof(T), what);
  std::uint8_t b[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = big_endian_ ? p[sizeof(T) - 1 - i] : p[i];
  T v;
  std::memcpy(&v, b, sizeof(T));  // the host is little-endian (x86-64, arm64)
  return v;
}

std::uint8_t CdrReader::u8() { return *take(1, "uint8"); }
std::uint16_t CdrReader::u16() { return primitive<std::uint16_t>("uint16"); }
std::uint32_t CdrReader::u32() { return primitive<std::uint32_t>("uint32"); }
std::uint64_t CdrReader::u64() { return primitive<std::uint64_t>("uint64"); }
float CdrReader::f32() { return primitive<float>("float32"); }
double CdrReader::f64() { return primitive<double>("float64"); }

std::string CdrReader::string() {
  const std::uint32_t n = u32();
  if (n == 0) return {};  // some writers send 0 for the empty string
  const std::uint8_t* p = take(n, "string");
  if (ros1_) return std::string(reinterpret_cast<const char*>(p), n);
  if (p[n - 1] != 0) fail("string of " + std::to_string(n) + " bytes does not end with NUL");
  return std::string(reinterpret_cast<const char*>(p), n - 1);
}

const std::uint8_t* CdrReader::bytes(std::size_t n) { return take(n, "byte array"); }

std::uint32_t CdrReader::sequence_count(std::size_t min_item_bytes) {
  const std::uint32_t n = u32();
  if (min_item_bytes > 0 && n > (size_ - at_) / min_item_bytes) {
    fail("sequence of " + std::to_string(n) + " items cannot fit in the " +
         std::to_string(size_ - at_) + " bytes left");
  }
  return n;
}

}  // namespace lidar_slam
