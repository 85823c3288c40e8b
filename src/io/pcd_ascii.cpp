#include "pcd_ascii.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string_view>
#include <type_traits>

#include "lidar_slam/common/error.h"

namespace lidar_slam::detail {

namespace {

using pcl::PCLPointField;

// PCL's own separators for ASCII rows.
constexpr std::string_view kSeparators = " \t\r";
// A real value is at most ~25 characters ("-1.2345678901234567e+308"); a longer row is not
// PCD text (a binary body labelled ascii) and must not size a buffer.
constexpr std::uint64_t kMaxBytesPerValue = 128;
constexpr std::uint64_t kMinLineBytes = 4096;

std::uint32_t size_of(std::uint8_t datatype) {
  switch (datatype) {
    case PCLPointField::INT8:
    case PCLPointField::UINT8:
      return 1;
    case PCLPointField::INT16:
    case PCLPointField::UINT16:
      return 2;
    case PCLPointField::INT64:
    case PCLPointField::UINT64:
    case PCLPointField::FLOAT64:
      return 8;
    default:
      return 4;
  }
}

std::string type_phrase(std::uint8_t datatype) {
  const char* type = datatype == PCLPointField::FLOAT32 || datatype == PCLPointField::FLOAT64 ? "F"
                     : datatype == PCLPointField::INT8 || datatype == PCLPointField::INT16 ||
                             datatype == PCLPointField::INT32 || datatype == PCLPointField::INT64
                         ? "I"
                         : "U";
  return std::string("TYPE ") + type + " SIZE " + std::to_string(size_of(datatype));
}

// One number of a row: where it goes in the packed point and as what.
struct Slot {
  std::uint32_t offset = 0;
  std::uint8_t datatype = PCLPointField::FLOAT32;
  const std::string* field = nullptr;
};

std::vector<Slot> slots_of(const PcdLayout& layout) {
  std::vector<Slot> slots;
  for (const PCLPointField& f : layout.fields) {
    for (std::uint32_t k = 0; k < f.count; ++k) {
      slots.push_back({f.offset + k * size_of(f.datatype), f.datatype, &f.name});
    }
  }
  return slots;
}

enum class Parsed { kOk, kNotANumber, kOutOfRange };

// from_chars takes no leading '+', which C's printf("%+f") and PCL's istream reading accept.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    token.remove_prefix(1);
  }
  return token;
}

template <class T>
Parsed parse_float(std::string_view token, T& value) {
  token = without_plus(token);
  const char* last = token.data() + token.size();
  const auto [end, ec] = std::from_chars(token.data(), last, value);
  if (ec == std::errc::invalid_argument || end != last) return Parsed::kNotANumber;
  if (ec != std::errc::result_out_of_range) return Parsed::kOk;
  // from_chars also calls an underflow out of range; strto* gives its nearest value (0 or a
  // subnormal), which is what the writer meant, and infinity for a true overflow.
  const std::string copy(token);
  const T nearest = std::is_same_v<T, float> ? std::strtof(copy.c_str(), nullptr)
                                             : std::strtod(copy.c_str(), nullptr);
  if (!std::isfinite(nearest)) return Parsed::kOutOfRange;
  value = nearest;
  return Parsed::kOk;
}

template <class T>
Parsed parse_integer(std::string_view token, T& value) {
  token = without_plus(token);
  if (std::is_unsigned_v<T> && token.size() > 1 && token[0] == '-') {
    // from_chars rejects a sign for unsigned types; a negative number is out of range, not
    // "not a number" (and -0 is 0).
    std::uint64_t magnitude = 0;
    const char* digits_end = token.data() + token.size();
    const auto [end, ec] = std::from_chars(token.data() + 1, digits_end, magnitude);
    if (ec == std::errc::invalid_argument || end != digits_end) return Parsed::kNotANumber;
    if (ec == std::errc() && magnitude == 0) {
      value = 0;
      return Parsed::kOk;
    }
    return Parsed::kOutOfRange;
  }
  const char* last = token.data() + token.size();
  const auto [end, ec] = std::from_chars(token.data(), last, value);
  if (ec == std::errc::invalid_argument || end != last) return Parsed::kNotANumber;
  return ec == std::errc::result_out_of_range ? Parsed::kOutOfRange : Parsed::kOk;
}

template <class T>
Parsed parse_into(std::string_view token, std::uint8_t* at) {
  T value{};
  Parsed parsed = Parsed::kOk;
  if constexpr (std::is_floating_point_v<T>) {
    parsed = parse_float(token, value);
  } else {
    parsed = parse_integer(token, value);
  }
  if (parsed == Parsed::kOk) std::memcpy(at, &value, sizeof value);
  return parsed;
}

