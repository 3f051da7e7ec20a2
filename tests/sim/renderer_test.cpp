// Headless rendering in the test suite (the default GL backend, no display): the frame has the
// asked size, is not blank, shows the robot where it stands, and is the same every time; a process
// renders with one backend. (Both backends against each other: tests/cli/gl_backends_test.sh.)
#include "wpg/sim/renderer.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

namespace wpg::sim {
namespace {

const std::string kModel = std::string(WPG_SOURCE_DIR) + "/models/lola/lola.xml";
constexpr int kWidth = 320, kHeight = 240;

/// A fixed side view of the origin (one foothold there frames the camera), no overlays.
RenderSettings sideView() {
  RenderSettings s;
  s.width = kWidth;
  s.height = kHeight;
  s.camera = CameraView::kSide;
  s.overlays = {false, false, false, false, false, false, false, false};
  return s;
}

OverlayPlan originPlan() {
  OverlayPlan plan;
  plan.footholds.push_back({});
  return plan;
}

/// Mean and standard deviation of the grey value (0..255) over a pixel rectangle.
struct Statistics {
  double mean = 0.0, deviation = 0.0;
};
Statistics statistics(const std::vector<unsigned char>& rgb, int x0, int y0, int x1, int y1) {
  double sum = 0.0, squares = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = &rgb[3 * (static_cast<std::size_t>(y) * kWidth + x)];
      const double grey = (p[0] + p[1] + p[2]) / 3.0;
      sum += grey;
      squares += grey * grey;
      ++n;
    }
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean))};
}

/// Mean absolute difference per channel (0..255) of two frames over a rectangle.
double difference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int x0, int y0, int x1,
                  int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * kWidth + x) + c;
        sum += std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
        ++n;
      }
    }
  }
  return sum / n;
}

TEST(OffscreenRenderer, FrameHasTheSizeIsNotBlankAndShowsTheRobot) {
  Simulation withRobot(kModel, {});
  OffscreenRenderer renderer(withRobot, sideView(), originPlan());
  const std::vector<unsigned char> robot = renderer.render(withRobot, nullptr, 0.0);
  ASSERT_EQ(robot.size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
  EXPECT_GT(statistics(robot, 0, 0, kWidth, kHeight).deviation, 10.0) << "grey levels: a blank frame has none";

  // The same view with the robot 100 m away: the background alone.
  Simulation empty(kModel, {});
  empty.translateRobot({100.0, 0.0, 0.0});
  const std::vector<unsigned char> background = renderer.render(empty, nullptr, 0.0);
  // Where the robot stands (a column in the middle of the frame, where the camera looks) the
  // pixels change a lot; in the left and right sixths, away from it, they do not.
  const double centre =
      difference(robot, background, 45 * kWidth / 100, kHeight / 5, 55 * kWidth / 100, 3 * kHeight / 4);
  const double left = difference(robot, background, 0, 0, kWidth / 6, kHeight);
  const double right = difference(robot, background, 5 * kWidth / 6, 0, kWidth, kHeight);
  EXPECT_GT(centre, 20.0) << "mean |difference| per channel where the robot stands";
  EXPECT_LT(left, 1.0);
  EXPECT_LT(right, 1.0);
  RecordProperty("centre_difference", std::to_string(centre));
}

TEST(OffscreenRenderer, IsDeterministic) {
  Simulation sim(kModel, {});
  for (int k = 0; k < 200; ++k) sim.step();
  RenderSettings settings = sideView();
  settings.camera = CameraView::kTrack;
  settings.overlays = {};
  OffscreenRenderer first(sim, settings, originPlan());
  const std::vector<unsigned char> a = first.render(sim, nullptr, 0.2);
  const std::vector<unsigned char> b = first.render(sim, nullptr, 0.2);
  EXPECT_EQ(a, b) << "same renderer, same state";
  OffscreenRenderer second(sim, settings, originPlan());
  EXPECT_EQ(a, second.render(sim, nullptr, 0.2)) << "a second renderer";
}

TEST(OffscreenRenderer, FrameLargerThanTheBufferIsAClearError) {
  Simulation sim(kModel, {});
  RenderSettings settings = sideView();
  settings.width = sim.model().vis.global.offwidth + 2;
  try {
    OffscreenRenderer renderer(sim, settings, originPlan());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--offscreen"), std::string::npos) << e.what();
  }
  settings.offscreenWidth = settings.width;
  settings.offscreenHeight = settings.height;
  settings.height = 64;
  OffscreenRenderer raised(sim, settings, originPlan());
  EXPECT_EQ(raised.render(sim, nullptr, 0.0).size(), static_cast<std::size_t>(settings.width) * 64 * 3);
}

// MuJoCo binds its GL functions to the first backend a process renders with: asking for the other
// one afterwards is a clear error, not calls into the wrong library.
TEST(OffscreenRenderer, TheOtherBackendInTheSameProcessIsAClearError) {
  Simulation sim(kModel, {});
  OffscreenRenderer first(sim, sideView(), originPlan());
  const GlBackend used = first.glChoice().backend;
  RenderSettings other = sideView();
  other.gl = used == GlBackend::kEgl ? GlBackend::kOsmesa : GlBackend::kEgl;
  try {
    OffscreenRenderer second(sim, other, originPlan());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::string("already renders with ") + glBackendName(used)), std::string::npos)
        << e.what();
  }
  RenderSettings same = sideView();
  same.gl = used;
  OffscreenRenderer third(sim, same, originPlan());  // the same backend again is fine
  EXPECT_EQ(third.render(sim, nullptr, 0.0).size(), static_cast<std::size_t>(kWidth) * kHeight * 3);
}

// The `ground` overlay draws a sole where the controller believes each standing foot's ground
// (magenta, about its planned place): with a sample whose left foot stands and a belief 5 cm above
// the floor the frame differs from the one without it, and only in that overlay's colour.
TEST(OffscreenRenderer, TheBelievedGroundIsDrawnUnderAStandingFoot) {
  Simulation sim(kModel, {});
  RenderSettings settings = sideView();
  settings.overlays.ground = true;
  OverlayPlan plan = originPlan();
  plan.foot.length = 0.276, plan.foot.width = 0.16;  // LOLA's sole
  OffscreenRenderer renderer(sim, settings, plan);
  planner::PatternSample sample;
  sample.left.inContact = true;
  sample.left.motion.position = Eigen::Vector3d(0.0, 0.1, 0.0);
  sample.right.motion.position = Eigen::Vector3d(0.0, -0.1, 0.3);  // in the air: not drawn
  const std::array<double, 2> ground = {0.05, 0.05};
  const std::vector<unsigned char> without = renderer.render(sim, &sample, 0.0);
  const std::vector<unsigned char> with = renderer.render(sim, &sample, 0.0, &ground);
  int changed = 0, magenta = 0;
  for (std::size_t i = 0; i + 2 < with.size(); i += 3) {
    if (with[i] == without[i] && with[i + 1] == without[i + 1] && with[i + 2] == without[i + 2]) continue;
    ++changed;
    if (with[i] > 120 && with[i + 2] > 120 && with[i + 1] < 80) ++magenta;
  }
  EXPECT_GT(changed, 20) << "pixels";
  EXPECT_GT(magenta, changed / 2) << "of the changed pixels";
}

}  // namespace
}  // namespace wpg::sim
