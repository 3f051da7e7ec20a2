#include "wpg/planner/torso_motion.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <string>

#include "wpg/error.h"
#include "wpg/planner/torso_orientation.h"

namespace wpg::planner {

PiecewisePolynomial planTorsoHeight(const Scenario& scenario, const FootMotion& feet, const RobotParameters& robot) {
  const double m = robot.totalMass();
  std::vector<double> times, values;
  FootPose pose[2] = {scenario.startLeft, scenario.startRight};
  auto controlPoint = [&](double t, Side stance) {
    const double zStance = pose[stance == Side::kLeft ? 0 : 1].position.z();
    const double zFeet = pose[0].position.z() + pose[1].position.z();
    times.push_back(t);
    values.push_back((m * (zStance + robot.comHeight) - robot.footMass * zFeet) / robot.torsoMass);
  };
  for (std::size_t i = 0; i < scenario.steps.size(); ++i) {
    const Side stance = scenario.steps[i].side == Side::kLeft ? Side::kRight : Side::kLeft;
    controlPoint(feet.stepTimes[i], stance);
    pose[scenario.steps[i].side == Side::kLeft ? 0 : 1] = scenario.steps[i].target;
  }
  controlPoint(feet.stepTimes.back(), scenario.steps.back().side);
  controlPoint(feet.endTime, scenario.steps.back().side);

  std::vector<Polynomial> segments;
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    segments.push_back(Polynomial::quinticHermite(times[i + 1] - times[i], values[i], 0, 0, values[i + 1], 0, 0));
  }
  return PiecewisePolynomial(times, std::move(segments));
}

namespace {

/// The coefficients of eq. (5) for both axes at once along mostly increasing times: the splines
/// are read through monotone evaluators, the z terms shared by the two axes.
class ThreeMassModel {
 public:
  ThreeMassModel(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                 const RobotParameters& robot, const TorsoLean& lean)
      : robot_(robot),
        motion_(feet),
        lean_(lean),
        zmpX_(zmp.x),
        zmpY_(zmp.y),
        zmpZ_(zmp.z),
        z_t_(z_t),
        feet_{{{MonotoneEvaluator(feet.left.x), MonotoneEvaluator(feet.left.y), MonotoneEvaluator(feet.left.z)},
               {MonotoneEvaluator(feet.right.x), MonotoneEvaluator(feet.right.y), MonotoneEvaluator(feet.right.z)}}} {}

  /// Both axes' coefficients at t; `force` (if given) gets the contact force m (z''_CoM + g) [N].
  void evaluate(double t, OdeCoefficients& x, OdeCoefficients& y, double* force = nullptr) {
    const double g = robot_.gravity, m_t = robot_.torsoMass, m_F = robot_.footMass;
    const double zZmp = zmpZ_.evaluate(t);
    const auto z = z_t_.evaluateUpToSecond(t);
    double feetX = 0.0, feetY = 0.0, ddzFeet = 0.0;
    for (auto& foot : feet_) {
      const auto fx = foot[0].evaluateUpToSecond(t), fy = foot[1].evaluateUpToSecond(t),
                 fz = foot[2].evaluateUpToSecond(t);
      const double lift = fz[2] + g, height = fz[0] - zZmp;
      feetX += m_F * (fx[0] * lift - height * fx[2]);
      feetY += m_F * (fy[0] * lift - height * fy[2]);
      ddzFeet += fz[2];
    }
    const double contactForce = m_t * (z[2] + g) + m_F * (ddzFeet + 2.0 * g);  // m (z''_CoM + g)
    const double alpha = m_t * (z[0] - zZmp), gamma = -m_t * (z[2] + g);
    x = {alpha, 0.0, gamma, -zmpX_.evaluate(t) * contactForce + feetX};
    y = {alpha, 0.0, gamma, -zmpY_.evaluate(t) * contactForce + feetY};
    if (!lean_.upright()) {
      // The torso's rotation: x_ZMP F = ... - L'_y, y_ZMP F = ... + L'_x (an upright torso turning
      // about z has L' vertical, and this is skipped).
      const Eigen::Vector3d L = torsoMomentRate(torsoRotation(motion_, lean_, t), robot_.torsoInertia);
      x.tau -= L.y();
      y.tau += L.x();
    }
    if (force) *force = contactForce;
  }

 private:
  const RobotParameters& robot_;
  const FootMotion& motion_;
  TorsoLean lean_;
  MonotoneEvaluator zmpX_, zmpY_, zmpZ_, z_t_;
  std::array<std::array<MonotoneEvaluator, 3>, 2> feet_;
};

}  // namespace

