#include "lidar_slam/eval/regression_gate.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <exception>
#include <utility>

#include "lidar_slam/common/error.h"

namespace lidar_slam {
namespace {

const char* kBaseline =
    "sequences:\n"
    "  demo:\n"
    "    lego: {drift_pct: 2.0, tolerance_pct: 0.5}\n"
    "    refined: {drift_pct: 1.0, tolerance_pct: 0.5}\n"
    "  kitti:\n"
    "    refined: {drift_pct: 1.5, tolerance_pct: 1.0}\n";

TEST(RegressionGate, ParsesSequencesMethodsAndLines) {
  const Baseline b = parse_baseline(kBaseline, "baseline.yaml");
  ASSERT_EQ(b.sequences.size(), 2u);
  EXPECT_DOUBLE_EQ(b.sequences.at("demo").at("lego").drift_pct, 2.0);
  EXPECT_DOUBLE_EQ(b.sequences.at("kitti").at("refined").tolerance_pct, 1.0);
  EXPECT_EQ(b.sequences.at("demo").at("refined").line, 4u);
}

TEST(RegressionGate, FlagsTheMethodThatRegressedAndByHowMuch) {
  const Baseline b = parse_baseline(kBaseline, "baseline.yaml");
  const GateResult g = check_drift({{"lego", 2.4}, {"refined", 1.8}}, std::nullopt, &b, "demo");
  ASSERT_EQ(g.checks.size(), 2u);
  EXPECT_TRUE(g.checks[0].passed);
  EXPECT_NEAR(g.checks[0].margin_pct, 0.1, 1e-12);
  EXPECT_FALSE(g.checks[1].passed);
  EXPECT_NEAR(g.checks[1].margin_pct, -0.3, 1e-12);
  EXPECT_NE(g.checks[1].message.find("refined"), std::string::npos);
  EXPECT_NE(g.checks[1].message.find("by 0.300 %"), std::string::npos) << g.checks[1].message;
  EXPECT_NE(g.checks[1].message.find("baseline.yaml:4"), std::string::npos);
  EXPECT_FALSE(g.passed());
}

TEST(RegressionGate, CeilingAppliesToEveryMethod) {
  const GateResult g = check_drift({{"lego", 2.4}, {"gpf", 0.4}}, 1.0, nullptr, "");
  EXPECT_TRUE(g.enabled);
  ASSERT_EQ(g.checks.size(), 2u);
  EXPECT_FALSE(g.checks[0].passed);
  EXPECT_TRUE(g.checks[1].passed);
}

TEST(RegressionGate, DisabledWithoutCeilingOrBaseline) {
  const GateResult g = check_drift({{"lego", 99.0}}, std::nullopt, nullptr, "");
  EXPECT_FALSE(g.enabled);
  EXPECT_TRUE(g.passed());
}

TEST(RegressionGate, MethodWithoutEntryIsNotedNotFailed) {
  const Baseline b = parse_baseline(kBaseline, "baseline.yaml");
  const GateResult g = check_drift({{"gpf", 50.0}}, std::nullopt, &b, "kitti");
  EXPECT_TRUE(g.passed());
  ASSERT_EQ(g.notes.size(), 1u);
  EXPECT_NE(g.notes[0].find("gpf"), std::string::npos);
}

TEST(RegressionGate, UnknownSequenceIsAnInputError) {
  const Baseline b = parse_baseline(kBaseline, "baseline.yaml");
  try {
    check_drift({{"lego", 1.0}}, std::nullopt, &b, "offroad");
    ADD_FAILURE() << "no error for an unknown sequence";
  } catch (const Error& e) {
    // At the 'sequences:' key, where the sequence would be listed (issue 22 defect 5).
    EXPECT_EQ(std::string(e.what()).rfind("baseline.yaml:1: no sequence 'offroad'", 0), 0U)
        << e.what();
  }
  const Baseline later = parse_baseline(std::string("# comment\n\n") + kBaseline, "b.yaml");
  try {
    check_drift({{"lego", 1.0}}, std::nullopt, &later, "offroad");
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("b.yaml:3: ", 0), 0U) << e.what();
  }
  // Several sequences and none named: the gate cannot guess.
  EXPECT_THROW(check_drift({{"lego", 1.0}}, std::nullopt, &b, ""), Error);
}

// Without tolerance_pct an entry gets a tenth of its figure, and the floor where that is less.
TEST(RegressionGate, DefaultToleranceIsATenthOfTheFigureWithAFloor) {
  const Baseline b = parse_baseline(
      "sequences:\n  trail:\n    lego: {drift_pct: 2.647}\n    demo: {drift_pct: 0.056}\n",
      "b.yaml");
  EXPECT_DOUBLE_EQ(b.sequences.at("trail").at("lego").tolerance_pct, 0.2647);
  EXPECT_DOUBLE_EQ(b.sequences.at("trail").at("demo").tolerance_pct, kToleranceFloorPct);
  const GateResult g = check_drift({{"lego", 2.92}}, std::nullopt, &b, "trail");
  ASSERT_EQ(g.checks.size(), 1u);
  EXPECT_FALSE(g.checks[0].passed) << "2.92 % is more than 10 % above 2.647 %";
  EXPECT_TRUE(check_drift({{"lego", 2.90}}, std::nullopt, &b, "trail").passed());
}

TEST(RegressionGate, MalformedBaselineNamesTheLine) {
  try {
    parse_baseline("sequences:\n  demo:\n    lego: {drift_pct: 2.0, tolerence_pct: 1}\n", "b.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("tolerence_pct"), std::string::npos);
  }
  EXPECT_THROW(parse_baseline("sequences:\n  demo:\n    lego: {drift_pct: x}\n", "b"), Error);
  EXPECT_THROW(parse_baseline("just text", "b"), Error);
}

// Issue 22: a map or list used as a key made yaml-cpp throw its own exception (exit 1), and
// .nan passed as a figure; each is an input Error at its line.
TEST(RegressionGate, KeysThatAreNotNamesAndNonFiniteFiguresAreErrorsAtTheirLine) {
  const std::pair<const char*, std::int64_t> cases[] = {
      {"sequences:\n  ? {a: b}\n  : {lego: {drift_pct: 1, tolerance_pct: 1}}\n", 2},
      {"sequences:\n  demo:\n    ? [lego]\n    : {drift_pct: 1, tolerance_pct: 1}\n", 3},
      {"sequences:\n  demo:\n    lego: { {a: b}: 1, drift_pct: 1, tolerance_pct: 1}\n", 3},
      {"sequences:\n  demo:\n    lego: {drift_pct: .nan, tolerance_pct: 1}\n", 3},
      {"sequences:\n  demo:\n    lego:\n      drift_pct: 1\n      tolerance_pct: .inf\n", 5},
  };
  for (const auto& [text, line] : cases) {
    try {
      parse_baseline(text, "b.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::kInput) << text;
      EXPECT_EQ(e.where().file, "b.yaml") << text;
      EXPECT_EQ(e.where().line, line) << text << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an input Error: " << e.what() << " for " << text;
    }
  }
}

}  // namespace
}  // namespace lidar_slam
