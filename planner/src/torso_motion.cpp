#include "wpg/planner/torso_motion.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <string>

#include "wpg/planner/error.h"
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

  /// Both axes at all `times` (increasing; and the contact force, if `force` is given). Times
  /// met before are answered from a memo: refining knots keeps most sites and samples.
  void evaluate(const std::vector<double>& times, std::vector<OdeCoefficients>& x, std::vector<OdeCoefficients>& y,
                std::vector<double>* force = nullptr) {
    if (!std::is_sorted(times.begin(), times.end())) {
      throw InvalidArgumentError("ThreeMassModel::evaluate: the times must increase");
    }
    x.resize(times.size());
    y.resize(times.size());
    if (force) force->resize(times.size());
    std::vector<Entry> fresh;
    fresh.reserve(times.size());
    std::size_t m = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      while (m < memo_.size() && memo_[m].t < times[i]) ++m;
      const Entry* e = nullptr;
      if (m < memo_.size() && memo_[m].t == times[i]) {
        e = &memo_[m];
      } else {
        fresh.push_back({times[i], {}, {}, 0.0});
        evaluate(times[i], fresh.back().x, fresh.back().y, &fresh.back().force);
        e = &fresh.back();
      }
      x[i] = e->x;
      y[i] = e->y;
      if (force) (*force)[i] = e->force;
    }
    if (fresh.empty()) return;
    std::vector<Entry> merged;
    merged.reserve(memo_.size() + fresh.size());
    std::merge(memo_.begin(), memo_.end(), fresh.begin(), fresh.end(), std::back_inserter(merged),
               [](const Entry& a, const Entry& b) { return a.t < b.t; });
    memo_.swap(merged);
  }

 private:
  struct Entry {
    double t;
    OdeCoefficients x, y;
    double force;
  };
  std::vector<Entry> memo_;  ///< by increasing t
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

/// The residual alpha F'' + gamma F - tau of eq. (5) at t.
double residualAt(MonotoneEvaluator& f, double t, const OdeCoefficients& c) {
  const auto v = f.evaluateUpToSecond(t);
  return c.alpha * v[2] + c.beta * v[1] + c.gamma * v[0] - c.tau;
}

/// The three-mass model at sample times between the knots: `perInterval` midpoints of equal
/// sub-intervals of every knot interval (all of them, or only those within kBoundaryWindow of
/// either end), with the interval each belongs to.
struct ModelSamples {
  std::vector<double> times;
  std::vector<std::size_t> interval;
  std::vector<OdeCoefficients> x, y;
  std::vector<double> force;  ///< m (z''_CoM + g) [N]

  ModelSamples(ThreeMassModel& model, const std::vector<double>& knots, int perInterval, bool onlyNearTheEnds) {
    const double t0 = knots.front(), tn = knots.back();
    for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
      if (onlyNearTheEnds && knots[i] >= t0 + kBoundaryWindow && knots[i + 1] <= tn - kBoundaryWindow) continue;
      const double h = (knots[i + 1] - knots[i]) / perInterval;
      for (int k = 0; k < perInterval; ++k) {
        times.push_back(knots[i] + (k + 0.5) * h);
        interval.push_back(i);
      }
    }
    model.evaluate(times, x, y, &force);
  }
};

/// The amplitudes (c_0, c_n) per axis of the ZMP's boundary corrections: least squares of the
/// model-ZMP deviation (residual / contact force) of F0 + c_0 F_0 + c_n F_n at the samples within
/// kBoundaryWindow of the ends.
std::array<Eigen::Vector2d, 2> fitBoundaryAmplitudes(const ModelSamples& samples,
                                                     const std::array<PiecewisePolynomial, 2>& F0,
                                                     const std::array<PiecewisePolynomial, 2>& response,
                                                     const std::array<PiecewisePolynomial, 2>& shapes) {
  MonotoneEvaluator f0[2] = {MonotoneEvaluator(F0[0]), MonotoneEvaluator(F0[1])};
  MonotoneEvaluator fr[2] = {MonotoneEvaluator(response[0]), MonotoneEvaluator(response[1])};
  MonotoneEvaluator b[2] = {MonotoneEvaluator(shapes[0]), MonotoneEvaluator(shapes[1])};
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs[2] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  const double t0 = F0[0].startTime(), tn = F0[0].endTime();
  for (std::size_t i = 0; i < samples.times.size(); ++i) {
    const double s = samples.times[i];
    if (s > t0 + kBoundaryWindow && s < tn - kBoundaryWindow) continue;
    Eigen::Vector2d a;
    for (int j = 0; j < 2; ++j) {
      OdeCoefficients o = samples.x[i];
      o.tau = -b[j].evaluate(s) * samples.force[i];
      a(j) = residualAt(fr[j], s, o) / samples.force[i];
    }
    normal += a * a.transpose();
    for (int axis = 0; axis < 2; ++axis) {
      rhs[axis] -= a * residualAt(f0[axis], s, axis == 0 ? samples.x[i] : samples.y[i]) / samples.force[i];
    }
  }
  const Eigen::LDLT<Eigen::Matrix2d> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * normal.trace())) {
    throw SingularSystemError("collocateHorizontal: the ZMP's boundary corrections are not determined");
  }
  return {ldlt.solve(rhs[0]), ldlt.solve(rhs[1])};
}