namespace {

/// Knot intervals within this time of either end carry the samples that fix the ZMP's boundary
/// corrections [s]: the corrections act over the first and last double support, and the motion
/// they cause decays like exp(-sqrt(g / z) |t - t_end|), to a few per cent within 1 s.
constexpr double kBoundaryWindow = 1.0;
constexpr int kBoundarySamplesPerInterval = 8;
/// Rounds of splitting the knot intervals whose model-ZMP deviation exceeds refineAbove.
constexpr int kMaxRefinements = 3;

/// One collocation of alpha F'' + gamma F = tau with the coefficients `atSites` at the sites.
PiecewisePolynomial collocate(const std::vector<double>& knots, const std::vector<OdeCoefficients>& atSites,
                              const BoundaryTriple& start, const BoundaryTriple& end, CollocationMode mode) {
  CollocationProblem problem;
  problem.knots = knots;
  problem.coefficientBatch = [&](const std::vector<double>& times, std::vector<OdeCoefficients>& out) {
    if (times.size() != atSites.size()) throw InvalidArgumentError("collocateHorizontal: unexpected sample times");
    out = atSites;
  };
  problem.start = start;
  problem.end = end;
  const CollocationOptions options{0, CollocationSolver::kBlockLu};
  return (mode == CollocationMode::kQuintic ? collocateQuintic(problem, options) : collocateCubic(problem, options))
      .spline;
}

/// The collocations of alpha F'' + gamma F = tau for several right-hand sides that share alpha
/// and gamma (`atSites`): one elimination for all in quintic mode, one collocation each in cubic.
std::vector<PiecewisePolynomial> collocateAll(const std::vector<double>& knots,
                                              const std::vector<OdeCoefficients>& atSites,
                                              const std::vector<CollocationRhs>& rhs, CollocationMode mode) {
  if (mode == CollocationMode::kQuintic) {
    CollocationProblem problem;
    problem.knots = knots;
    problem.coefficientBatch = [&](const std::vector<double>&, std::vector<OdeCoefficients>& out) { out = atSites; };
    return collocateQuinticShared(problem, rhs);
  }
  std::vector<PiecewisePolynomial> splines;
  for (const CollocationRhs& r : rhs) {
    std::vector<OdeCoefficients> own(atSites);
    for (std::size_t i = 0; i < own.size(); ++i) own[i].tau = r.tauAtSites[i];
    splines.push_back(collocate(knots, own, r.start, r.end, mode));
  }
  return splines;
}

/// The residual alpha F'' + gamma F - tau of eq. (5) for F, F', F'' = v.
double residualOf(const std::array<double, 3>& v, const OdeCoefficients& c) {
  return c.alpha * v[2] + c.beta * v[1] + c.gamma * v[0] - c.tau;
}

/// The residual alpha F'' + gamma F - tau of eq. (5) at t.
double residualAt(MonotoneEvaluator& f, double t, const OdeCoefficients& c) {
  return residualOf(f.evaluateUpToSecond(t), c);
}

/// The shapes b_0, b_n of the ZMP's boundary corrections (zmpBoundaryShapes).
using CorrectionShapes = std::array<PiecewisePolynomial, 2>;

/// b_0(t), b_n(t), read from their only non-zero segments (the first and the last; zero without
/// shapes).
std::array<double, 2> shapesAt(const CorrectionShapes* shapes, double t) {
  if (!shapes) return {0.0, 0.0};
  const PiecewisePolynomial &b0 = (*shapes)[0], &bn = (*shapes)[1];
  const std::size_t last = bn.segmentCount() - 1;
  return {t < b0.breakpoints()[1] ? b0.segment(0).value(t - b0.startTime()) : 0.0,
          t >= bn.breakpoints()[last] ? bn.segment(last).value(t - bn.breakpoints()[last]) : 0.0};
}

/// The three-mass model at increasing times: eq. (5)'s coefficients per axis, the contact force
/// m (z''_CoM + g) [N] and the correction shapes b_0, b_n.
struct ModelAt {
  std::vector<double> times;
  std::vector<OdeCoefficients> x, y;
  std::vector<double> force;
  std::vector<std::array<double, 2>> shape;

