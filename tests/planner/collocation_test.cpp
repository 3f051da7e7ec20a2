#include "wpg/planner/collocation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "planner/spline_checks.h"
#include "wpg/error.h"

namespace wpg::planner {
namespace {

using testing::grid;
using testing::maxAtBreakpoints;
using testing::maxJump;

using Collocate = CollocationResult (*)(const CollocationProblem&, const CollocationOptions&);

// Manufactured solution F(t) = sin(1.3 t) + 0.4 cos(2.1 t) + 0.1 t^2 on [0, 3]: tau is chosen so
// that F solves the ODE, hence the six boundary conditions are consistent and collocation converges.
double F(double t, int d) {
  switch (d) {
    case 0:
      return std::sin(1.3 * t) + 0.4 * std::cos(2.1 * t) + 0.1 * t * t;
    case 1:
      return 1.3 * std::cos(1.3 * t) - 0.84 * std::sin(2.1 * t) + 0.2 * t;
    default:
      return -1.69 * std::sin(1.3 * t) - 1.764 * std::cos(2.1 * t) + 0.2;
  }
}

struct Manufactured {
  bool timeVarying;
  OdeCoefficients at(double t) const {
    OdeCoefficients c;
    if (timeVarying) {
      c.alpha = 1.0 + 0.3 * std::sin(t);
      c.beta = 0.2 * std::cos(0.7 * t);
      c.gamma = -(3.0 + std::cos(1.1 * t));
    } else {
      c.alpha = 2.0;  // F'' - 10 F: the unstable/stable pair of a linear inverted pendulum
      c.gamma = -20.0;
    }
    c.tau = c.alpha * F(t, 2) + c.beta * F(t, 1) + c.gamma * F(t, 0);
    return c;
  }
};

CollocationProblem manufacturedProblem(std::size_t segments, bool uniform, bool timeVarying) {
  CollocationProblem p;
  p.knots = testing::knots(0.0, 3.0, segments, uniform);
  const Manufactured m{timeVarying};
  p.coefficients = [m](double t) { return m.at(t); };
  p.start = {F(0.0, 0), F(0.0, 1), F(0.0, 2)};
  p.end = {F(3.0, 0), F(3.0, 1), F(3.0, 2)};
  return p;
}

/// max |F_spline^(d) - F^(d)| on a dense grid.
double maxError(const PiecewisePolynomial& s, int d) {
  double e = 0.0;
  for (double t : grid(0.0, 3.0, 3001)) e = std::max(e, std::abs(s.evaluate(t, d) - F(t, d)));
  return e;
}

struct Case {
  std::string name;
  Collocate method;
  double minimumOrder;
  std::size_t coarse;  // segments of the coarser of the two grids compared
};

class ConvergenceTest : public ::testing::TestWithParam<std::tuple<int, bool, bool>> {};

TEST_P(ConvergenceTest, OrderOfFAsKnotsHalve) {
  const auto [methodIndex, uniform, timeVarying] = GetParam();
  const Case cases[2] = {{"quintic", &collocateQuintic, 3.8, 32}, {"cubic", &collocateCubic, 1.8, 32}};
  const Case& c = cases[methodIndex];
  const auto coarse = c.method(manufacturedProblem(c.coarse, uniform, timeVarying), {});
  const auto fine = c.method(manufacturedProblem(2 * c.coarse, uniform, timeVarying), {});
  const double order = std::log2(maxError(coarse.spline, 0) / maxError(fine.spline, 0));
  const double derivativeOrder = std::log2(maxError(coarse.spline, 1) / maxError(fine.spline, 1));
  EXPECT_GE(order, c.minimumOrder) << c.name << " F, error " << maxError(fine.spline, 0);
  EXPECT_GE(derivativeOrder, c.minimumOrder - 0.3) << c.name << " F'";
  EXPECT_LT(fine.residualRms, coarse.residualRms) << "the residual shrinks with h";
  RecordProperty(c.name + (uniform ? "_uniform" : "_graded") + (timeVarying ? "_varying" : "_constant"),
                 std::to_string(order));
}

INSTANTIATE_TEST_SUITE_P(AllCases, ConvergenceTest,
                         ::testing::Combine(::testing::Values(0, 1), ::testing::Bool(), ::testing::Bool()),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param) == 0 ? "Quintic" : "Cubic") +
                                  (std::get<1>(info.param) ? "Uniform" : "Graded") +
                                  (std::get<2>(info.param) ? "VaryingCoefficients" : "ConstantCoefficients");
                         });

