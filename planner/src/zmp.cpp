#include "wpg/planner/zmp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "wpg/error.h"

namespace wpg::planner {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The point of segment [a, b] closest to p.
Eigen::Vector2d closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double lengthSquared = d.squaredNorm();
  const double u = lengthSquared > 0.0 ? std::clamp((p - a).dot(d) / lengthSquared, 0.0, 1.0) : 0.0;
  return a + u * d;
}

/// Whether a separating axis (an edge normal of either polygon) exists.
bool separated(const Polygon& a, const Polygon& b) {
  for (const Polygon* shape : {&a, &b}) {
    const Polygon& s = *shape;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Eigen::Vector2d edge = s[(i + 1) % s.size()] - s[i];
      const Eigen::Vector2d normal(-edge.y(), edge.x());
      double aMin = INFINITY, aMax = -INFINITY, bMin = INFINITY, bMax = -INFINITY;
      for (const auto& v : a) aMin = std::min(aMin, normal.dot(v)), aMax = std::max(aMax, normal.dot(v));
      for (const auto& v : b) bMin = std::min(bMin, normal.dot(v)), bMax = std::max(bMax, normal.dot(v));
      if (aMax < bMin || bMax < aMin) return true;
    }
  }
  return false;
}

/// Linear between the control points; the last segment a cubic at rest at its end; the first a
/// cubic at rest at its start, or with `startSlope` the cubic Hermite from (v_0, startSlope) to
/// (v_1, the chord's slope): linear when startSlope is the chord's.
PiecewisePolynomial linearPieces(const std::vector<double>& t, const std::vector<double>& v, const double* startSlope) {
  std::vector<Polynomial> segments;
  const std::size_t n = t.size() - 1;
  segments.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = t[i + 1] - t[i], dv = v[i + 1] - v[i];
    if (i == 0 && startSlope && n > 1) {
      const double s0 = *startSlope, s1 = dv / h;
      segments.emplace_back(Polynomial::Coefficients{v[0], s0, (3.0 * dv / h - 2.0 * s0 - s1) / h,
                                                     (s0 + s1 - 2.0 * dv / h) / (h * h), 0.0, 0.0});
    } else if (i == 0 && !startSlope) {
      // Cubic with zero velocity and acceleration at the first control point.
      segments.emplace_back(Polynomial::Coefficients{v[0], 0.0, 0.0, dv / (h * h * h), 0.0, 0.0});
    } else if (i + 1 == n) {
      // Cubic with zero velocity and acceleration at the last control point:
      // v_n - dv (1 - tau/h)^3.
      segments.emplace_back(
          Polynomial::Coefficients{v[i], 3.0 * dv / h, -3.0 * dv / (h * h), dv / (h * h * h), 0.0, 0.0});
    } else {
      segments.emplace_back(Polynomial::Coefficients{v[i], dv / h, 0.0, 0.0, 0.0, 0.0});
    }
  }
  return PiecewisePolynomial(t, std::move(segments));
}

/// `polygon` clipped by the half-planes of the edges of the convex `clip`, each moved inwards by
/// `margin` (Sutherland-Hodgman; robust when edges vanish). May return fewer than 3 points.
Polygon clipByEdges(const Polygon& polygon, const Polygon& clip, double margin) {
  // Each clip by a half-plane adds at most one vertex.
  Polygon result, clipped;
  result.reserve(polygon.size() + clip.size());
  clipped.reserve(polygon.size() + clip.size());
  result = polygon;
  for (std::size_t e = 0; e < clip.size() && !result.empty(); ++e) {
    const Eigen::Vector2d a = clip[e], edge = clip[(e + 1) % clip.size()] - a;
    const Eigen::Vector2d inward = Eigen::Vector2d(-edge.y(), edge.x()).normalized();
    auto inside = [&](const Eigen::Vector2d& p) { return inward.dot(p - a) - margin; };
    clipped.clear();
    for (std::size_t i = 0; i < result.size(); ++i) {
      const Eigen::Vector2d p = result[i], q = result[(i + 1) % result.size()];
      const double dp = inside(p), dq = inside(q);
      if (dp >= 0.0) clipped.push_back(p);
      if ((dp >= 0.0) != (dq >= 0.0)) clipped.push_back(p + dp / (dp - dq) * (q - p));
    }
    result.swap(clipped);
  }
  return result;
}

}  // namespace