  void reserve(std::size_t n) { times.reserve(n), x.reserve(n), y.reserve(n), force.reserve(n), shape.reserve(n); }
  /// Appends the model at t.
  void add(ThreeMassModel& model, const CorrectionShapes* shapes, double t) {
    times.push_back(t);
    x.emplace_back(), y.emplace_back(), force.emplace_back();
    model.evaluate(t, x.back(), y.back(), &force.back());
    shape.push_back(shapesAt(shapes, t));
  }
  /// Appends entry i of `other`.
  void copy(const ModelAt& other, std::size_t i) {
    times.push_back(other.times[i]);
    x.push_back(other.x[i]), y.push_back(other.y[i]), force.push_back(other.force[i]);
    shape.push_back(other.shape[i]);
  }
};

/// One set of knots with the model at its sites (the interior knots) and at samples between
/// them: `perInterval` midpoints of equal sub-intervals of every knot interval, or only of those
/// within kBoundaryWindow of either end, each with the interval it belongs to.
struct KnotGrid {
  std::vector<double> knots;
  ModelAt sites, samples;
  std::vector<std::size_t> interval;  ///< of each sample

  KnotGrid(ThreeMassModel& model, const CorrectionShapes* shapes, std::vector<double> knotTimes, int perInterval,
           bool onlyNearTheEnds)
      : knots(std::move(knotTimes)) {
    sites.reserve(knots.size());
    for (std::size_t i = 1; i + 1 < knots.size(); ++i) sites.add(model, shapes, knots[i]);
    const double t0 = knots.front(), tn = knots.back();
    samples.reserve((knots.size() - 1) * static_cast<std::size_t>(perInterval));
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
      if (onlyNearTheEnds && knots[i] >= t0 + kBoundaryWindow && knots[i + 1] <= tn - kBoundaryWindow) continue;
      addSamples(model, shapes, knots[i], knots[i + 1], perInterval, i);
    }
  }

  /// `coarse` with knot interval i split into parts[i] equal ones: the model is evaluated only at
  /// the new knots and in the split intervals (coarse must sample every interval).
  KnotGrid(ThreeMassModel& model, const CorrectionShapes* shapes, const KnotGrid& coarse, const std::vector<int>& parts,
           int perInterval) {
    const std::size_t n = coarse.knots.size() - 1;
    std::size_t fine = 0;
    for (int p : parts) fine += static_cast<std::size_t>(p);
    knots.reserve(fine + 1);
    sites.reserve(fine);
    samples.reserve(fine * static_cast<std::size_t>(perInterval));
    interval.reserve(fine * static_cast<std::size_t>(perInterval));
    for (std::size_t i = 0; i < n; ++i) {
      const double a = coarse.knots[i], h = coarse.knots[i + 1] - a;
      if (parts[i] == 1) {
        if (i > 0) sites.copy(coarse.sites, i - 1);
        knots.push_back(a);
        for (int k = 0; k < perInterval; ++k) {
          samples.copy(coarse.samples, i * static_cast<std::size_t>(perInterval) + static_cast<std::size_t>(k));
          interval.push_back(knots.size() - 1);
        }
        continue;
      }
      for (int k = 0; k < parts[i]; ++k) {
        const double start = a + h * k / parts[i],
                     end = k + 1 == parts[i] ? coarse.knots[i + 1] : a + h * (k + 1) / parts[i];
        if (k > 0)
          sites.add(model, shapes, start);
        else if (i > 0)
          sites.copy(coarse.sites, i - 1);
        knots.push_back(start);
        addSamples(model, shapes, start, end, perInterval, knots.size() - 1);
      }
    }
    knots.push_back(coarse.knots.back());
  }

 private:
  void addSamples(ThreeMassModel& model, const CorrectionShapes* shapes, double a, double b, int perInterval,
                  std::size_t i) {
    const double h = (b - a) / perInterval;
    for (int k = 0; k < perInterval; ++k) {
      samples.add(model, shapes, a + (k + 0.5) * h);
      interval.push_back(i);
    }
  }
};

/// A solution read at the samples: a spline (cubic collocation), or the quintic Hermite segment of
/// knot triples for the sample's knot interval (quintic, before the solutions are combined).
class SplineReader {
 public:
  explicit SplineReader(const PiecewisePolynomial& f) : f_(f) {}
  std::array<double, 3> at(double t, std::size_t) { return f_.evaluateUpToSecond(t); }

 private:
  MonotoneEvaluator f_;
};