// An inconsistent (over-determined) problem: boundary conditions that no solution meets.
CollocationProblem inconsistentProblem(std::size_t segments) {
  CollocationProblem p;
  p.knots = testing::knots(0.0, 2.0, segments, false);
  p.coefficients = [](double t) { return OdeCoefficients{50.0 + 3.0 * std::sin(t), 0.0, -540.0 - 20.0 * t, 30.0 * t}; };
  p.start = {0.1, 0.0, 0.0};
  p.end = {0.35, 0.2, -1.0};
  return p;
}

TEST(Collocation, BoundaryConditionsHoldAndTheOdeHoldsAtTheSites) {
  for (Collocate method : {&collocateQuintic, &collocateCubic}) {
    const auto p = inconsistentProblem(23);
    const auto r = method(p, {});
    const auto& s = r.spline;
    EXPECT_NEAR(s.evaluate(0.0, 0), p.start.value, 1e-9);
    EXPECT_NEAR(s.evaluate(0.0, 1), p.start.derivative, 1e-9);
    EXPECT_NEAR(s.evaluate(0.0, 2), p.start.second, 1e-9);
    EXPECT_NEAR(s.evaluate(2.0, 0), p.end.value, 1e-9);
    EXPECT_NEAR(s.evaluate(2.0, 1), p.end.derivative, 1e-9);
    EXPECT_NEAR(s.evaluate(2.0, 2), p.end.second, 1e-9);
    for (std::size_t i = 1; i + 1 < p.knots.size(); ++i) {
      const double t = p.knots[i];
      const auto c = p.coefficients(t);
      const double residual = c.alpha * s.evaluate(t, 2) + c.beta * s.evaluate(t, 1) + c.gamma * s.evaluate(t) - c.tau;
      EXPECT_NEAR(residual, 0.0, 1e-9 * std::abs(c.gamma)) << "site " << i;
    }
    EXPECT_GT(r.residualRms, 0.0) << "no spline solves an inconsistent problem everywhere";
  }
}

TEST(Collocation, QuinticIsC4AndCubicIsC2) {
  const auto p = inconsistentProblem(40);
  const auto quintic = collocateQuintic(p, {});
  for (int d = 0; d <= 4; ++d) {
    EXPECT_LT(maxJump(quintic.spline, d), 1e-9 * (1.0 + maxAtBreakpoints(quintic.spline, d))) << "derivative " << d;
  }
  EXPECT_GT(maxJump(quintic.spline, 5), 1e-6 * maxAtBreakpoints(quintic.spline, 5));
  const auto cubic = collocateCubic(p, {});
  EXPECT_EQ(cubic.spline.segmentCount(), 42u) << "40 segments plus two virtual knots";
  for (int d = 0; d <= 2; ++d) {
    EXPECT_LT(maxJump(cubic.spline, d), 1e-9 * (1.0 + maxAtBreakpoints(cubic.spline, d))) << "derivative " << d;
  }
  EXPECT_GT(maxJump(cubic.spline, 3), 1e-6 * maxAtBreakpoints(cubic.spline, 3));
}

TEST(Collocation, DerivativesAreConsistentWithCentralDifferences) {
  const auto r = collocateQuintic(inconsistentProblem(20), {});
  const double step = 1e-5;
  for (double t : grid(0.05, 1.95, 39)) {
    for (int d = 1; d <= 4; ++d) {
      const double fd = (r.spline.evaluate(t + step, d - 1) - r.spline.evaluate(t - step, d - 1)) / (2 * step);
      EXPECT_NEAR(r.spline.evaluate(t, d), fd, 1e-5 * (1.0 + std::abs(fd))) << "t " << t << " d " << d;
    }
  }
}