Polygon grahamScan(std::vector<Eigen::Vector2d> points) {
  if (points.size() < 3) throw InvalidArgumentError("grahamScan: need at least three points");
  // Pivot: lowest y, then lowest x.
  auto pivotIt = std::min_element(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.y() < b.y() || (a.y() == b.y() && a.x() < b.x());
  });
  std::iter_swap(points.begin(), pivotIt);
  const Eigen::Vector2d pivot = points.front();
  // By polar angle about the pivot, nearer first on ties.
  std::sort(points.begin() + 1, points.end(), [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double c = cross(a - pivot, b - pivot);
    if (c != 0.0) return c > 0.0;
    return (a - pivot).squaredNorm() < (b - pivot).squaredNorm();
  });
  Polygon hull;
  hull.reserve(points.size());
  for (const auto& p : points) {
    if (!hull.empty() && (p - hull.back()).squaredNorm() == 0.0) continue;
    while (hull.size() >= 2 && cross(hull.back() - hull[hull.size() - 2], p - hull.back()) <= 0.0) hull.pop_back();
    hull.push_back(p);
  }
  if (hull.size() < 3) throw InvalidArgumentError("grahamScan: the points are all on one line");
  return hull;
}

double polygonArea(const Polygon& polygon) {
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * area;
}

Eigen::Vector2d polygonCentroid(const Polygon& polygon) {
  // Sum over the triangles (0, i, i+1), weighted by their areas.
  Eigen::Vector2d weighted = Eigen::Vector2d::Zero();
  double area = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const double a = 0.5 * cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0]);
    weighted += a * (polygon[0] + polygon[i] + polygon[i + 1]) / 3.0;
    area += a;
  }
  if (!(area > 0.0)) throw InvalidArgumentError("polygonCentroid: the polygon has no area");
  return weighted / area;
}

Polygon shrinkPolygon(const Polygon& polygon, double margin) {
  if (!(margin >= 0.0)) throw InvalidArgumentError("shrinkPolygon: the margin must be >= 0 m");
  const Polygon result = clipByEdges(polygon, polygon, margin);
  if (result.size() < 3 || !(polygonArea(result) > 1e-12)) {
    throw InvalidArgumentError("shrinkPolygon: nothing is left of the polygon with a margin of " +
                               std::to_string(margin) + " m");
  }
  return grahamScan(result);
}

bool polygonContains(const Polygon& polygon, const Eigen::Vector2d& point, double tolerance) {
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - polygon[i];
    if (cross(edge, point - polygon[i]) < -tolerance * edge.norm()) return false;
  }
  return true;
}

Eigen::Vector2d closestPointInPolygon(const Polygon& polygon, const Eigen::Vector2d& point) {
  if (polygonContains(polygon, point)) return point;
  Eigen::Vector2d best = polygon.front();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d c = closestOnSegment(polygon[i], polygon[(i + 1) % polygon.size()], point);
    if ((c - point).squaredNorm() < (best - point).squaredNorm()) best = c;
  }
  return best;
}

Connection shortestConnection(const Polygon& a, const Polygon& b) {
  if (!separated(a, b)) {
    // Overlapping support polygons (the same stance foot twice, or feet close together): the
    // connection degenerates to the centroid of their intersection.
    const Polygon common = clipByEdges(a, b, 0.0);
    if (common.size() < 3 || !(polygonArea(common) > 0.0)) {
      throw InvalidArgumentError("shortestConnection: the polygons touch without a common area");
    }
    const Eigen::Vector2d c = polygonCentroid(grahamScan(common));
    return {c, c, 0.0};
  }
  // Candidates: every vertex against every edge of the other polygon.
  std::vector<Connection> candidates;
  candidates.reserve(2 * a.size() * b.size());
  auto consider = [&](const Polygon& from, const Polygon& to, bool fromIsA) {
    for (const auto& v : from) {
      for (std::size_t i = 0; i < to.size(); ++i) {
        const Eigen::Vector2d c = closestOnSegment(to[i], to[(i + 1) % to.size()], v);
        candidates.push_back(fromIsA ? Connection{v, c, (c - v).norm()} : Connection{c, v, (c - v).norm()});
      }
    }
  };
  consider(a, b, true);
  consider(b, a, false);
  double least = INFINITY;
  for (const auto& c : candidates) least = std::min(least, c.distance);
  // All distinct shortest connections; more than one only for parallel closest edges, where
  // they are the two ends of the set and their mean is its mean.
  constexpr double kSame = 1e-12;  // m
  std::vector<Connection> shortest;
  for (const auto& c : candidates) {
    if (c.distance > least + kSame) continue;
    const bool known = std::any_of(shortest.begin(), shortest.end(), [&](const Connection& s) {
      return (s.onA - c.onA).norm() <= kSame && (s.onB - c.onB).norm() <= kSame;
    });
    if (!known) shortest.push_back(c);
  }
  Connection mean{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), least};
  for (const auto& s : shortest) {
    mean.onA += s.onA / static_cast<double>(shortest.size());
    mean.onB += s.onB / static_cast<double>(shortest.size());
  }
  return mean;
}

