#include "wpg/planner/torso_motion.h"

#include <array>
#include <cmath>
#include <string>

#include "wpg/planner/error.h"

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
                 const RobotParameters& robot)
      : robot_(robot),
        zmpX_(zmp.x),
        zmpY_(zmp.y),
        zmpZ_(zmp.z),
        z_t_(z_t),
        feet_{{{MonotoneEvaluator(feet.left.x), MonotoneEvaluator(feet.left.y), MonotoneEvaluator(feet.left.z)},
               {MonotoneEvaluator(feet.right.x), MonotoneEvaluator(feet.right.y), MonotoneEvaluator(feet.right.z)}}} {}

  void evaluate(double t, OdeCoefficients& x, OdeCoefficients& y) {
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
  }

  /// Both axes at all `times`.
  void evaluate(const std::vector<double>& times, std::vector<OdeCoefficients>& x, std::vector<OdeCoefficients>& y) {
    x.resize(times.size());
    y.resize(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) evaluate(times[i], x[i], y[i]);
  }

 private:
  const RobotParameters& robot_;
  MonotoneEvaluator zmpX_, zmpY_, zmpZ_, z_t_;
  std::array<std::array<MonotoneEvaluator, 3>, 2> feet_;
};

}  // namespace

HorizontalMotion collocateHorizontal(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                     const RobotParameters& robot, CollocationMode mode, double dt_coll,
                                     int residualSamplesPerSegment) {
  if (!(dt_coll > 0.0)) throw InvalidArgumentError("collocateHorizontal: dt_coll must be > 0 s");
  const double t0 = 0.0, tn = feet.endTime;
  const auto segments = static_cast<std::size_t>(std::max(2.0, std::ceil((tn - t0) / dt_coll - 1e-9)));
  HorizontalMotion result;
  for (std::size_t k = 0; k <= segments; ++k) result.knots.push_back(t0 + (tn - t0) * k / segments);
  result.knots.back() = tn;

  // Both axes' coefficients at the sites and the residual samples, in one sweep each.
  ThreeMassModel model(feet, zmp, z_t, robot);
  const std::vector<double> sites = collocationSites(result.knots);
  const std::vector<double> samples = residualSamplesPerSegment > 0
                                          ? residualSampleTimes(result.knots, residualSamplesPerSegment)
                                          : std::vector<double>{};
  std::vector<OdeCoefficients> siteX, siteY, sampleX, sampleY, endX(2), endY(2);
  model.evaluate(sites, siteX, siteY);
  model.evaluate(samples, sampleX, sampleY);
  model.evaluate(t0, endX[0], endY[0]);
  model.evaluate(tn, endX[1], endY[1]);

  for (int axis = 0; axis < 2; ++axis) {
    CollocationProblem problem;
    problem.knots = result.knots;
    const auto& atSites = axis == 0 ? siteX : siteY;
    const auto& atSamples = axis == 0 ? sampleX : sampleY;
    problem.coefficientBatch = [&, axis](const std::vector<double>& times, std::vector<OdeCoefficients>& out) {
      if (times == sites) {
        out = atSites;
      } else if (times == samples) {
        out = atSamples;
      } else {
        std::vector<OdeCoefficients> other;
        model.evaluate(times, axis == 0 ? out : other, axis == 0 ? other : out);
      }
    };
    // Standing still at both ends: the position that balances the model, F = tau / gamma.
    const auto& ends = axis == 0 ? endX : endY;
    problem.start = {ends[0].tau / ends[0].gamma, 0.0, 0.0};
    problem.end = {ends[1].tau / ends[1].gamma, 0.0, 0.0};
    const CollocationOptions options{residualSamplesPerSegment, CollocationSolver::kBlockLu};
    const CollocationResult r =
        mode == CollocationMode::kQuintic ? collocateQuintic(problem, options) : collocateCubic(problem, options);
    (axis == 0 ? result.x_t : result.y_t) = r.spline;
    (axis == 0 ? result.residualRmsX : result.residualRmsY) = r.residualRms;
  }
  return result;
}

}  // namespace wpg::planner
