#include "lidar_slam/report/drift_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "lidar_slam/common/atomic_file.h"
#include "lidar_slam/common/error.h"
#include "lidar_slam/eval/drift_table.h"

namespace lidar_slam {
namespace {

Trajectory line(double scale) {
  Trajectory t;
  for (int i = 0; i <= 100; ++i) {
    StampedPose sp;
    sp.stamp = 0.1 * i;
    sp.pose.translation() = Eigen::Vector3d(0.5 * i * scale, 0.0, 0.0);
    t.push_back(sp);
  }
  return t;
}

EvalResult result(double scale) {
  return evaluate(line(scale), pose_reference(line(1.0), "gt"), {});
}

TEST(DriftTable, PaperColumnsFirstAndFixedDigits) {
  const EvalResult r = result(1.02);  // 50 m, 1 m drift
  const std::string md = drift_table_markdown({make_drift_row("refined", r, 9.87)}, true);
  EXPECT_EQ(md.rfind("| METHOD | DISTANCE (m) | DRIFT (m) | PERCENTAGE |", 0), 0u) << md;
  EXPECT_NE(md.find("| refined | 50.000 | 1.000 | 2.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("9.9"), std::string::npos);
  EXPECT_NE(md.find("101/101"), std::string::npos);
  const std::string no_hz = drift_table_markdown({make_drift_row("refined", r, 9.87)}, false);
  EXPECT_EQ(no_hz.find("Hz"), std::string::npos);
  const std::string csv = drift_table_csv({make_drift_row("refined", r, -1.0)}, true);
  EXPECT_NE(csv.find("refined,50.000,1.000,0.000,2.000,0.000,1.000,0.000,"), std::string::npos)
      << csv;  // exact reference: uncertainty 0
  EXPECT_NE(csv.find(",-,101,101"), std::string::npos) << csv;
  const std::string json = drift_table_json({make_drift_row("lego", r, 5.0)}, true);
  EXPECT_NE(json.find("\"drift_pct\": 2.0"), std::string::npos) << json;
}

TEST(DriftReport, PlotsHoldTheReferenceAndEveryMethod) {
  const EvalResult a = result(1.02), b = result(0.99);
  const std::string svg = trajectories_svg({{"lego", &a}, {"refined", &b}}, "demo");
  EXPECT_NE(svg.find("reference (poses)"), std::string::npos);
  EXPECT_NE(svg.find(">lego<"), std::string::npos);
  EXPECT_NE(svg.find(">refined<"), std::string::npos);
  const std::string err = error_over_distance_svg({{"lego", &a}}, "demo");
  EXPECT_NE(err.find("distance along the reference (m)"), std::string::npos);
}

TEST(DriftReport, ReportNamesAlignmentReferenceAndGate) {
  const EvalResult a = result(1.02);
  GateResult gate = check_drift({{"lego", a.drift.drift_pct}}, 1.5, nullptr, "");
  ReportContext ctx{
      "eval demo", "lidar_slam eval ...", {{"align", "origin"}}, {{"result.json", "metrics"}}};
  const std::string md = eval_report_markdown({"lego", &a}, gate, ctx);
  EXPECT_NE(md.find("alignment: `origin`"), std::string::npos) << md;
  EXPECT_NE(md.find("REGRESSION"), std::string::npos);
  EXPECT_NE(md.find("[result.json](result.json)"), std::string::npos);
  EXPECT_NE(md.find("ground-truth poses"), std::string::npos);
  const std::string cmp =
      compare_report_markdown({{"lego", &a}}, {make_drift_row("lego", a, 3.0)}, gate, ctx);
  EXPECT_EQ(cmp.find("| Hz |"), std::string::npos);  // timings stay out of report.md
  EXPECT_NE(cmp.find("## lego"), std::string::npos);
}

// Issue 24: the share of points a run dropped as moving is said under the error plot.
TEST(DriftReport, CompareReportSaysEachRunsNoteUnderTheErrorPlot) {
  const EvalResult a = result(1.02);
  GateResult gate = check_drift({{"lego", a.drift.drift_pct}}, 0.0, nullptr, "");
  ReportContext ctx{"compare demo", "lidar_slam compare ...", {}, {}};
  const std::string cmp =
      compare_report_markdown({{"lego", &a, "12.5 % dropped as moving"}, {"gpf", &a}},
                              {make_drift_row("lego", a, 3.0)}, gate, ctx);
  const std::size_t plot = cmp.find("![error over distance](error_over_distance.svg)");
  const std::size_t note = cmp.find("- lego: 12.5 % dropped as moving\n");
  ASSERT_NE(plot, std::string::npos);
  ASSERT_NE(note, std::string::npos) << cmp;
  EXPECT_LT(plot, note);
  EXPECT_EQ(cmp.find("- gpf:"), std::string::npos);  // no note, no line
}

TEST(DriftReport, UnwritablePathIsAnInputError) {
  EXPECT_THROW(write_text_atomically("/nonexistent-dir/x.md", "x"), Error);
  const std::string path =
      ::testing::TempDir() + "/drift_report_test_" + std::to_string(::getpid()) + ".txt";
  write_text_atomically(path, "abc\n");
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "abc");
}

}  // namespace
}  // namespace lidar_slam