Polygon solePolygon(const FootPose& pose, const FootGeometry& foot) {
  const Eigen::Rotation2Dd R(pose.yaw);
  const Eigen::Vector2d c = pose.position.head<2>();
  const double a = 0.5 * foot.length, b = 0.5 * foot.width;
  return grahamScan({c + R * Eigen::Vector2d(a, b), c + R * Eigen::Vector2d(-a, b), c + R * Eigen::Vector2d(-a, -b),
                     c + R * Eigen::Vector2d(a, -b)});
}

ZmpPlan planZmp(const Scenario& scenario, const FootMotion& feet, const RobotParameters& robot,
                const std::optional<ZmpStart>& startPoint) {
  if (startPoint && !(startPoint->position.allFinite() && startPoint->velocity.allFinite())) {
    throw InvalidArgumentError("planZmp: the start point or its velocity is not finite");
  }
  const std::size_t n = scenario.steps.size();
  if (n == 0 || feet.phases.size() != 2 * n + 1) {
    throw InvalidArgumentError("planZmp: the foot motion does not belong to the scenario");
  }
  const double margin = robot.zmpSafety;
  FootPose pose[2] = {scenario.startLeft, scenario.startRight};  // [left, right]
  auto doubleSupport = [&]() {
    std::vector<Eigen::Vector2d> corners;
    corners.reserve(8);
    for (const auto& p : pose) {
      for (const auto& v : solePolygon(p, robot.foot)) corners.push_back(v);
    }
    return shrinkPolygon(grahamScan(corners), margin);
  };
  auto height = [&](int foot) { return pose[foot].position.z(); };

  ZmpPlan plan;
  plan.supportPolygons.reserve(2 * n + 1);
  plan.controlTimes.reserve(2 * n + 2);
  plan.controlPoints.reserve(2 * n + 2);
  std::vector<Polygon> single(n);  // the stance SP of every step's single support
  std::vector<double> stanceHeight(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int swing = scenario.steps[i].side == Side::kLeft ? 0 : 1, stance = 1 - swing;
    plan.supportPolygons.push_back(doubleSupport());
    single[i] = shrinkPolygon(solePolygon(pose[stance], robot.foot), margin);
    stanceHeight[i] = height(stance);
    plan.supportPolygons.push_back(single[i]);
    pose[swing] = scenario.steps[i].target;
  }
  plan.supportPolygons.push_back(doubleSupport());

  // Control points: c_0, then (start, end) of every single support, then c_final.
  FootPose startPose[2] = {scenario.startLeft, scenario.startRight};
  const Eigen::Vector2d first = polygonCentroid(plan.supportPolygons.front());
  const Eigen::Vector2d last = polygonCentroid(plan.supportPolygons.back());
  const double firstHeight = 0.5 * (startPose[0].position.z() + startPose[1].position.z());
  const double lastHeight = 0.5 * (pose[0].position.z() + pose[1].position.z());

  std::vector<Eigen::Vector2d> start(n), end(n);
  if (startPoint) {
    // In motion, as in the plan being replaced: from the foot that swings first to the stance foot.
    const int swing = scenario.steps[0].side == Side::kLeft ? 0 : 1;
    const FootPose before = swing == 0 ? scenario.startLeft : scenario.startRight;
    start[0] = shortestConnection(shrinkPolygon(solePolygon(before, robot.foot), margin), single[0]).onB;
  } else {
    start[0] = closestPointInPolygon(single[0], first);
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Connection c = shortestConnection(single[i - 1], single[i]);
    end[i - 1] = c.onA;
    start[i] = c.onB;
  }
  end[n - 1] = closestPointInPolygon(single[n - 1], last);

  auto addPoint = [&](double t, const Eigen::Vector2d& p, double z) {
    plan.controlTimes.push_back(t);
    plan.controlPoints.emplace_back(p.x(), p.y(), z);
  };
  if (startPoint) {
    addPoint(0.0, startPoint->position.head<2>(), startPoint->position.z());
  } else {
    addPoint(0.0, first, firstHeight);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const SupportPhase& ss = feet.phases[2 * i + 1];
    addPoint(ss.start, start[i], stanceHeight[i]);
    addPoint(ss.end, end[i], stanceHeight[i]);
  }
  addPoint(feet.endTime, last, lastHeight);

  std::vector<double> xs, ys, zs;
  xs.reserve(plan.controlPoints.size()), ys.reserve(plan.controlPoints.size()), zs.reserve(plan.controlPoints.size());
  for (const auto& p : plan.controlPoints) {
    xs.push_back(p.x());
    ys.push_back(p.y());
    zs.push_back(p.z());
  }
  const Eigen::Vector3d* v = startPoint ? &startPoint->velocity : nullptr;
  plan.x = linearPieces(plan.controlTimes, xs, v ? &v->x() : nullptr);
  plan.y = linearPieces(plan.controlTimes, ys, v ? &v->y() : nullptr);
  plan.z = linearPieces(plan.controlTimes, zs, v ? &v->z() : nullptr);
  return plan;
}