/// The shapes b_0, b_n of the ZMP's boundary corrections (zmpBoundaryShapes).
using CorrectionShapes = std::array<PiecewisePolynomial, 2>;

/// Amplitudes (x, y) [m] of b_0 and b_n.
struct CorrectionAmplitudes {
  Eigen::Vector2d start, end;
};

/// The collocation of one set of knots: x_t, y_t, and with `shapes` the ZMP's boundary corrections,
/// whose amplitudes are fitted at the samples within kBoundaryWindow of the ends, or taken from
/// `fixed`. Without `shapes`, Stage 2's ZMP as it is.
HorizontalMotion collocateOnKnots(ThreeMassModel& model, std::vector<double> knots, const ModelSamples& samples,
                                  CollocationMode mode, const CorrectionShapes* shapes,
                                  const CorrectionAmplitudes* fixed = nullptr) {
  HorizontalMotion result;
  result.knots = std::move(knots);
  const std::vector<double>& t = result.knots;
  const std::vector<double> sites = collocationSites(t);
  std::vector<OdeCoefficients> siteX, siteY, endX(2), endY(2);
  std::vector<double> siteForce;
  model.evaluate(sites, siteX, siteY, &siteForce);
  model.evaluate(t.front(), endX[0], endY[0]);
  model.evaluate(t.back(), endX[1], endY[1]);
  if (shapes && fixed) {
    // The amplitudes are given: collocate the corrected ZMP itself (b_0, b_n vanish at the ends,
    // so the boundary values are unchanged).
    MonotoneEvaluator b0((*shapes)[0]), bn((*shapes)[1]);
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const double s0 = b0.evaluate(sites[i]), sn = bn.evaluate(sites[i]);
      siteX[i].tau -= (fixed->start.x() * s0 + fixed->end.x() * sn) * siteForce[i];
      siteY[i].tau -= (fixed->start.y() * s0 + fixed->end.y() * sn) * siteForce[i];
    }
    result.zmpStartShift = fixed->start;
    result.zmpEndShift = fixed->end;
  }

  // Standing still at both ends (6): the position that balances the model, F = tau / gamma.
  // Right-hand sides: x, y, and (with corrections to fit) the responses to b_0 and b_n.
  const bool fit = shapes && !fixed;
  std::vector<CollocationRhs> rhsList(fit ? 4 : 2);
  for (int axis = 0; axis < 2; ++axis) {
    const auto& e = axis == 0 ? endX : endY;
    CollocationRhs& r = rhsList[axis];
    r.start = {e[0].tau / e[0].gamma, 0.0, 0.0};
    r.end = {e[1].tau / e[1].gamma, 0.0, 0.0};
    for (const OdeCoefficients& o : axis == 0 ? siteX : siteY) r.tauAtSites.push_back(o.tau);
  }
  for (int j = 0; fit && j < 2; ++j) {
    MonotoneEvaluator b((*shapes)[j]);
    for (std::size_t i = 0; i < sites.size(); ++i)
      rhsList[2 + j].tauAtSites.push_back(-b.evaluate(sites[i]) * siteForce[i]);
  }
  std::vector<PiecewisePolynomial> solved = collocateAll(t, siteX, rhsList, mode);
  std::array<PiecewisePolynomial, 2> F0{std::move(solved[0]), std::move(solved[1])};
  if (!fit) {
    result.x_t = std::move(F0[0]);
    result.y_t = std::move(F0[1]);
    return result;
  }

  // The ZMP's boundary corrections: tau is linear in the ZMP, so the motion for the ZMP
  // p + c_0 b_0 + c_n b_n is F0 + c_0 F_0 + c_n F_n, with F_j the response to
  // tau = -b_j m (z''_CoM + g) under zero boundary values (the same for x and y). c_0, c_n per
  // axis minimise the model-ZMP deviation (residual / contact force) near the ends in the
  // least-squares sense.
  std::array<PiecewisePolynomial, 2> response{std::move(solved[2]), std::move(solved[3])};
  const std::array<Eigen::Vector2d, 2> c =
      fitBoundaryAmplitudes(samples, F0, response, *shapes);  // [axis] = (c_0, c_n)
  result.x_t = linearCombination({1.0, c[0](0), c[0](1)}, {&F0[0], &response[0], &response[1]});
  result.y_t = linearCombination({1.0, c[1](0), c[1](1)}, {&F0[1], &response[0], &response[1]});
  result.zmpStartShift = {c[0](0), c[1](0)};
  result.zmpEndShift = {c[0](1), c[1](1)};
  return result;
}