class TripleReader {
 public:
  TripleReader(const std::vector<double>& knots, const std::vector<double>& triples, const BoundaryTriple& start,
               const BoundaryTriple& end)
      : knots_(knots), triples_(triples), start_(start), end_(end) {}
  std::array<double, 3> at(double t, std::size_t interval) {
    if (interval != interval_) {
      interval_ = interval;
      const BoundaryTriple a = triple(interval), b = triple(interval + 1);
      const double h = knots_[interval + 1] - knots_[interval];
      segment_ =
          Polynomial::quinticHermite(h, 1.0 / h, a.value, a.derivative, a.second, b.value, b.derivative, b.second);
    }
    return segment_.evaluateUpToSecond(t - knots_[interval]);
  }

 private:
  BoundaryTriple triple(std::size_t k) const {
    if (k == 0) return start_;
    if (k + 1 == knots_.size()) return end_;
    return {triples_[3 * (k - 1)], triples_[3 * (k - 1) + 1], triples_[3 * (k - 1) + 2]};
  }
  const std::vector<double>& knots_;
  const std::vector<double>& triples_;
  BoundaryTriple start_, end_;
  std::size_t interval_ = static_cast<std::size_t>(-1);
  Polynomial segment_;
};

/// The amplitudes per axis of K of the ZMP's boundary corrections (shapes[k] = 0 for b_0, 1 for
/// b_n): least squares of the model-ZMP deviation (residual / contact force) of
/// F0 + sum_k c_k F_k at the grid's samples within kBoundaryWindow of the corrected ends (F0 per
/// axis, F_k the responses).
template <int K, class Reader>
std::array<Eigen::Matrix<double, K, 1>, 2> fitBoundaryAmplitudes(const KnotGrid& grid, const std::array<int, K>& shapes,
                                                                 std::array<Reader, 2> F0,
                                                                 std::array<Reader, K> response) {
  using Vector = Eigen::Matrix<double, K, 1>;
  using Matrix = Eigen::Matrix<double, K, K>;
  const ModelAt& samples = grid.samples;
  Matrix normal = Matrix::Zero();
  Vector rhs[2] = {Vector::Zero(), Vector::Zero()};
  const double t0 = grid.knots.front(), tn = grid.knots.back();
  bool nearStart = false, nearEnd = false;
  for (int shape : shapes) (shape == 0 ? nearStart : nearEnd) = true;
  for (std::size_t i = 0; i < samples.times.size(); ++i) {
    const double s = samples.times[i];
    if (!(nearStart && s <= t0 + kBoundaryWindow) && !(nearEnd && s >= tn - kBoundaryWindow)) continue;
    Vector a;
    for (int j = 0; j < K; ++j) {
      OdeCoefficients o = samples.x[i];
      o.tau = -samples.shape[i][shapes[j]] * samples.force[i];
      a(j) = residualOf(response[j].at(s, grid.interval[i]), o) / samples.force[i];
    }
    normal += a * a.transpose();
    for (int axis = 0; axis < 2; ++axis) {
      const OdeCoefficients& o = axis == 0 ? samples.x[i] : samples.y[i];
      rhs[axis] -= a * residualOf(F0[axis].at(s, grid.interval[i]), o) / samples.force[i];
    }
  }
  const Eigen::LDLT<Matrix> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * normal.trace())) {
    throw SingularSystemError("collocateHorizontal: the ZMP's boundary corrections are not determined");
  }
  return {ldlt.solve(rhs[0]), ldlt.solve(rhs[1])};
}

/// Amplitudes (x, y) [m] of b_0 and b_n.
struct CorrectionAmplitudes {
  Eigen::Vector2d start = Eigen::Vector2d::Zero(), end = Eigen::Vector2d::Zero();
};

/// The boundary values (F, F', F'') of x_t and y_t at the first and the last knot.
struct EndTriples {
  std::array<BoundaryTriple, 2> start, end;  ///< [axis]
};

/// Standing still (6): at rest, at the position that balances the model, F = tau / gamma (the
/// shapes b_0, b_n vanish at the ends, so the corrections leave these unchanged).
BoundaryTriple standing(const OdeCoefficients& c) { return {c.tau / c.gamma, 0.0, 0.0}; }

/// tau at the sites with the ZMP moved by the corrections `c` (zero: Stage 2's ZMP).
std::vector<double> correctedTau(const ModelAt& sites, const std::vector<OdeCoefficients>& axis,
                                 const Eigen::Vector2d& c) {
  std::vector<double> tau(axis.size());
  for (std::size_t i = 0; i < tau.size(); ++i) {
    tau[i] = axis[i].tau - (c(0) * sites.shape[i][0] + c(1) * sites.shape[i][1]) * sites.force[i];
  }
  return tau;
}