/// max over a dense grid and derivatives 0..2 of |a - b|, and of |b|.
std::pair<double, double> difference(const PiecewisePolynomial& a, const PiecewisePolynomial& b, std::size_t samples) {
  double scale = 0.0, diff = 0.0;
  for (double t : grid(b.startTime(), b.endTime(), samples)) {
    for (int d = 0; d <= 2; ++d) {
      scale = std::max(scale, std::abs(b.evaluate(t, d)));
      diff = std::max(diff, std::abs(a.evaluate(t, d) - b.evaluate(t, d)));
    }
  }
  return {diff, scale};
}

// The O(n) solvers against the dense QR oracle of the (for the quintic: unreduced) system.
TEST(Collocation, LinearTimeSolversEqualDenseReferenceUpTo200Segments) {
  for (Collocate method : {&collocateQuintic, &collocateCubic}) {
    for (std::size_t n : {2u, 3u, 5u, 17u, 64u, 128u, 200u}) {
      for (bool uniform : {true, false}) {
        CollocationProblem p = inconsistentProblem(n);
        p.knots = testing::knots(0.0, 0.1 * n, n, uniform);  // the planner's 0.1 s spacing
        const auto dense = method(p, {8, CollocationSolver::kDenseQr});
        for (auto solver : {CollocationSolver::kBlockLu, CollocationSolver::kBandedLu}) {
          const auto fast = method(p, {8, solver});
          EXPECT_EQ(fast.solverUsed, solver);
          const auto [diff, scale] = difference(fast.spline, dense.spline, 20 * n + 1);
          EXPECT_LE(diff, 1e-9 * scale) << n << " segments, uniform " << uniform;
          EXPECT_NEAR(fast.residualRms, dense.residualRms, 1e-9 * (1.0 + dense.residualRms));
        }
      }
    }
  }
}

// Several right-hand sides at once equal one collocateQuintic each (1e-10 relative), on uniform and
// non-uniform knots; a right-hand side with the wrong number of tau values is refused.
TEST(Collocation, SharedQuinticEqualsOneCollocationPerRightHandSide) {
  for (std::size_t n : {2u, 5u, 64u, 200u}) {
    for (bool uniform : {true, false}) {
      CollocationProblem p = inconsistentProblem(n);
      p.knots = testing::knots(0.0, 0.1 * n, n, uniform);
      const std::vector<double> sites = collocationSites(p.knots);
      std::vector<CollocationRhs> rhs(3);
      std::vector<CollocationProblem> singles(3, p);
      for (std::size_t j = 0; j < 3; ++j) {
        for (double t : sites) rhs[j].tauAtSites.push_back(p.coefficients(t).tau * (1.0 + j) + 10.0 * j * std::sin(t));
        rhs[j].start = {0.1 * j, -0.2 * j, 0.3};
        rhs[j].end = {-0.1, 0.05 * j, 0.0};
        const std::vector<double> tau = rhs[j].tauAtSites;
        const auto base = p.coefficients;
        singles[j].coefficients = nullptr;
        singles[j].coefficientBatch = [tau, base](const std::vector<double>& times, std::vector<OdeCoefficients>& out) {
          out.resize(times.size());
          for (std::size_t i = 0; i < times.size(); ++i) out[i] = base(times[i]), out[i].tau = tau[i];
        };
        singles[j].start = rhs[j].start;
        singles[j].end = rhs[j].end;
      }
      const std::vector<PiecewisePolynomial> shared = collocateQuinticShared(p, rhs);
      ASSERT_EQ(shared.size(), 3u);
      for (std::size_t j = 0; j < 3; ++j) {
        const auto one = collocateQuintic(singles[j], {0, CollocationSolver::kBlockLu});
        const auto [diff, scale] = difference(shared[j], one.spline, 20 * n + 1);
        EXPECT_LE(diff, 1e-10 * scale) << n << " segments, uniform " << uniform << ", rhs " << j;
      }
    }
  }
  CollocationProblem p = inconsistentProblem(5);
  std::vector<CollocationRhs> wrong(1);
  wrong[0].tauAtSites = {1.0, 2.0};
  EXPECT_THROW(collocateQuinticShared(p, wrong), InvalidArgumentError);
}

