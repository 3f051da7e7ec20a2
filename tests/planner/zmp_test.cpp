#include "wpg/planner/zmp.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "planner/scenario_fixtures.h"
#include "planner/spline_checks.h"
#include "wpg/error.h"
#include "wpg/planner/foot_motion.h"

namespace wpg::planner {
namespace {

using V = Eigen::Vector2d;

TEST(GrahamScan, HullOfASquareWithInnerAndCollinearPoints) {
  const Polygon hull = grahamScan({V(1, 1), V(0, 0), V(0.5, 0.5), V(1, 0), V(0, 1), V(0.5, 0), V(1, 0.5), V(0, 0)});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], V(0, 0));  // lowest, then leftmost
  EXPECT_EQ(hull[1], V(1, 0));  // counter-clockwise
  EXPECT_EQ(hull[2], V(1, 1));
  EXPECT_EQ(hull[3], V(0, 1));
  EXPECT_DOUBLE_EQ(polygonArea(hull), 1.0);
  EXPECT_TRUE(polygonCentroid(hull).isApprox(V(0.5, 0.5)));
  EXPECT_THROW(grahamScan({V(0, 0), V(1, 1), V(2, 2)}), InvalidArgumentError);
}

TEST(GrahamScan, RandomPointsAreAllInsideTheirHull) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int draw = 0; draw < 50; ++draw) {
    std::vector<V> points(20);
    for (auto& p : points) p = V(u(rng), u(rng));
    const Polygon hull = grahamScan(points);
    EXPECT_GT(polygonArea(hull), 0.0);
    for (const auto& p : points) EXPECT_TRUE(polygonContains(hull, p, 1e-12));
    // Convex: every turn is to the left.
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const V a = hull[i], b = hull[(i + 1) % hull.size()], c = hull[(i + 2) % hull.size()];
      EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0);
    }
  }
}

TEST(Polygons, ShrinkCentroidAndClosestPoint) {
  const Polygon sole = solePolygon({Eigen::Vector3d(1.0, 2.0, 0.0), 0.0}, {0.276, 0.16, 0.196, 0.07});
  EXPECT_NEAR(polygonArea(sole), 0.276 * 0.16, 1e-15);
  const Polygon shrunk = shrinkPolygon(sole, 0.01);
  EXPECT_NEAR(polygonArea(shrunk), 0.256 * 0.14, 1e-15);
  EXPECT_TRUE(polygonCentroid(shrunk).isApprox(V(1.0, 2.0), 1e-14));
  EXPECT_THROW(shrinkPolygon(sole, 0.08), InvalidArgumentError);
  EXPECT_TRUE(closestPointInPolygon(shrunk, V(1.0, 3.0)).isApprox(V(1.0, 2.07), 1e-14));
  EXPECT_EQ(closestPointInPolygon(shrunk, V(1.01, 2.01)), V(1.01, 2.01));
  // A triangle's centroid is the mean of its corners.
  EXPECT_TRUE(polygonCentroid(grahamScan({V(0, 0), V(3, 0), V(0, 3)})).isApprox(V(1, 1), 1e-15));
}

TEST(ShortestConnection, VertexToEdgeAndParallelEdges) {
  const Polygon unit = grahamScan({V(0, 0), V(1, 0), V(1, 1), V(0, 1)});
  // A diamond whose lowest corner is above the square's top edge.
  const Polygon diamond = grahamScan({V(0.3, 1.5), V(0.8, 2.0), V(0.3, 2.5), V(-0.2, 2.0)});
  Connection c = shortestConnection(unit, diamond);
  EXPECT_NEAR(c.distance, 0.5, 1e-15);
  EXPECT_TRUE(c.onA.isApprox(V(0.3, 1.0)));
  EXPECT_TRUE(c.onB.isApprox(V(0.3, 1.5)));
  // Parallel closest edges overlapping on x in [0.5, 1]: the mean connection is at x = 0.75.
  const Polygon shifted = grahamScan({V(0.5, 1.2), V(2.0, 1.2), V(2.0, 2.0), V(0.5, 2.0)});
  c = shortestConnection(unit, shifted);
  EXPECT_NEAR(c.distance, 0.2, 1e-15);
  EXPECT_TRUE(c.onA.isApprox(V(0.75, 1.0)));
  EXPECT_TRUE(c.onB.isApprox(V(0.75, 1.2)));
  // Overlapping: the centroid of the intersection [0.5, 1] x [0.5, 1].
  c = shortestConnection(unit, grahamScan({V(0.5, 0.5), V(2, 0.5), V(2, 2), V(0.5, 2)}));
  EXPECT_EQ(c.distance, 0.0);
  EXPECT_TRUE(c.onA.isApprox(V(0.75, 0.75)));
  EXPECT_EQ(c.onA, c.onB);
}

