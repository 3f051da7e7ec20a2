// The sweep file (config/sweep.h): axes, their values, the runs' points, values set by path.
#include "wpg/config/sweep.h"

#include <gtest/gtest.h>

#include <string>

namespace wpg::config {
namespace {

const std::string kRoot = WPG_SOURCE_DIR;

std::string sweepText(const std::string& axes) {
  return "format: wpg-sweep 1\nname: t\nscenario: " + kRoot + "/sweeps/base/push_flat.yaml\naxes:\n" + axes;
}

void expectError(const std::string& axes, const std::string& fragment) {
  try {
    parseSweep(sweepText(axes), "s.yaml", kRoot);
    FAIL() << "no error for " << axes;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// The shipped example: two axes, 12 runs, the last axis fastest; ranges include both ends.
TEST(SweepYaml, TheShippedLateralPushSweep) {
  const Sweep s = loadSweep(kRoot + "/sweeps/lateral_push.yaml");
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.runs(), 12u);
  EXPECT_EQ(s.until, 6.0);
  EXPECT_EQ(s.point(0), (std::vector<std::string>{"cubic", "0"}));
  EXPECT_EQ(s.point(1), (std::vector<std::string>{"cubic", "30"}));
  EXPECT_EQ(s.point(11), (std::vector<std::string>{"quintic", "150"}));
  EXPECT_EQ(s.scenario, kRoot + "/sweeps/base/push_flat.yaml");
}

// Seeded random values: within [min, max), the same for the same seed, others for another.
TEST(SweepYaml, RandomAxesAreSeeded) {
  const std::string axis =
      "  - {name: t, file: scenario, path: 'disturbances.pushes[0].t', "
      "random: {min: 1.2, max: 2.0, count: 20, seed: SEED}}\n";
  auto values = [&](const std::string& seed) {
    std::string a = axis;
    a.replace(a.find("SEED"), 4, seed);
    return parseSweep(sweepText(a), "s.yaml", kRoot).axes[0].values;
  };
  const auto a = values("3"), b = values("3"), c = values("4");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (const std::string& v : a) {
    EXPECT_GE(std::stod(v), 1.2);
    EXPECT_LT(std::stod(v), 2.0);
  }
}

// A value set by path: nested maps and lists; the rest of the document unchanged; a path that
// leads nowhere or to a list is an error naming it.
TEST(SweepYaml, WithValueSetsOneScalar) {
  const std::string text = "a: {b: [1, 2, {c: 3}]}\nd: x\n";
  EXPECT_EQ(withValue(text, "a.b[2].c", "7.5", "f.yaml"), withValue("a: {b: [1, 2, {c: 7.5}]}\nd: x\n", "d", "x", "f"));
  EXPECT_NE(withValue(text, "d", "y", "f.yaml").find("d: y"), std::string::npos);
  for (const char* bad : {"a.e", "a.b[5]", "a.b", "a.b[x]", "a.b[1"}) {
    EXPECT_THROW(withValue(text, bad, "1", "f.yaml"), ConfigError) << bad;
  }
}

// [*] sets every item of a list; `paths` scales the value per path (a platform's height).
TEST(SweepYaml, WildcardsAndScaledPaths) {
  EXPECT_EQ(withValue("s: [{d: 1}, {d: 2}]\n", "s[*].d", "0.7", "f"),
            withValue("s: [{d: 0.7}, {d: 0.7}]\n", "s[0].d", "0.7", "f"));
  const Sweep s =
      parseSweep(sweepText("  - {name: h, file: scenario, paths: {'steps[4].x': 2.0, 'steps[*].duration': 1}, "
                           "values: [0.5, 1.25]}\n"),
                 "s.yaml", kRoot);
  ASSERT_EQ(s.axes[0].paths.size(), 2u);
  EXPECT_EQ(s.axes[0].valueFor(0, "1.25"), "2.5");
  EXPECT_EQ(s.axes[0].valueFor(1, "1.25"), "1.25");
  expectError("  - {name: h, file: scenario, paths: {'steps[0].x': 2.0}, values: [tall]}\n", "is no number");
  expectError("  - {name: h, file: scenario, path: step_height, paths: {step_height: 1}, values: [1]}\n",
              "expected path (one value) or paths");
  // [factor, offset]: value * factor + offset (a box of constant size whose top is at the value).
  const Sweep top =
      parseSweep(sweepText("  - {name: h, file: scenario, paths: {'steps[4].x': [1, -0.15], 'steps[3].x': [0, 0.3]}, "
                           "values: [0, 0.125]}\n"),
                 "s.yaml", kRoot);
  EXPECT_EQ(std::stod(top.axes[0].valueFor(0, "0.125")), 0.125 - 0.15);
  EXPECT_EQ(std::stod(top.axes[0].valueFor(0, "0")), -0.15);
  EXPECT_EQ(std::stod(top.axes[0].valueFor(1, "0.125")), 0.3);
  expectError("  - {name: h, file: scenario, paths: {'steps[0].x': [1, 2, 3]}, values: [1]}\n",
              "expected a factor or [factor, offset]");
  expectError("  - {name: h, file: scenario, paths: {'steps[0].x': [1, 0.1]}, values: [tall]}\n", "is no number");
}

TEST(SweepYaml, BadAxesAreNamed) {
  expectError("  - {name: x, file: scenario, path: 'disturbances.pushes[3].t', values: [1]}\n", "no item 3");
  expectError("  - {name: x, file: robot, path: m_t, values: [1]}\n", "axes[0].file");
  expectError("  - {name: x, file: scenario, path: step_height, values: [1], range: {from: 0, to: 1, count: 2}}\n",
              "exactly one of");
  expectError(
      "  - {name: x, file: scenario, path: step_height, values: [0.02]}\n"
      "  - {name: x, collocation: [cubic]}\n",
      "a second axis named 'x'");
  expectError("  - {name: x, collocation: [septic]}\n", "expected one of cubic, quintic");
  expectError("  - {name: x, file: model_error, path: a, values: [1]}\n", "no model_error file");
  expectError("  - {name: x, file: scenario, path: step_height, range: {from: 0, to: 1, count: 1}}\n", "count");
}

// A method axis (issue 31): methods by name, checked when loaded; it sets the collocation too, so
// it does not go with a collocation axis; the shipped study sweep has method x latency x seed.
TEST(SweepYaml, AMethodAxisNamesKnownMethods) {
  const Sweep s = parseSweep(sweepText("  - {name: method, method: [paper-old, paper-new]}\n"), "s.yaml", kRoot);
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_TRUE(s.axes[0].method);
  EXPECT_TRUE(s.axes[0].file.empty());
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"paper-old", "paper-new"}));
  expectError("  - {name: method, method: [paper-older]}\n", "unknown method 'paper-older' (expected paper-old,");
  expectError("  - {name: method, method: []}\n", "expected at least one of paper-old");
  expectError("  - {name: m, method: [wpg]}\n  - {name: c, collocation: [cubic]}\n",
              "a second collocation or method axis");
  const Sweep study = loadSweep(kRoot + "/sweeps/paper_latency.yaml");
  EXPECT_EQ(study.runs(), 2u * 5u * 8u);
}

}  // namespace
}  // namespace wpg::config
