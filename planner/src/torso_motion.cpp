#include "wpg/planner/torso_motion.h"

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

OdeCoefficients threeMassModelCoefficients(double t, int axis, const FootMotion& feet, const ZmpPlan& zmp,
                                           const PiecewisePolynomial& z_t, const RobotParameters& robot) {
  const double g = robot.gravity, m_t = robot.torsoMass, m_F = robot.footMass;
  const double zZmp = zmp.z.evaluate(t);
  const double zt = z_t.evaluate(t), ddzt = z_t.evaluate(t, 2);
  double feetTerm = 0.0, ddzFeet = 0.0;
  for (const FootTrajectory* f : {&feet.left, &feet.right}) {
    const PiecewisePolynomial& F = axis == 0 ? f->x : f->y;
    const double zF = f->z.evaluate(t), ddzF = f->z.evaluate(t, 2);
    feetTerm += m_F * (F.evaluate(t) * (ddzF + g) - (zF - zZmp) * F.evaluate(t, 2));
    ddzFeet += ddzF;
  }
  const double FZmp = axis == 0 ? zmp.x.evaluate(t) : zmp.y.evaluate(t);
  const double contactForce = m_t * (ddzt + g) + m_F * (ddzFeet + 2.0 * g);  // m (z''_CoM + g)
  return {m_t * (zt - zZmp), 0.0, -m_t * (ddzt + g), -FZmp * contactForce + feetTerm};
}

HorizontalMotion collocateHorizontal(const FootMotion& feet, const ZmpPlan& zmp, const PiecewisePolynomial& z_t,
                                     const RobotParameters& robot, CollocationMode mode, double dt_coll) {
  if (!(dt_coll > 0.0)) throw InvalidArgumentError("collocateHorizontal: dt_coll must be > 0 s");
  const double t0 = 0.0, tn = feet.endTime;
  const auto segments = static_cast<std::size_t>(std::max(2.0, std::ceil((tn - t0) / dt_coll - 1e-9)));
  HorizontalMotion result;
  for (std::size_t k = 0; k <= segments; ++k) result.knots.push_back(t0 + (tn - t0) * k / segments);
  result.knots.back() = tn;

  for (int axis = 0; axis < 2; ++axis) {
    CollocationProblem problem;
    problem.knots = result.knots;
    problem.coefficients = [&, axis](double t) { return threeMassModelCoefficients(t, axis, feet, zmp, z_t, robot); };
    // Standing still at both ends: the position that balances the model, F = tau / gamma.
    for (double t : {t0, tn}) {
      const OdeCoefficients c = problem.coefficients(t);
      BoundaryTriple& b = t == t0 ? problem.start : problem.end;
      b = {c.tau / c.gamma, 0.0, 0.0};
    }
    const CollocationResult r =
        mode == CollocationMode::kQuintic ? collocateQuintic(problem, {}) : collocateCubic(problem, {});
    (axis == 0 ? result.x_t : result.y_t) = r.spline;
    (axis == 0 ? result.residualRmsX : result.residualRmsY) = r.residualRms;
  }
  return result;
}

Eigen::Vector3d comFromThreeMassModel(double t, int derivative, const HorizontalMotion& horizontal,
                                      const PiecewisePolynomial& z_t, const FootMotion& feet,
                                      const RobotParameters& robot) {
  const Eigen::Vector3d torso(horizontal.x_t.evaluate(t, derivative), horizontal.y_t.evaluate(t, derivative),
                              z_t.evaluate(t, derivative));
  return (robot.torsoMass * torso +
          robot.footMass * (feet.left.position(t, derivative) + feet.right.position(t, derivative))) /
         robot.totalMass();
}

}  // namespace wpg::planner