// The triples are the splines' (F, F', F'') at the interior knots, and a linear combination of
// triples makes the spline of the combined right-hand sides (superposition, 1e-10 relative).
TEST(Collocation, SharedTriplesCombineLinearly) {
  CollocationProblem p = inconsistentProblem(40);
  const std::vector<double> sites = collocationSites(p.knots);
  std::vector<CollocationRhs> rhs(3);
  for (std::size_t j = 0; j < 2; ++j) {
    for (double t : sites) rhs[j].tauAtSites.push_back(p.coefficients(t).tau * (1.0 + j) + 3.0 * j * std::cos(t));
    rhs[j].start = {0.1 + j, -0.2 * j, 0.3};
    rhs[j].end = {-0.1, 0.05 * j, 0.0};
  }
  const double w = -0.7;  // rhs 2 = rhs 0 + w rhs 1
  for (std::size_t i = 0; i < sites.size(); ++i)
    rhs[2].tauAtSites.push_back(rhs[0].tauAtSites[i] + w * rhs[1].tauAtSites[i]);
  rhs[2].start = {rhs[0].start.value + w * rhs[1].start.value, rhs[0].start.derivative + w * rhs[1].start.derivative,
                  rhs[0].start.second + w * rhs[1].start.second};
  rhs[2].end = {rhs[0].end.value + w * rhs[1].end.value, rhs[0].end.derivative + w * rhs[1].end.derivative,
                rhs[0].end.second + w * rhs[1].end.second};
  const auto triples = collocateQuinticSharedTriples(p, rhs);
  const auto splines = collocateQuinticShared(p, rhs);
  ASSERT_EQ(triples.size(), 3u);
  for (std::size_t i = 1; i + 1 < p.knots.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(triples[0][3 * (i - 1) + d], splines[0].evaluate(p.knots[i], d),
                  1e-12 * (1.0 + std::abs(triples[0][3 * (i - 1) + d])));
    }
  }
  std::vector<double> combined(triples[0]);
  for (std::size_t k = 0; k < combined.size(); ++k) combined[k] += w * triples[1][k];
  const PiecewisePolynomial sum = quinticSplineOfTriples(p.knots, combined, rhs[2].start, rhs[2].end);
  const auto [diff, scale] = difference(sum, splines[2], 2001);
  EXPECT_LE(diff, 1e-10 * scale);
  combined.pop_back();
  EXPECT_THROW(quinticSplineOfTriples(p.knots, combined, rhs[2].start, rhs[2].end), InvalidArgumentError);
}

// Beyond the reach of the dense oracle: block LU (no pivoting) against banded LU with partial
// pivoting on long horizons of eq. (5)-like problems (m_t z_t ~ 50 kg m, 0.1 s knots).
TEST(Collocation, BlockLuEqualsPivotingLuOnLongHorizons) {
  for (Collocate method : {&collocateQuintic, &collocateCubic}) {
    for (std::size_t n : {2000u, 17600u}) {
      CollocationProblem p = inconsistentProblem(n);
      p.knots = testing::knots(0.0, 0.1 * n, n, false);
      const double horizon = 0.1 * n;
      p.coefficients = [horizon](double t) {
        const double x = t / horizon;
        return OdeCoefficients{54.0 * (0.9 + 0.05 * std::sin(40.0 * x)), 0.0, -54.0 * 9.81 * (1.0 + 0.1 * x),
                               300.0 * std::sin(60.0 * x)};
      };
      const auto block = method(p, {0, CollocationSolver::kBlockLu});
      const auto pivoting = method(p, {0, CollocationSolver::kBandedLu});
      EXPECT_EQ(block.solverUsed, CollocationSolver::kBlockLu) << "no fallback expected on these systems";
      EXPECT_EQ(pivoting.solverUsed, CollocationSolver::kBandedLu);
      const auto [diff, scale] = difference(block.spline, pivoting.spline, 4 * n + 1);
      EXPECT_LE(diff, 1e-9 * scale) << n << " segments";
    }
  }
}