/// The model-ZMP deviation |residual| / contact force [m] of `motion` at the samples, the largest
/// per knot interval; the residual RMS per axis goes to `motion`.
std::vector<double> deviationPerInterval(const ModelSamples& samples, HorizontalMotion& motion,
                                         const CorrectionShapes* shapes) {
  MonotoneEvaluator fx(motion.x_t), fy(motion.y_t);
  std::optional<MonotoneEvaluator> b0, bn;
  if (shapes) b0.emplace((*shapes)[0]), bn.emplace((*shapes)[1]);
  std::vector<double> worst(motion.knots.size() - 1, 0.0);
  double sumX = 0.0, sumY = 0.0;
  for (std::size_t i = 0; i < samples.times.size(); ++i) {
    const double s = samples.times[i];
    OdeCoefficients ox = samples.x[i], oy = samples.y[i];
    if (shapes) {
      const double s0 = b0->evaluate(s), sn = bn->evaluate(s);
      ox.tau -= (motion.zmpStartShift.x() * s0 + motion.zmpEndShift.x() * sn) * samples.force[i];
      oy.tau -= (motion.zmpStartShift.y() * s0 + motion.zmpEndShift.y() * sn) * samples.force[i];
    }
    const double rx = residualAt(fx, s, ox), ry = residualAt(fy, s, oy);
    sumX += rx * rx;
    sumY += ry * ry;
    double& w = worst[samples.interval[i]];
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

HorizontalMotion collocateHorizontal(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                     const RobotParameters& robot, CollocationMode mode, double dt_coll,
                                     int residualSamplesPerSegment, ZmpEnds ends, double refineAbove,
                                     const TorsoLean& lean) {
  if (residualSamplesPerSegment < 0) {
    throw InvalidArgumentError("collocateHorizontal: residualSamplesPerSegment must be >= 0, got " +
                               std::to_string(residualSamplesPerSegment));
  }
  if (!(refineAbove > 0.0)) throw InvalidArgumentError("collocateHorizontal: refineAbove must be > 0 m");
  ThreeMassModel model(feet, zmp, z_t, robot, lean);
  std::vector<double> knots = collocationKnots(feet, dt_coll);
  std::optional<CorrectionShapes> shapes;
  if (ends == ZmpEnds::kCorrected) shapes = zmpBoundaryShapes(zmp);
  const CorrectionShapes* corrections = shapes ? &*shapes : nullptr;
  if (residualSamplesPerSegment == 0) {
    // No residual: the corrections are fitted at samples near the ends only.
    HorizontalMotion result = collocateOnKnots(
        model, knots, ModelSamples(model, knots, kBoundarySamplesPerInterval, true), mode, corrections);
    result.residualRmsX = result.residualRmsY = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  CorrectionAmplitudes first{};  // the amplitudes are fitted once, on the first knots
  for (int round = 0;; ++round) {
    const ModelSamples samples(model, knots, residualSamplesPerSegment, false);
    HorizontalMotion result =
        collocateOnKnots(model, std::move(knots), samples, mode, corrections, round == 0 ? nullptr : &first);
    if (round == 0) first = {result.zmpStartShift, result.zmpEndShift};
    const std::vector<double> worst = deviationPerInterval(samples, result, corrections);
    if (round == kMaxRefinements || std::isinf(refineAbove)) return result;
    // Every interval above the bound is split into ceil(deviation / bound) parts, 2 to 4.
    knots.clear();
    for (std::size_t i = 0; i < worst.size(); ++i) {
      const double a = result.knots[i], h = result.knots[i + 1] - a;
      const int parts =
          worst[i] > refineAbove ? static_cast<int>(std::clamp(std::ceil(worst[i] / refineAbove), 2.0, 4.0)) : 1;
      for (int k = 0; k < parts; ++k) knots.push_back(a + h * k / parts);
    }
    knots.push_back(result.knots.back());
    if (knots.size() == result.knots.size()) return result;
  }
}

}  // namespace wpg::planner