TEST(PlanZmp, SeededRandomSequencesStayInsideTheSupportPolygon) {
  const RobotParameters robot = testing::lolaParameters();
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Scenario s = testing::randomScenario(seed, 14);
    const FootMotion feet = planFootMotion(s, robot);
    const ZmpPlan zmp = planZmp(s, feet, robot);
    ASSERT_EQ(zmp.supportPolygons.size(), feet.phases.size());
    for (std::size_t k = 0; k < feet.phases.size(); ++k) {
      const SupportPhase& phase = feet.phases[k];
      for (int j = 0; j <= 50; ++j) {
        const double t = phase.start + (phase.end - phase.start) * j / 50.0;
        const Eigen::Vector3d p = zmp.position(t);
        ASSERT_TRUE(polygonContains(zmp.supportPolygons[k], p.head<2>(), 1e-9))
            << "seed " << seed << ", phase " << k << ", t = " << t << " s, ZMP (" << p.x() << ", " << p.y() << ")";
      }
    }
    // C0 everywhere; linear (no acceleration) inside the middle segments.
    for (const PiecewisePolynomial* f : {&zmp.x, &zmp.y, &zmp.z}) {
      EXPECT_LT(testing::maxJump(*f, 0), 1e-12);
      for (std::size_t i = 1; i + 1 < f->segmentCount(); ++i) EXPECT_EQ(f->segment(i).evaluate(0.0, 2), 0.0);
    }
    // Standing still at both ends: centroid of the double support, zero velocity and acceleration.
    for (double t : {0.0, feet.endTime}) {
      for (int d = 1; d <= 2; ++d) {
        EXPECT_NEAR(zmp.x.evaluate(t, d), 0.0, 1e-12);
        EXPECT_NEAR(zmp.y.evaluate(t, d), 0.0, 1e-12);
      }
    }
    EXPECT_TRUE(zmp.position(0.0).head<2>().isApprox(polygonCentroid(zmp.supportPolygons.front()), 1e-12));
    EXPECT_TRUE(zmp.position(feet.endTime).head<2>().isApprox(polygonCentroid(zmp.supportPolygons.back()), 1e-12));
  }
}

TEST(PlanZmp, StraightWalkCrossesBetweenTheFeetAlongTheShortestConnection) {
  // Feet 0.2 m apart, 0.3 m steps: the SS polygons (shrunk by 1 cm) of neighbouring steps are
  // 0.06 m apart sideways with parallel inner edges overlapping over 0.256 - 0.15 = 0.106 m on x.
  const RobotParameters robot = testing::lolaParameters();
  const Scenario s = testing::straightWalk({{Side::kRight, Eigen::Vector3d(0.15, -0.1, 0.0)},
                                            {Side::kLeft, Eigen::Vector3d(0.45, 0.1, 0.0)},
                                            {Side::kRight, Eigen::Vector3d(0.45, -0.1, 0.0)}});
  const FootMotion feet = planFootMotion(s, robot);
  const ZmpPlan zmp = planZmp(s, feet, robot);
  // End of SS_0 (stance left at x = 0) and start of SS_1 (stance right at x = 0.15):
  // overlap of x in [0.15 - 0.128, 0 + 0.128] = [0.022, 0.128], mean x = 0.075.
  const Eigen::Vector3d e0 = zmp.position(feet.phases[1].end), s1 = zmp.position(feet.phases[3].start);
  EXPECT_NEAR(e0.x(), 0.075, 1e-12);
  EXPECT_NEAR(e0.y(), 0.1 - 0.07, 1e-12);
  EXPECT_NEAR(s1.x(), 0.075, 1e-12);
  EXPECT_NEAR(s1.y(), -0.1 + 0.07, 1e-12);
  EXPECT_NEAR(zmp.position(0.0).x(), 0.0, 1e-12);
  EXPECT_NEAR(zmp.position(0.0).y(), 0.0, 1e-12);
}

