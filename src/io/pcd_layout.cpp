#include "pcd_layout.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "lidar_slam/common/error.h"
#include "point_cloud_io_detail.h"

namespace lidar_slam::detail {

namespace {

// Real headers are a few hundred bytes; a file without a DATA line in the first MiB is not
// a PCD (and must not make us scan gigabytes looking for one).
constexpr std::uint64_t kMaxHeaderBytes = 1 << 20;

struct HeaderFields {
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes;
  std::vector<char> types;
  std::vector<std::uint64_t> counts;
  std::int64_t fields_line = 0, types_line = 0, width_line = 0, points_line = 0;
  std::uint64_t width = 0;
  std::uint64_t height = 1;
  bool has_points = false;
  bool has_width = false;
};

struct LineCursor {
  const std::string& path;
  std::int64_t line = 0;
};

std::uint64_t parse_count(const std::string& token, const LineCursor& at, const char* key,
                          std::uint64_t max_value) {
  std::uint64_t value = 0;
  if (token.empty()) throw_input_error(at.path, at.line, std::string(key) + ": missing number");
  for (const char c : token) {
    if (c < '0' || c > '9') {
      throw_input_error(at.path, at.line,
                        std::string(key) + ": '" + token + "' is not a non-negative integer");
    }
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (max_value - digit) / 10) {
      throw_input_error(
          at.path, at.line,
          std::string(key) + ": " + token + " is larger than " + std::to_string(max_value));
    }
    value = value * 10 + digit;
  }
  return value;
}

std::vector<std::uint64_t> parse_counts(std::istringstream& words, const LineCursor& at,
                                        const char* key, std::uint64_t max_value) {
  std::vector<std::uint64_t> values;
  for (std::string token; words >> token;) {
    values.push_back(parse_count(token, at, key, max_value));
    if (values.back() == 0) throw_input_error(at.path, at.line, std::string(key) + " 0");
  }
  return values;
}

// PCL recognises header keys by prefix ("POINTSX" is POINTS, COLUMNS is FIELDS); the same
// reading here keeps the checked promise identical to the one PCL allocates for.
std::string canonical_key(const std::string& token) {
  for (const char* key : {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
                          "VIEWPOINT", "POINTS", "DATA"}) {
    if (token.rfind(key, 0) == 0) return key;
  }
  return token.rfind("COLUMNS", 0) == 0 ? "FIELDS" : token;
}

std::uint64_t parse_single(std::istringstream& words, const LineCursor& at, const char* key,
                           std::uint64_t max_value) {
  std::string token;
  words >> token;
  return parse_count(token, at, key, max_value);
}

std::vector<char> parse_types(std::istringstream& words, const LineCursor& at) {
  std::vector<char> types;
  for (std::string token; words >> token;) {
    if (token != "I" && token != "U" && token != "F") {
      throw_input_error(at.path, at.line, "TYPE '" + token + "' is not I, U or F");
    }
    types.push_back(token[0]);
  }
  return types;
}

void check_list_length(std::size_t length, const char* key, const HeaderFields& h,
                       const LineCursor& at) {
  if (length == h.names.size()) return;
  throw_input_error(at.path, at.line,
                    std::string(key) + " lists " + std::to_string(length) + " values for " +
                        std::to_string(h.names.size()) + " FIELDS");
}

void check_sizes(const HeaderFields& h, const LineCursor& at) {
  if (h.names.empty()) throw_input_error(at.path, at.line, "the header has no FIELDS line");
  check_list_length(h.sizes.size(), "SIZE", h, at);
  check_list_length(h.types.size(), "TYPE", h, at);
  if (!h.counts.empty()) check_list_length(h.counts.size(), "COUNT", h, at);
  for (const std::uint64_t size : h.sizes) {
    if (size != 1 && size != 2 && size != 4 && size != 8) {
      throw_input_error(at.path, at.line, "SIZE " + std::to_string(size) + " is not 1, 2, 4 or 8");
    }
  }
}

std::uint8_t pcl_datatype(char type, std::uint64_t size) {
  using F = pcl::PCLPointField;
  switch (type) {
    case 'I':
      return size == 1 ? F::INT8 : size == 2 ? F::INT16 : size == 4 ? F::INT32 : F::INT64;
    case 'U':
      return size == 1 ? F::UINT8 : size == 2 ? F::UINT16 : size == 4 ? F::UINT32 : F::UINT64;
    default:
      return size == 4 ? F::FLOAT32 : size == 8 ? F::FLOAT64 : 0;
  }
}

// Fills layout.fields and layout.point_step: fields are packed in header order without
// padding, as PCL lays them out too.
void fill_fields(const HeaderFields& h, const LineCursor& at, PcdLayout& layout) {
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    pcl::PCLPointField field;
    field.name = h.names[i];
    field.offset = static_cast<std::uint32_t>(layout.point_step);
    field.datatype = pcl_datatype(h.types[i], h.sizes[i]);
    field.count = static_cast<std::uint32_t>(h.counts.empty() ? 1 : h.counts[i]);
    if (field.datatype == 0) {
      throw_input_error(at.path, h.types_line,
                        "field '" + field.name + "': TYPE F needs SIZE 4 or 8, not " +
                            std::to_string(h.sizes[i]));
    }
    layout.point_step += h.sizes[i] * field.count;
    layout.values += field.count;
    layout.fields.push_back(field);
  }
  if (layout.point_step > std::numeric_limits<std::uint32_t>::max()) {
    throw_input_error(at.path, at.line,
                      "points of " + std::to_string(layout.point_step) + " bytes are too large");
  }
}