/// The right-hand sides for x and y: the ends' triples and tau at the sites with the ZMP moved by
/// the corrections `fixed` (zero: Stage 2's ZMP).
std::vector<CollocationRhs> axisRhs(const KnotGrid& grid, const EndTriples& ends, const CorrectionAmplitudes& fixed) {
  std::vector<CollocationRhs> rhs(2);
  for (int axis = 0; axis < 2; ++axis) {
    rhs[axis].start = ends.start[axis];
    rhs[axis].end = ends.end[axis];
    rhs[axis].tauAtSites =
        correctedTau(grid.sites, axis == 0 ? grid.sites.x : grid.sites.y, {fixed.start(axis), fixed.end(axis)});
  }
  return rhs;
}

/// The right-hand side of the response to shape j (0: b_0, 1: b_n): tau = -b_j m (z''_CoM + g)
/// under zero boundary values.
CollocationRhs responseRhs(const KnotGrid& grid, int j) {
  CollocationRhs r;
  r.tauAtSites.resize(grid.sites.times.size());
  for (std::size_t i = 0; i < r.tauAtSites.size(); ++i) r.tauAtSites[i] = -grid.sites.shape[i][j] * grid.sites.force[i];
  return r;
}

/// Quintic collocation of the four right-hand sides (x, y and the responses to b_0, b_n) with the
/// corrections fitted: the solutions are combined as knot triples, so that only x_t and y_t
/// become splines.
HorizontalMotion fitAndCombine(const KnotGrid& grid, const std::vector<CollocationRhs>& rhs) {
  CollocationProblem problem;
  problem.knots = grid.knots;
  problem.coefficientBatch = [&](const std::vector<double>&, std::vector<OdeCoefficients>& out) { out = grid.sites.x; };
  const std::vector<std::vector<double>> triples = collocateQuinticSharedTriples(problem, rhs);
  auto reader = [&](std::size_t j) { return TripleReader(grid.knots, triples[j], rhs[j].start, rhs[j].end); };
  const std::array<Eigen::Vector2d, 2> c =  // [axis] = (c_0, c_n)
      fitBoundaryAmplitudes<2>(grid, {0, 1}, std::array<TripleReader, 2>{reader(0), reader(1)},
                               std::array<TripleReader, 2>{reader(2), reader(3)});
  HorizontalMotion result;
  result.knots = grid.knots;
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> combined = triples[axis];
    for (std::size_t k = 0; k < combined.size(); ++k) {
      combined[k] += c[axis](0) * triples[2][k] + c[axis](1) * triples[3][k];
    }
    // The responses' end triples are zero: the ends stay those of F0.
    (axis == 0 ? result.x_t : result.y_t) =
        quinticSplineOfTriples(grid.knots, combined, rhs[axis].start, rhs[axis].end);
  }
  result.zmpStartShift = {c[0](0), c[1](0)};
  result.zmpEndShift = {c[0](1), c[1](1)};
  return result;
}

/// The collocation of one grid: x_t, y_t, and with `fit` the ZMP's boundary corrections, whose
/// amplitudes are fitted at the samples within kBoundaryWindow of the ends; otherwise those of
/// `fixed` (zero: Stage 2's ZMP as it is).
HorizontalMotion collocateOnGrid(const KnotGrid& grid, const EndTriples& ends, CollocationMode mode, bool fit,
                                 const CorrectionAmplitudes& fixed) {
  HorizontalMotion result;
  result.knots = grid.knots;
  // Right-hand sides: x, y, and (with corrections to fit) the responses to b_0 and b_n.
  std::vector<CollocationRhs> rhsList = axisRhs(grid, ends, fixed);
  for (int j = 0; fit && j < 2; ++j) rhsList.push_back(responseRhs(grid, j));
  if (fit && mode == CollocationMode::kQuintic) return fitAndCombine(grid, rhsList);
  std::vector<PiecewisePolynomial> solved = collocateAll(grid.knots, grid.sites.x, rhsList, mode);
  std::array<PiecewisePolynomial, 2> F0{std::move(solved[0]), std::move(solved[1])};
  if (!fit) {
    result.x_t = std::move(F0[0]);
    result.y_t = std::move(F0[1]);
    result.zmpStartShift = fixed.start;
    result.zmpEndShift = fixed.end;
    return result;
  }

  // The ZMP's boundary corrections: tau is linear in the ZMP, so the motion for the ZMP
  // p + c_0 b_0 + c_n b_n is F0 + c_0 F_0 + c_n F_n, with F_j the response to
  // tau = -b_j m (z''_CoM + g) under zero boundary values (the same for x and y). c_0, c_n per
  // axis minimise the model-ZMP deviation (residual / contact force) near the ends in the
  // least-squares sense.
  std::array<PiecewisePolynomial, 2> response{std::move(solved[2]), std::move(solved[3])};
  const std::array<Eigen::Vector2d, 2> c =  // [axis] = (c_0, c_n)
      fitBoundaryAmplitudes<2>(grid, {0, 1}, std::array<SplineReader, 2>{SplineReader(F0[0]), SplineReader(F0[1])},
                               std::array<SplineReader, 2>{SplineReader(response[0]), SplineReader(response[1])});
  result.x_t = linearCombination({1.0, c[0](0), c[0](1)}, {&F0[0], &response[0], &response[1]});
  result.y_t = linearCombination({1.0, c[1](0), c[1](1)}, {&F0[1], &response[0], &response[1]});
  result.zmpStartShift = {c[0](0), c[1](0)};
  result.zmpEndShift = {c[0](1), c[1](1)};
  return result;
}