Parsed parse_value(std::string_view token, std::uint8_t datatype, std::uint8_t* at) {
  switch (datatype) {
    case PCLPointField::INT8:
      return parse_into<std::int8_t>(token, at);
    case PCLPointField::UINT8:
      return parse_into<std::uint8_t>(token, at);
    case PCLPointField::INT16:
      return parse_into<std::int16_t>(token, at);
    case PCLPointField::UINT16:
      return parse_into<std::uint16_t>(token, at);
    case PCLPointField::INT32:
      return parse_into<std::int32_t>(token, at);
    case PCLPointField::UINT32:
      return parse_into<std::uint32_t>(token, at);
    case PCLPointField::INT64:
      return parse_into<std::int64_t>(token, at);
    case PCLPointField::UINT64:
      return parse_into<std::uint64_t>(token, at);
    case PCLPointField::FLOAT64:
      return parse_into<double>(token, at);
    default:
      return parse_into<float>(token, at);
  }
}

// The token of line starting at or after `at` (empty at the end); `at` moves past it.
std::string_view next_token(std::string_view line, std::size_t& at) {
  const std::size_t begin = line.find_first_not_of(kSeparators, at);
  if (begin == std::string_view::npos) {
    at = line.size();
    return {};
  }
  const std::size_t end = std::min(line.find_first_of(kSeparators, begin), line.size());
  at = end;
  return line.substr(begin, end - begin);
}

std::uint64_t count_values(std::string_view line) {
  std::uint64_t values = 0;
  for (std::size_t at = 0; !next_token(line, at).empty();) ++values;
  return values;
}

struct RowPlace {
  const std::string& path;
  std::int64_t line = 0;
};

[[noreturn]] void throw_value_error(const RowPlace& place, std::size_t index,
                                    std::string_view token, const Slot& slot, Parsed parsed) {
  const std::string shown(token.substr(0, 40));
  throw_input_error(
      place.path, place.line,
      "value " + std::to_string(index + 1) + " of the row ('" + shown +
          (token.size() > shown.size() ? "...'" : "'") + ", field '" + *slot.field + "', " +
          type_phrase(slot.datatype) + ") " +
          (parsed == Parsed::kOutOfRange ? "is out of range for its type" : "is not a number"));
}

[[noreturn]] void throw_count_error(const RowPlace& place, std::string_view line,
                                    std::size_t promised) {
  throw_input_error(place.path, place.line,
                    "the row has " + std::to_string(count_values(line)) +
                        " values, the header promises " + std::to_string(promised) + " per point");
}

void parse_row(std::string_view line, const std::vector<Slot>& slots, std::uint8_t* point,
               const RowPlace& place) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const std::string_view token = next_token(line, at);
    if (token.empty()) throw_count_error(place, line, slots.size());
    const Parsed parsed = parse_value(token, slots[i].datatype, point + slots[i].offset);
    if (parsed != Parsed::kOk) throw_value_error(place, i, token, slots[i], parsed);
  }
  if (!next_token(line, at).empty()) throw_count_error(place, line, slots.size());
}

// The body line by line through a fixed buffer, so that a "line" of gigabytes (a binary body
// labelled ascii) is an error rather than an allocation.
class BodyLines {
 public:
  BodyLines(const std::string& path, const PcdLayout& layout)
      : path_(path), in_(path, std::ios::binary), line_(layout.data_line) {
    const std::uint64_t longest = kMinLineBytes + kMaxBytesPerValue * layout.values;
    buffer_.resize(std::min(longest, layout.file_size - layout.data_offset + 1) + 1);
    if (!in_) throw_input_error(path, -1, "cannot open for reading");
    in_.seekg(static_cast<std::streamoff>(layout.data_offset));
  }

  /// The next line without its '\n'; false at the end of the file.
  bool next(std::string_view& text) {
    in_.getline(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const auto got = static_cast<std::size_t>(in_.gcount());
    if (in_.bad()) throw_input_error(path_, line_ + 1, "read error");
    if (in_.fail()) {
      if (got == 0) return false;
      throw_input_error(path_, line_ + 1,
                        "line longer than " + std::to_string(buffer_.size() - 1) +
                            " bytes: not a row of PCD text");
    }
    ++line_;
    text = std::string_view(buffer_.data(), in_.eof() ? got : got - 1);
    return true;
  }

  std::int64_t line() const { return line_; }

 private:
  const std::string& path_;
  std::ifstream in_;
  std::vector<char> buffer_;
  std::int64_t line_ = 0;
};

}  // namespace

PcdBody read_ascii_body(const std::string& path, const PcdLayout& layout) {
  PcdBody body{packed_blob(layout), {}};
  body.lines.reserve(layout.points);
  const std::vector<Slot> slots = slots_of(layout);
  BodyLines lines(path, layout);
  std::uint64_t rows = 0;
  for (std::string_view text; lines.next(text);) {
    if (text.find_first_not_of(kSeparators) == std::string_view::npos) continue;
    if (rows == layout.points) {
      throw_input_error(path, lines.line(),
                        "a data row beyond the " + std::to_string(layout.points) +
                            " points the header promises (POINTS, or WIDTH x HEIGHT)");
    }
    parse_row(text, slots, body.blob.data.data() + rows * layout.point_step, {path, lines.line()});
    body.lines.push_back(lines.line());
    ++rows;
  }
  if (rows < layout.points) {
    throw_input_error(path, lines.line() + 1,
                      "the header promises " + std::to_string(layout.points) +
                          " points but the data ends after " + std::to_string(rows) + " rows");
  }
  return body;
}

}  // namespace lidar_slam::detail
