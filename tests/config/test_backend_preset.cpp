#include <gtest/gtest.h>

#include <string>

#include "lidar_slam/common/error.h"
#include "lidar_slam/config/backend_preset.h"
#include "lidar_slam/config/config.h"

namespace lidar_slam {
namespace {

// The values docs/ALGORITHMS.md lists under lego_loam, written out here by hand (not taken
// from the preset code) so that a changed preset fails until the table changes with it.
TEST(BackendPreset, LegoLoamResolvesToTheDocumentedValues) {
  const Config c = parse_config("backend: lego_loam\n", "lego.yaml");
  EXPECT_EQ(c.backend, "lego_loam");
  const OdometryOptions& o = c.odometry;
  EXPECT_EQ(o.max_iterations, 25);
  EXPECT_EQ(o.reassociate_every, 5);
  EXPECT_EQ(o.min_residuals, 10);
  EXPECT_EQ(o.nearest_sq_dist, 25.0);
  EXPECT_EQ(o.degeneracy_eigenvalue, 10.0);
  EXPECT_EQ(o.robust_loss, "cauchy");
  EXPECT_EQ(o.robust_loss_scale, 0.15);
  const MappingOptions& m = c.mapping;
  EXPECT_EQ(m.keyframe_distance, 0.3);
  EXPECT_EQ(m.keyframe_radius, 50.0);
  EXPECT_EQ(m.max_keyframes, 100000);
  EXPECT_EQ(m.corner_leaf, 0.2);
  EXPECT_EQ(m.surf_leaf, 0.4);
  EXPECT_EQ(m.scan_corner_leaf, 0.2);
  EXPECT_EQ(m.scan_surf_leaf, 0.4);
  EXPECT_EQ(m.ground_neighbours, 5);
  EXPECT_EQ(m.ground_max_sq_dist, 1.0);
  EXPECT_EQ(m.plane_min_spread, 0.0);
  EXPECT_EQ(m.max_line_distance, 0.0);
  EXPECT_EQ(m.ground_weight, 1.0);
  EXPECT_EQ(m.robust_loss, "cauchy");
  EXPECT_EQ(m.robust_loss_scale, 0.3);
  EXPECT_EQ(m.max_iterations, 10);
  EXPECT_EQ(m.reassociate_every, 1);
  EXPECT_EQ(m.min_residuals, 50);
  EXPECT_EQ(m.degeneracy_eigenvalue, 100.0);
  // Keys outside the preset keep their defaults.
  const Config d;
  EXPECT_EQ(o.deskew, d.odometry.deskew);
  EXPECT_EQ(o.solver, d.odometry.solver);
  EXPECT_EQ(m.every_n_frames, d.mapping.every_n_frames);
  EXPECT_EQ(m.solver, d.mapping.solver);
  EXPECT_EQ(m.reuse_searches, d.mapping.reuse_searches);
  // Every preset key is checked above: the preset sets exactly these 25.
  EXPECT_EQ(backend_preset_keys().size(), 25u);
}

TEST(BackendPreset, LidarSlamIsTheDefaults) {
  EXPECT_EQ(backend_values(parse_config("backend: lidar_slam\n", "t.yaml")),
            backend_values(Config{}));
  EXPECT_EQ(backend_values(parse_config("", "t.yaml")), backend_values(Config{}));
  EXPECT_EQ(backend_preset_values("lidar_slam"), backend_values(Config{}));
  EXPECT_NE(backend_preset_values("lego_loam"), backend_values(Config{}));
}

TEST(BackendPreset, AnExplicitKeyWinsOverThePreset) {
  const Config c = parse_config(
      "mapping:\n  keyframe_distance: 1.0\n  ground_weight: 10\nbackend: lego_loam\n", "t.yaml");
  EXPECT_EQ(c.mapping.keyframe_distance, 1.0);
  EXPECT_EQ(c.mapping.ground_weight, 10.0);  // lidar_slam's value, given: it stays
  EXPECT_EQ(c.mapping.corner_leaf, 0.2);     // the preset's
  EXPECT_TRUE(backend_key_given(c, "mapping.ground_weight"));
  EXPECT_FALSE(backend_key_given(c, "mapping.corner_leaf"));
  // Switching back end keeps what the text gave.
  const Config ours = with_backend(c, "lidar_slam");
  EXPECT_EQ(ours.mapping.keyframe_distance, 1.0);
  EXPECT_EQ(ours.mapping.corner_leaf, MappingOptions{}.corner_leaf);
  EXPECT_EQ(dump_config(with_backend(ours, "lego_loam")), dump_config(c));
}

TEST(BackendPreset, TheDumpShowsWhatThePresetFilledAndRoundTrips) {
  const Config c = parse_config("backend: lego_loam\nmapping: {keyframe_distance: 1.0}\n", "t");
  const std::string text = dump_config(c);
  EXPECT_NE(text.find("\n  # corner_leaf: 0.2  # metres [backend preset lego_loam]\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n  keyframe_distance: 1.0  # metres\n"), std::string::npos) << text;
  const Config back = parse_config(text, "dump.yaml");
  EXPECT_EQ(dump_config(back), text);
  EXPECT_EQ(back.backend_given, c.backend_given);
  // A resolved config whose backend line is edited runs under the new preset: the keys the
  // old one filled were commented out, so the new one fills them.
  std::string edited = dump_config(with_backend(c, "lidar_slam"));
  const std::string line = "backend: \"lidar_slam\"";
  ASSERT_NE(edited.find(line), std::string::npos);
  edited.replace(edited.find(line), line.size(), "backend: \"lego_loam\"");
  EXPECT_EQ(dump_config(parse_config(edited, "edited.yaml")), text);
}

TEST(BackendPreset, AValueSetByCodeIsWrittenAsGiven) {
  Config c;
  c.mapping.ground_weight = 3.0;  // not in backend_given, but not the preset's value
  const Config back = parse_config(dump_config(c), "dump.yaml");
  EXPECT_EQ(back.mapping.ground_weight, 3.0);
  EXPECT_EQ(with_backend(back, "lego_loam").mapping.ground_weight, 3.0);
}

TEST(BackendPreset, AnUnknownBackendNamesTheLine) {
  try {
    parse_config("sensor: {rows: 16}\nbackend: loam\n", "t.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInput);
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("lego_loam"), std::string::npos) << e.what();
  }
  EXPECT_THROW(with_backend(Config{}, "loam"), Error);
}

}  // namespace
}  // namespace lidar_slam