TEST(Collocation, ResidualRmsIsTheRmsOfTheOdeResidual) {
  // s(t) = t^2 exactly; for F'' + F = 2 + t^2 + c the residual is -c everywhere.
  const auto s = interpolateQuintic({0.0, 0.5, 1.0}, {0.0, 0.25, 1.0}, {0.0, 0.0, 2.0}, {1.0, 2.0, 2.0});
  const OdeCoefficientFunction f = [](double t) { return OdeCoefficients{1.0, 0.0, 1.0, 2.0 + t * t + 0.75}; };
  EXPECT_NEAR(odeResidualRms(s, {0.0, 0.5, 1.0}, f, 7), 0.75, 1e-12);
  EXPECT_THROW(odeResidualRms(s, {0.0, 1.0}, f, 0), InvalidArgumentError);
  const auto r = collocateQuintic(inconsistentProblem(10), {0, CollocationSolver::kBlockLu});
  EXPECT_TRUE(std::isnan(r.residualRms));
  EXPECT_EQ(r.residualSamples, 0u);
}

template <class Error>
void expectError(Collocate method, const CollocationProblem& p, const std::string& fragment) {
  try {
    method(p, {});
    FAIL() << "no exception, expected one mentioning '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Collocation, RejectsBadInputWithAClearMessage) {
  for (Collocate method : {&collocateQuintic, &collocateCubic}) {
    auto p = inconsistentProblem(4);
    p.knots = {0.0, 1.0};
    expectError<InvalidArgumentError>(method, p, "at least 3 knots");
    p = inconsistentProblem(4);
    p.knots[2] = p.knots[1];
    expectError<InvalidArgumentError>(method, p, "increase strictly");
    p = inconsistentProblem(4);
    p.knots[3] = NAN;
    expectError<InvalidArgumentError>(method, p, "knot 3 is not finite");
    p = inconsistentProblem(4);
    p.end.derivative = INFINITY;
    expectError<InvalidArgumentError>(method, p, "end derivative boundary condition");
    p = inconsistentProblem(4);
    p.coefficients = [](double t) { return OdeCoefficients{1.0, 0.0, t > 0.9 ? NAN : -1.0, 0.0}; };
    expectError<InvalidArgumentError>(method, p, "gamma at the collocation site");
    p = inconsistentProblem(4);
    p.coefficients = [](double t) { return OdeCoefficients{t > 0.9 && t < 1.1 ? 0.0 : 1.0, 0.0, -1.0, 0.0}; };
    expectError<InvalidArgumentError>(method, p, "alpha vanishes at the collocation site t = 1 s");
    p = inconsistentProblem(4);
    p.coefficients = nullptr;
    expectError<InvalidArgumentError>(method, p, "no coefficient function");
  }
}

TEST(Collocation, DetectsSingularSystems) {
  // Two segments of length 1, F'' + gamma F = 0: the collocation matrix is singular for
  // gamma = 20/3 (quintic: det of [[120, 0, 18], [0, -384, 0], [gamma, 0, 1]] vanishes) and for
  // gamma = 12 (cubic with virtual knots at 0.5 and 1.5; worked out in the header's scheme).
  const struct {
    Collocate method;
    double gamma;
  } cases[2] = {{&collocateQuintic, 20.0 / 3.0}, {&collocateCubic, 12.0}};
  for (const auto& c : cases) {
    CollocationProblem p;
    p.knots = {0.0, 1.0, 2.0};
    const double gamma = c.gamma;
    p.coefficients = [gamma](double) { return OdeCoefficients{1.0, 0.0, gamma, 0.0}; };
    for (auto solver : {CollocationSolver::kBlockLu, CollocationSolver::kBandedLu, CollocationSolver::kDenseQr}) {
      EXPECT_THROW(c.method(p, {8, solver}), SingularSystemError) << "gamma " << gamma;
    }
    // A nearby gamma is regular: the singularity is a property of the equations.
    const double regular = gamma + 0.5;
    p.coefficients = [regular](double) { return OdeCoefficients{1.0, 0.0, regular, 0.0}; };
    EXPECT_NO_THROW(c.method(p, {}));
  }
}

}  // namespace
}  // namespace wpg::planner
