#pragma once
// Pictures of one frame's ground labelling: a coloured PLY point cloud and a PNG of the range
// image. Both return the file's bytes; writing them is the caller's business.
#include <cstdint>
#include <string>
#include <vector>

#include "lidar_slam/frontend/ground_extractor.h"
#include "lidar_slam/frontend/range_image.h"

namespace lidar_slam {

/// What a cell is shown as.
enum class CellClass : std::uint8_t {
  kNoReturn,
  kGround,
  kNonGround,
  kFalseGround,   ///< called ground, labelled not ground
  kMissedGround,  ///< labelled ground, not called ground
};

/// Per cell; `labels` (one per scan point) may be empty, then only ground / non-ground.
std::vector<CellClass> classify_cells(const RangeImage& image, const GroundLabels& ground,
                                      const std::vector<std::uint32_t>& labels);

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};
/// Yellow ground, blue non-ground, red false ground, green missed ground, black no return.
Rgb cell_colour(CellClass c);

/// Where a labelled cloud came from, for its header and its per-point fields.
struct PlySource {
  std::uint32_t frame = 0;  ///< index of the frame in the input sequence
  std::string method;       ///< ground extractor that labelled it
};

/// Binary little-endian PLY of the cells with a return, vehicle frame: float x y z, uchar red
/// green blue (cell_colour), uchar label (CellClass: 1 ground, 2 non-ground, 3 false ground,
/// 4 missed ground), uint frame and int point (the index of the point in that frame's scan),
/// after header comments naming the frame, the method and the label values: 24 bytes a point.
std::string ground_ply(const RangeImage& image, const std::vector<CellClass>& classes,
                       const PlySource& source);

/// RGB PNG of the range image, row 0 at the bottom, each row `row_scale` pixels tall.
std::string range_image_png(const RangeImage& image, const std::vector<CellClass>& classes,
                            int row_scale);

/// A minimal PNG encoder: 8-bit RGB, no filtering, zlib stream of stored (uncompressed)
/// deflate blocks. `rgb` holds width x height x 3 bytes, top row first.
std::string encode_png(int width, int height, const std::vector<std::uint8_t>& rgb);
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);
std::uint32_t adler32(const std::uint8_t* data, std::size_t size);

}  // namespace lidar_slam