/// The model-ZMP deviation |residual| / contact force [m] of `motion` at the grid's samples, the
/// largest per knot interval; the residual RMS per axis goes to `motion`.
std::vector<double> deviationPerInterval(const KnotGrid& grid, HorizontalMotion& motion) {
  MonotoneEvaluator fx(motion.x_t), fy(motion.y_t);
  const ModelAt& samples = grid.samples;
  std::vector<double> worst(motion.knots.size() - 1, 0.0);
  double sumX = 0.0, sumY = 0.0;
  for (std::size_t i = 0; i < samples.times.size(); ++i) {
    const double s = samples.times[i];
    OdeCoefficients ox = samples.x[i], oy = samples.y[i];
    const auto& b = samples.shape[i];
    ox.tau -= (motion.zmpStartShift.x() * b[0] + motion.zmpEndShift.x() * b[1]) * samples.force[i];
    oy.tau -= (motion.zmpStartShift.y() * b[0] + motion.zmpEndShift.y() * b[1]) * samples.force[i];
    const double rx = residualAt(fx, s, ox), ry = residualAt(fy, s, oy);
    sumX += rx * rx;
    sumY += ry * ry;
    double& w = worst[grid.interval[i]];
    w = std::max(w, std::sqrt(rx * rx + ry * ry) / samples.force[i]);
  }
  motion.residualRmsX = std::sqrt(sumX / static_cast<double>(samples.times.size()));
  motion.residualRmsY = std::sqrt(sumY / static_cast<double>(samples.times.size()));
  if (!std::isfinite(motion.residualRmsX) || !std::isfinite(motion.residualRmsY)) {
    throw InvalidArgumentError("collocateHorizontal: the residual of eq. (5) is not finite");
  }
  return worst;
}

}  // namespace

std::vector<double> collocationKnots(const FootMotion& feet, double dt_coll) {
  if (!(dt_coll > 0.0)) throw InvalidArgumentError("collocationKnots: dt_coll must be > 0 s");
  std::vector<double> knots{feet.phases.front().start};
  for (const SupportPhase& phase : feet.phases) {
    const double length = phase.end - phase.start;
    const auto m = static_cast<std::size_t>(std::max(1.0, std::ceil(length / dt_coll - 1e-9)));
    for (std::size_t k = 1; k <= m; ++k) knots.push_back(phase.start + length * static_cast<double>(k) / m);
    knots.back() = phase.end;
  }
  if (knots.size() < 3) knots.insert(knots.begin() + 1, 0.5 * (knots.front() + knots.back()));
  return knots;
}