// The boundary shapes: peak 1 at 60 % of the first segment (40 % of the last), b, b', b'' zero at
// the standing ends, b and b' at the inner ends of their segments, zero elsewhere; the shift moves
// x and y by amplitude * shape and leaves z alone.
// A replan's ZMP: the remainder of a walk from the start of step k (both feet standing on their
// footholds there), started at the old ZMP at t_r, in motion. Stage 1 of the remainder is the old
// foot motion shifted by t_r (1e-9 m). The ZMP starts exactly at the old one, and from the first
// single support on it is the old ZMP shifted by t_r (1e-9 m): the same control points, the first
// support's start found from the foot about to swing, as in the old plan.
TEST(PlanZmp, AReplanFromAStepBoundaryContinuesTheOldZmp) {
  const RobotParameters robot = testing::lolaParameters();
  const Scenario s = testing::randomScenario(5, 10);
  const FootMotion feet = planFootMotion(s, robot);
  const ZmpPlan zmp = planZmp(s, feet, robot);
  const std::size_t k = 4;
  Scenario rest = s;
  rest.steps.assign(s.steps.begin() + static_cast<long>(k), s.steps.end());
  rest.initialDoubleSupport = 0.0;
  for (std::size_t i = 0; i < k; ++i)
    (s.steps[i].side == Side::kLeft ? rest.startLeft : rest.startRight) = s.steps[i].target;
  const FootMotion restFeet = planFootMotion(rest, robot);
  const double t_r = feet.stepTimes[k];
  ASSERT_NEAR(restFeet.endTime + t_r, feet.endTime, 1e-9) << "Stage 1 of the remainder lasts as long";
  for (double t = 0.0; t <= restFeet.endTime; t += 0.01) {
    for (int side = 0; side < 2; ++side) {
      const FootTrajectory& a = side == 0 ? restFeet.left : restFeet.right;
      const FootTrajectory& b = side == 0 ? feet.left : feet.right;
      ASSERT_NEAR((a.position(t) - b.position(t + t_r)).norm(), 0.0, 1e-9) << "Stage 1 too: t " << t;
    }
  }
  const ZmpPlan again = planZmp(rest, restFeet, robot, ZmpStart{zmp.position(t_r), zmp.velocity(t_r + 1e-9)});
  EXPECT_NEAR((again.position(0.0) - zmp.position(t_r)).norm(), 0.0, 1e-12);
  const double firstSingle = restFeet.phases[1].start;
  for (double t = firstSingle; t <= restFeet.endTime; t += 0.01) {
    ASSERT_NEAR((again.position(t) - zmp.position(t + t_r)).norm(), 0.0, 1e-9) << "t " << t;
  }
  // In motion: linear up to the first single support (the old velocity is the chord's), no cubic at rest.
  EXPECT_NEAR(again.x.evaluate(0.5 * firstSingle, 2), 0.0, 1e-9);
  EXPECT_NEAR((again.position(0.5 * firstSingle) - zmp.position(0.5 * firstSingle + t_r)).norm(), 0.0, 1e-9);
  // Another velocity: C1 at the splice, the same point at the first single support's start.
  const Eigen::Vector3d v(0.3, -0.2, 0.0);
  const ZmpPlan turned = planZmp(rest, restFeet, robot, ZmpStart{zmp.position(t_r), v});
  EXPECT_NEAR((turned.velocity(0.0) - v).norm(), 0.0, 1e-12);
  EXPECT_NEAR((turned.position(firstSingle) - again.position(firstSingle)).norm(), 0.0, 1e-12);
  EXPECT_THROW(planZmp(rest, restFeet, robot, ZmpStart{Eigen::Vector3d(std::nan(""), 0.0, 0.0), v}),
               InvalidArgumentError);
}

TEST(ZmpBoundaryShapes, VanishWhereTheyMustAndPeakAtOne) {
  const RobotParameters robot = testing::lolaParameters();
  const Scenario scenario = testing::randomScenario(4, 6);
  const FootMotion feet = planFootMotion(scenario, robot);
  const ZmpPlan plan = planZmp(scenario, feet, robot);
  const std::array<PiecewisePolynomial, 2> b = zmpBoundaryShapes(plan);
  const std::vector<double>& c = plan.controlTimes;
  const std::size_t n = c.size() - 1;
  EXPECT_NEAR(b[0].evaluate(c[0] + 0.6 * (c[1] - c[0])), 1.0, 1e-12);
  EXPECT_NEAR(b[1].evaluate(c[n - 1] + 0.4 * (c[n] - c[n - 1])), 1.0, 1e-12);
  for (int d = 0; d <= 2; ++d) {
    EXPECT_NEAR(b[0].evaluate(c[0], d), 0.0, 1e-9) << d;
    EXPECT_NEAR(b[1].evaluate(c[n], d), 0.0, 1e-9) << d;
  }
  for (int d = 0; d <= 1; ++d) {
    EXPECT_NEAR(b[0].evaluate(c[1], d), 0.0, 1e-9) << d;
    EXPECT_NEAR(b[1].evaluate(c[n - 1], d), 0.0, 1e-9) << d;
  }
  for (double t = c[1]; t <= c[n - 1]; t += 0.01) EXPECT_EQ(b[0].evaluate(t) + b[1].evaluate(t), 0.0) << t;
  ZmpPlan shifted = plan;
  shiftZmpAtBoundaries(shifted, {0.01, -0.02}, {0.03, 0.04});
  for (double t = 0.0; t <= feet.endTime; t += 0.01) {
    EXPECT_NEAR(shifted.x.evaluate(t), plan.x.evaluate(t) + 0.01 * b[0].evaluate(t) + 0.03 * b[1].evaluate(t), 1e-12);
    EXPECT_NEAR(shifted.y.evaluate(t), plan.y.evaluate(t) - 0.02 * b[0].evaluate(t) + 0.04 * b[1].evaluate(t), 1e-12);
    EXPECT_EQ(shifted.z.evaluate(t), plan.z.evaluate(t));
  }
}

}  // namespace
}  // namespace wpg::planner