void parse_header_line(const std::string& key, std::istringstream& words, const LineCursor& at,
                       HeaderFields& h, PcdLayout& layout) {
  // Bounds keep every product below 2^64: PCL stores WIDTH/HEIGHT/POINTS as 32-bit values.
  constexpr std::uint64_t k32 = std::numeric_limits<std::uint32_t>::max();
  if (key == "FIELDS") {
    for (std::string name; words >> name;) h.names.push_back(name);
    h.fields_line = at.line;
  } else if (key == "SIZE") {
    h.sizes = parse_counts(words, at, "SIZE", 8);
  } else if (key == "TYPE") {
    h.types = parse_types(words, at);
    h.types_line = at.line;
  } else if (key == "COUNT") {
    h.counts = parse_counts(words, at, "COUNT", 1 << 16);
  } else if (key == "WIDTH") {
    h.width = parse_single(words, at, "WIDTH", k32);
    h.has_width = true;
    h.width_line = at.line;
  } else if (key == "HEIGHT") {
    h.height = parse_single(words, at, "HEIGHT", k32);
  } else if (key == "POINTS") {
    layout.points = parse_single(words, at, "POINTS", k32);
    h.has_points = true;
    h.points_line = at.line;
  } else if (key != "VERSION" && key != "VIEWPOINT") {
    throw_input_error(at.path, at.line,
                      "unknown header line '" + key.substr(0, 40) + "': not a PCD header");
  }
}

void finish_header(const HeaderFields& h, const LineCursor& at, PcdLayout& layout) {
  check_sizes(h, at);
  fill_fields(h, at, layout);
  if (!h.has_points) {
    if (!h.has_width)
      throw_input_error(at.path, at.line, "the header has neither POINTS nor WIDTH");
    layout.points = h.width * h.height;
  } else if (h.has_width && h.width * h.height != layout.points) {
    throw_input_error(at.path, h.points_line,
                      "WIDTH x HEIGHT = " + std::to_string(h.width * h.height) +
                          " but POINTS = " + std::to_string(layout.points));
  }
  layout.fields_line = h.fields_line;
  layout.types_line = h.types_line;
  layout.points_line = h.has_points ? h.points_line : h.width_line;
  if (layout.data != "ascii" && layout.data != "binary" && layout.data != "binary_compressed") {
    throw_input_error(at.path, at.line,
                      "DATA '" + layout.data + "' is not ascii, binary or binary_compressed");
  }
}

// head holds the first bytes of the file (at most kMaxHeaderBytes).
PcdLayout parse_header(const std::string& path, const std::string& head) {
  PcdLayout layout;
  HeaderFields fields;
  LineCursor at{path};
  std::istringstream in(head);
  std::uint64_t consumed = 0;
  for (std::string line; std::getline(in, line);) {
    ++at.line;
    consumed += line.size() + (in.eof() ? 0 : 1);
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string key;
    // PCL stops reading its header at a line it does not know (a blank one with spaces
    // included) and then reads garbage, so such a line is an error here.
    if (!(words >> key)) throw_input_error(path, at.line, "blank header line");
    if (key[0] == '#') continue;
    key = canonical_key(key);
    if (key == "DATA") {
      words >> layout.data;
      layout.data_offset = consumed;
      layout.data_line = at.line;
      finish_header(fields, at, layout);
      return layout;
    }
    parse_header_line(key, words, at, fields, layout);
  }
  throw_input_error(
      path, at.line,
      "no DATA line in the first " + std::to_string(head.size()) + " bytes: not a PCD header");
}