namespace {

/// Quintic collocation: an interval beside a split one is split in two when its deviation exceeds
/// this share of the bound. Its deviation rises once its neighbour is split (the platform:
/// 8.3 -> 15.5 mm at 4.4 s, 7.3 -> 12.9 mm at 9.25 s), which took another round; cubic
/// collocation's neighbours do not rise so (the platform converges in one round).
constexpr double kNeighbourShare = 0.7;

/// How many equal parts each knot interval is split into: every interval above the bound into
/// ceil(deviation / bound) parts, 2 to 4, and in quintic mode its neighbours above kNeighbourShare
/// of the bound into 2. After a moving start the first interval stays whole: its start triple
/// (F, F', F'') is given but not its third derivative, and knots crowded against such a start make
/// the quintic ring.
std::vector<int> splitParts(const std::vector<double>& worst, double refineAbove, CollocationMode mode,
                            bool movingStart) {
  const std::size_t first = movingStart ? 1 : 0, n = worst.size();
  std::vector<int> parts(n, 1);
  for (std::size_t i = first; i < n; ++i) {
    if (worst[i] > refineAbove) parts[i] = static_cast<int>(std::clamp(std::ceil(worst[i] / refineAbove), 2.0, 4.0));
  }
  if (mode != CollocationMode::kQuintic) return parts;
  std::vector<int> withNeighbours = parts;
  for (std::size_t i = first; i < n; ++i) {
    const bool besideSplit = (i > 0 && parts[i - 1] > 1) || (i + 1 < n && parts[i + 1] > 1);
    if (parts[i] == 1 && besideSplit && worst[i] > kNeighbourShare * refineAbove) withNeighbours[i] = 2;
  }
  return withNeighbours;
}

/// Splits the knot intervals whose deviation exceeds refineAbove and collocates again with the
/// amplitudes `fixed`, at most kMaxRefinements times; the residual RMS of the last grid goes to the
/// result.
HorizontalMotion refined(ThreeMassModel& model, const CorrectionShapes* corrections, KnotGrid grid,
                         HorizontalMotion result, const EndTriples& ends, CollocationMode mode, double refineAbove,
                         int perInterval, const CorrectionAmplitudes& fixed, bool movingStart = false,
                         std::vector<double> known = {}) {
  for (int round = 0;; ++round) {
    // `known`: the first round's deviations, computed by the caller for this result.
    const std::vector<double> worst =
        round == 0 && !known.empty() ? std::move(known) : deviationPerInterval(grid, result);
    if (round == kMaxRefinements || std::isinf(refineAbove)) return result;
    const std::vector<int> parts = splitParts(worst, refineAbove, mode, movingStart);
    if (std::all_of(parts.begin(), parts.end(), [](int p) { return p == 1; })) return result;
    grid = KnotGrid(model, corrections, grid, parts, perInterval);
    result = collocateOnGrid(grid, ends, mode, false, fixed);
  }
}

void checkSampling(const char* where, int residualSamplesPerSegment, double refineAbove) {
  if (residualSamplesPerSegment < 0) {
    throw InvalidArgumentError(std::string(where) + ": residualSamplesPerSegment must be >= 0, got " +
                               std::to_string(residualSamplesPerSegment));
  }
  if (!(refineAbove > 0.0)) throw InvalidArgumentError(std::string(where) + ": refineAbove must be > 0 m");
}

}  // namespace

