#pragma once
// A reader of OMG CDR (Common Data Representation, version 1 as ROS 2 serialises messages):
// a 4-byte encapsulation header (00 00 big-endian, 00 01 little-endian), then each primitive
// aligned to its own size counted from the end of that header; strings as a uint32 length
// that includes the closing NUL, then the bytes; sequences as a uint32 count, then the items.
#include <cstddef>
#include <cstdint>
#include <string>

namespace lidar_slam {

class CdrReader {
 public:
  /// `file` and `where` ("message 3") name the data in errors: input Errors at the file
  /// offset `base` + the position in the message.
  CdrReader(const std::uint8_t* data, std::size_t size, std::string file, std::string where,
            std::int64_t base = -1);
  /// A reader of ROS 1 serialisation (see above), naming errors as the constructor does.
  static CdrReader ros1(const std::uint8_t* data, std::size_t size, std::string file,
                        std::string where, std::int64_t base = -1);
  /// True for ROS 1 serialisation (a header then has a seq field first).
  bool is_ros1() const { return ros1_; }

  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64();
  float f32();
  double f64();
  std::string string();
  /// `n` raw bytes (a uint8[] field), unaligned.
  const std::uint8_t* bytes(std::size_t n);
  /// A sequence's count, checked against what is left (each item at least `min_item_bytes`).
  std::uint32_t sequence_count(std::size_t min_item_bytes);

  /// Skips to the next multiple of 4 (where a struct of 4-byte members starts).
  void align4() { align(4); }

  std::size_t position() const { return at_; }
  std::size_t remaining() const { return size_ - at_; }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  CdrReader(const std::uint8_t* data, std::size_t size, std::string file, std::string where,
            std::int64_t base, bool ros1);
  void align(std::size_t n);
  const std::uint8_t* take(std::size_t n, const char* what);
  template <class T>
  T primitive(const char* what);

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 4;  // past the encapsulation header
  bool big_endian_ = false;
  bool ros1_ = false;  // ROS 1 serialisation: no header, no alignment, strings without NUL
  std::string file_, where_;
  std::int64_t base_;
};

}  // namespace lidar_slam