std::string point_phrase(std::uint64_t points, std::uint64_t step) {
  return std::to_string(points) + " points of " + std::to_string(step) + " bytes";
}

void check_binary_fits(const std::string& path, const PcdLayout& l) {
  const std::uint64_t available = l.file_size - l.data_offset;
  if (l.point_step == 0 || l.points <= available / l.point_step) return;
  throw_input_error_at_offset(
      path, static_cast<std::int64_t>(l.file_size),
      "the header promises " + point_phrase(l.points, l.point_step) + " from byte " +
          std::to_string(l.data_offset) + " but the file ends here, after " +
          std::to_string(available / l.point_step) + " whole points (" +
          std::to_string(l.points - available / l.point_step) + " missing)");
}

std::uint32_t read_le32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | static_cast<std::uint32_t>(bytes[1]) << 8 |
         static_cast<std::uint32_t>(bytes[2]) << 16 | static_cast<std::uint32_t>(bytes[3]) << 24;
}

// binary_compressed data starts with two uint32: compressed and uncompressed size.
void check_compressed_fits(const std::string& path, std::ifstream& in, const PcdLayout& l) {
  const auto at_data = static_cast<std::int64_t>(l.data_offset);
  unsigned char sizes[8];
  in.clear();
  in.seekg(at_data);
  if (!in.read(reinterpret_cast<char*>(sizes), sizeof sizes)) {
    throw_input_error_at_offset(path, static_cast<std::int64_t>(l.file_size),
                                "binary_compressed data ends before its 8-byte size prefix");
  }
  const std::uint64_t compressed = read_le32(sizes);
  const std::uint64_t uncompressed = read_le32(sizes + 4);
  // LZF encodes at most 264 bytes per 3-byte back-reference, so no real block expands more
  // than 88-fold; a larger claim is corruption and must not size an allocation.
  if (uncompressed > 100 * compressed + 1024) {
    throw_input_error_at_offset(path, at_data + 4,
                                "uncompressed size " + std::to_string(uncompressed) +
                                    " is impossible for a compressed block of " +
                                    std::to_string(compressed) + " bytes");
  }
  if (uncompressed != l.points * l.point_step) {
    throw_input_error_at_offset(path, at_data + 4,
                                "uncompressed size " + std::to_string(uncompressed) +
                                    " does not match the header's " +
                                    point_phrase(l.points, l.point_step));
  }
  if (compressed > l.file_size - l.data_offset - 8) {
    throw_input_error_at_offset(path, static_cast<std::int64_t>(l.file_size),
                                "the compressed block of " + std::to_string(compressed) +
                                    " bytes from byte " + std::to_string(l.data_offset + 8) +
                                    " is cut off by the end of the file");
  }
}

// An ascii value takes at least two bytes (a digit and a separator); a header promising
// more values than that is corrupt whatever the data lines say, and must not size a
// buffer. Smaller shortfalls are reported at the line where the rows run out.
void check_ascii_bound(const std::string& path, const PcdLayout& l) {
  const std::uint64_t available = l.file_size - l.data_offset;
  if (l.points > (available + 1) / (2 * std::max<std::uint64_t>(l.values, 1))) {
    throw_input_error(path, l.points_line,
                      "the header promises " + std::to_string(l.points) + " ascii points of " +
                          std::to_string(l.values) + " values but only " +
                          std::to_string(available) + " bytes of data follow the header");
  }
}

}  // namespace

PcdLayout check_pcd_layout(const std::string& path) {
  const std::uint64_t file_size = file_size_or_throw(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, -1, "cannot open for reading");
  std::string head(std::min(file_size, kMaxHeaderBytes), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  PcdLayout layout = parse_header(path, head);
  layout.file_size = file_size;
  if (layout.data == "binary") check_binary_fits(path, layout);
  if (layout.data == "binary_compressed") check_compressed_fits(path, in, layout);
  if (layout.data == "ascii") check_ascii_bound(path, layout);
  return layout;
}

pcl::PCLPointCloud2 packed_blob(const PcdLayout& layout) {
  pcl::PCLPointCloud2 blob;
  blob.fields = layout.fields;
  blob.width = static_cast<std::uint32_t>(layout.points);
  blob.height = 1;
  blob.point_step = static_cast<std::uint32_t>(layout.point_step);
  blob.row_step = static_cast<std::uint32_t>(layout.point_step * layout.points);
  blob.data.resize(layout.points * layout.point_step);
  return blob;
}

}  // namespace lidar_slam::detail
