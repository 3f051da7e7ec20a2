#pragma once
// Stage 2 of the paper: the ZMP reference path.
//
// Support polygons (SP) are convex hulls of the contact points (Graham's scan), shrunk by the
// ZMP safety margin, in the horizontal plane (contact points are projected onto it, as in the
// paper). Single support: the stance sole. Double support: the hull of both soles on their
// footholds (during toe-off the rear foot touches with its toe segment only; the ZMP path of a
// double support lies in the front part of the rear sole and the hull stays a valid bound).
//
// Control points at the phase boundaries (Fig. 5): the first and the last are the centroids of
// the first and the last double-support SP; between two single-support phases the ZMP travels
// along the shortest connection of their SPs (the mean of all shortest connections when the
// closest edges are parallel). The first single support starts at the point of its SP closest to
// the first control point, the last one ends at the point closest to the last control point.
// Between control points the ZMP moves linearly in time, except in the first and the last
// segment: cubic, with zero ZMP velocity and acceleration at the first and last control point.
// z_ZMP is the height of the foothold(s) under the control point, linear in between.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "wpg/planner/foot_motion.h"
#include "wpg/planner/piecewise_polynomial.h"
#include "wpg/planner/robot_parameters.h"
#include "wpg/planner/scenario.h"

namespace wpg::planner {

/// A convex polygon, vertices counter-clockwise, no three collinear.
using Polygon = std::vector<Eigen::Vector2d>;

/// The convex hull of `points` by Graham's scan (Cormen et al., paper [32]), counter-clockwise
/// from the lowest (then leftmost) point; collinear and duplicate points are dropped. Requires
/// at least three points not all on one line (InvalidArgumentError).
Polygon grahamScan(std::vector<Eigen::Vector2d> points);

/// Signed area [m^2] (positive for counter-clockwise) and area centroid [m].
double polygonArea(const Polygon& polygon);
Eigen::Vector2d polygonCentroid(const Polygon& polygon);

/// The polygon with every edge moved inwards by `margin` [m] >= 0. InvalidArgumentError if
/// nothing of it is left.
Polygon shrinkPolygon(const Polygon& polygon, double margin);

/// Whether `point` lies inside `polygon` or within `tolerance` [m] of it.
bool polygonContains(const Polygon& polygon, const Eigen::Vector2d& point, double tolerance = 0.0);

/// The point of `polygon` (boundary or inside) closest to `point`.
Eigen::Vector2d closestPointInPolygon(const Polygon& polygon, const Eigen::Vector2d& point);

/// The shortest connection between two disjoint convex polygons: onA in a, onB in b, at the
/// least distance; when the closest edges are parallel, the mean of the set of shortest
/// connections. For overlapping polygons (the same stance foot in two single supports in a row)
/// both ends are the centroid of the intersection and the distance is 0.
struct Connection {
  Eigen::Vector2d onA, onB;
  double distance = 0.0;
};
Connection shortestConnection(const Polygon& a, const Polygon& b);

/// The sole rectangle of a flat foot at `pose`.
Polygon solePolygon(const FootPose& pose, const FootGeometry& foot);

struct ZmpPlan {
  PiecewisePolynomial x, y, z;                 ///< ZMP reference [m], C0
  std::vector<double> controlTimes;            ///< [s], at the phase boundaries
  std::vector<Eigen::Vector3d> controlPoints;  ///< [m]
  std::vector<Polygon> supportPolygons;        ///< one per FootMotion phase, shrunk by the margin

  Eigen::Vector3d position(double t) const { return {x.evaluate(t), y.evaluate(t), z.evaluate(t)}; }
  Eigen::Vector3d velocity(double t) const { return {x.evaluate(t, 1), y.evaluate(t, 1), z.evaluate(t, 1)}; }
};

/// A replan's splice: the old plan's ZMP at its splice time and its velocity just after [m, m/s].
struct ZmpStart {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/// Stage 2: the ZMP reference for the foot motion of Stage 1. It starts at the first double
/// support's centroid, at rest (a cubic first segment with zero velocity and acceleration); with
/// `start` (a replan's splice) at the old plan's ZMP instead, in motion: the first segment is the
/// cubic Hermite from its position and velocity to the first single support's start, arriving
/// with the chord's slope (linear, as between any two control points, when the old velocity is
/// the chord's). The ZMP is C1 at the splice: a kink there would ask the torso for a jump of its
/// third derivative, which the clamped start of the quintic collocation cannot give.
ZmpPlan planZmp(const Scenario& scenario, const FootMotion& feet, const RobotParameters& robot,
                const std::optional<ZmpStart>& start = std::nullopt);

/// The shapes of the two boundary corrections of the ZMP, on the plan's control times. b_0 over
/// the first segment [c_0, c_1] (the first double support): b_0 = k s^3 (1 - s)^2,
/// s = (t - c_0) / (c_1 - c_0), k = 3125 / 108 (peak 1 at s = 0.6); b_n over the last segment,
/// mirrored; both zero elsewhere. b, b', b'' vanish at the standing ends (t_0, t_n), b and b' at
/// c_1 and c_{n-1}. Stage 4 chooses their amplitudes (collocateHorizontal).
/// With `movingStart` (a replan's), b_0 = k s (1 - s)^2, k = 27 / 4 (peak 1 at s = 1/3) instead:
/// zero at the splice but not its slope, so that the correction can set the ZMP's velocity there to
/// the one the torso's clamped start calls for; b and b' still vanish at c_1.
std::array<PiecewisePolynomial, 2> zmpBoundaryShapes(const ZmpPlan& plan, bool movingStart = false);

/// Moves the ZMP by start * b_0(t) + end * b_n(t) [m] in x and y (zmpBoundaryShapes); z, the
/// control points and the support polygons are unchanged.
void shiftZmpAtBoundaries(ZmpPlan& plan, const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                          bool movingStart = false);

}  // namespace wpg::planner