HorizontalMotion collocateHorizontal(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                     const RobotParameters& robot, CollocationMode mode, double dt_coll,
                                     int residualSamplesPerSegment, ZmpEnds ends, double refineAbove,
                                     const TorsoLean& lean) {
  checkSampling("collocateHorizontal", residualSamplesPerSegment, refineAbove);
  ThreeMassModel model(feet, zmp, z_t, robot, lean);
  std::optional<CorrectionShapes> shapes;
  if (ends == ZmpEnds::kCorrected) shapes = zmpBoundaryShapes(zmp);
  const CorrectionShapes* corrections = shapes ? &*shapes : nullptr;
  const int perInterval = residualSamplesPerSegment == 0 ? kBoundarySamplesPerInterval : residualSamplesPerSegment;
  // No residual: the corrections are fitted at samples near the ends only.
  KnotGrid grid(model, corrections, collocationKnots(feet, dt_coll), perInterval, residualSamplesPerSegment == 0);
  OdeCoefficients x0, y0, xn, yn;
  model.evaluate(grid.knots.front(), x0, y0);
  model.evaluate(grid.knots.back(), xn, yn);
  EndTriples standingEnds;
  standingEnds.start = {standing(x0), standing(y0)};
  standingEnds.end = {standing(xn), standing(yn)};
  HorizontalMotion result = collocateOnGrid(grid, standingEnds, mode, corrections != nullptr, CorrectionAmplitudes{});
  if (residualSamplesPerSegment == 0) {
    result.residualRmsX = result.residualRmsY = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  // The amplitudes are fitted once, on the first knots; the refinements collocate the corrected ZMP.
  const CorrectionAmplitudes first{result.zmpStartShift, result.zmpEndShift};
  return refined(model, corrections, std::move(grid), std::move(result), standingEnds, mode, refineAbove, perInterval,
                 first);
}

namespace {

/// A moving start with the end's correction only: x_t, y_t for the ZMP p + c_n b_n, with c_n per
/// axis the least-squares fit of the model-ZMP deviation within kBoundaryWindow of the end (the
/// response F_n to tau = -b_n m (z''_CoM + g) under zero boundary values, as in collocateOnGrid).
HorizontalMotion collocateWithEndCorrection(const KnotGrid& grid, const EndTriples& ends, CollocationMode mode) {
  // One elimination for x, y and the response.
  std::vector<CollocationRhs> rhsList = axisRhs(grid, ends, CorrectionAmplitudes{});
  rhsList.push_back(responseRhs(grid, 1));
  std::vector<PiecewisePolynomial> solved = collocateAll(grid.knots, grid.sites.x, rhsList, mode);
  const std::array<Eigen::Matrix<double, 1, 1>, 2> c =  // [axis] = c_n
      fitBoundaryAmplitudes<1>(grid, {1}, std::array<SplineReader, 2>{SplineReader(solved[0]), SplineReader(solved[1])},
                               std::array<SplineReader, 1>{SplineReader(solved[2])});
  HorizontalMotion result;
  result.knots = grid.knots;
  result.x_t = linearCombination({1.0, c[0](0)}, {&solved[0], &solved[2]});
  result.y_t = linearCombination({1.0, c[1](0)}, {&solved[1], &solved[2]});
  result.zmpEndShift = {c[0](0), c[1](0)};
  return result;
}

}  // namespace

HorizontalMotion collocateHorizontalFrom(const HorizontalStart& start, std::vector<double> knots,
                                         const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                         const RobotParameters& robot, CollocationMode mode,
                                         int residualSamplesPerSegment, double refineAbove, const TorsoLean& lean,
                                         ZmpEnds end) {
  constexpr const char* kWhere = "collocateHorizontalFrom";
  checkSampling(kWhere, residualSamplesPerSegment, refineAbove);
  if (knots.size() < 3 || std::abs(knots.front() - start.t) > PiecewisePolynomial::kDomainTolerance ||
      std::abs(knots.back() - feet.endTime) > PiecewisePolynomial::kDomainTolerance) {
    throw InvalidArgumentError(std::string(kWhere) + ": need at least 3 knots from the start time " +
                               std::to_string(start.t) + " s to the end of the walk " + std::to_string(feet.endTime) +
                               " s");
  }
  for (const BoundaryTriple& b : {start.x, start.y}) {
    for (double v : {b.value, b.derivative, b.second}) {
      if (!std::isfinite(v)) throw InvalidArgumentError(std::string(kWhere) + ": the start state is not finite");
    }
  }
  ThreeMassModel model(feet, zmp, z_t, robot, lean);
  std::optional<CorrectionShapes> shapes;
  if (end == ZmpEnds::kCorrected) shapes = zmpBoundaryShapes(zmp, true);
  const CorrectionShapes* corrections = shapes ? &*shapes : nullptr;
  const int perInterval = residualSamplesPerSegment == 0 ? kBoundarySamplesPerInterval : residualSamplesPerSegment;
  // No residual: the corrections are fitted at samples near the ends only.
  KnotGrid grid(model, corrections, std::move(knots), perInterval, residualSamplesPerSegment == 0);
  EndTriples ends;
  ends.start = {start.x, start.y};
  OdeCoefficients x, y;
  model.evaluate(grid.knots.back(), x, y);
  ends.end = {standing(x), standing(y)};
  HorizontalMotion result = corrections ? collocateWithEndCorrection(grid, ends, mode)
                                        : collocateOnGrid(grid, ends, mode, false, CorrectionAmplitudes{});
  // The first interval, which is never split, deviates by more than the refinement bound: both
  // corrections, the start's with the moving shape (zmpBoundaryShapes), which sets the ZMP's
  // velocity at the splice to what the clamped start of x_t, y_t calls for.
  std::vector<double> worst;
  if (corrections && std::isfinite(refineAbove)) {
    worst = deviationPerInterval(grid, result);
    if (worst.front() > refineAbove) {
      result = collocateOnGrid(grid, ends, mode, true, CorrectionAmplitudes{});
      worst.clear();
    }
  }
  if (residualSamplesPerSegment == 0) {
    result.residualRmsX = result.residualRmsY = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  const CorrectionAmplitudes fixed{result.zmpStartShift, result.zmpEndShift};
  return refined(model, corrections, std::move(grid), std::move(result), ends, mode, refineAbove, perInterval, fixed,
                 true, std::move(worst));
}

}  // namespace wpg::planner