std::array<PiecewisePolynomial, 2> zmpBoundaryShapes(const ZmpPlan& plan, bool movingStart) {
  const std::vector<double>& c = plan.controlTimes;
  const std::size_t n = c.size() - 1;
  if (n < 3) throw InvalidArgumentError("zmpBoundaryShapes: the ZMP plan needs at least three segments");
  constexpr double k = 3125.0 / 108.0;
  std::array<std::vector<Polynomial>, 2> segments{std::vector<Polynomial>(n), std::vector<Polynomial>(n)};
  // k s^3 (1 - s)^2 = k (s^3 - 2 s^4 + s^5) and k s^2 (1 - s)^3 = k (s^2 - 3 s^3 + 3 s^4 - s^5), s = tau / h.
  const double h0 = c[1] - c[0], hn = c[n] - c[n - 1];
  constexpr double kMoving = 27.0 / 4.0;  // k s (1 - s)^2 = k (s - 2 s^2 + s^3): peak 1 at s = 1/3
  segments[0][0] = movingStart ? Polynomial(Polynomial::Coefficients{0.0, kMoving / h0, -2.0 * kMoving / (h0 * h0),
                                                                     kMoving / std::pow(h0, 3), 0.0, 0.0})
                               : Polynomial(Polynomial::Coefficients{0.0, 0.0, 0.0, k / std::pow(h0, 3),
                                                                     -2.0 * k / std::pow(h0, 4), k / std::pow(h0, 5)});
  segments[1][n - 1] = Polynomial(Polynomial::Coefficients{0.0, 0.0, k / (hn * hn), -3.0 * k / std::pow(hn, 3),
                                                           3.0 * k / std::pow(hn, 4), -k / std::pow(hn, 5)});
  return {PiecewisePolynomial(c, std::move(segments[0])), PiecewisePolynomial(c, std::move(segments[1]))};
}

void shiftZmpAtBoundaries(ZmpPlan& plan, const Eigen::Vector2d& start, const Eigen::Vector2d& end, bool movingStart) {
  const std::array<PiecewisePolynomial, 2> b = zmpBoundaryShapes(plan, movingStart);
  plan.x = linearCombination({1.0, start.x(), end.x()}, {&plan.x, &b[0], &b[1]});
  plan.y = linearCombination({1.0, start.y(), end.y()}, {&plan.y, &b[0], &b[1]});
}

}  // namespace wpg::planner
