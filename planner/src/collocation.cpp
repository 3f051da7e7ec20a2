#include "wpg/planner/collocation.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "spline_equations.h"
#include "wpg/error.h"
#include "wpg/planner/banded_lu.h"
#include "wpg/planner/block_tridiagonal.h"

namespace wpg::planner {
namespace {

/// Dense counterpart of BandedSystem for the QR oracle.
struct DenseSystem {
  explicit DenseSystem(std::size_t n) : matrix(Eigen::MatrixXd::Zero(n, n)), rhs(Eigen::VectorXd::Zero(n)) {}
  void add(std::size_t i, std::size_t j, double value) { matrix(i, j) += value; }
  void addRhs(std::size_t i, double value) { rhs(i) += value; }

  std::vector<double> solve(const char* where) const {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(matrix);
    qr.setThreshold(kSingularTolerance);
    if (qr.rank() < matrix.rows()) {
      throw SingularSystemError(std::string(where) + ": the collocation matrix is singular to working precision");
    }
    const Eigen::VectorXd x = qr.solve(rhs);
    return std::vector<double>(x.data(), x.data() + x.size());
  }

  Eigen::MatrixXd matrix;
  Eigen::VectorXd rhs;
};

std::string timeText(double t) {
  std::ostringstream s;
  s.precision(12);
  s << t;
  return s.str();
}

void checkProblem(const char* where, const CollocationProblem& problem, const CollocationOptions& options) {
  detail::checkKnots(where, problem.knots, 3);
  if (!problem.coefficients == !problem.coefficientBatch) {
    throw InvalidArgumentError(std::string(where) + (problem.coefficients
                                                         ? ": both a coefficient function and a batch given"
                                                         : ": no coefficient function given"));
  }
  const char* names[3] = {"value", "derivative", "second derivative"};
  for (int end = 0; end < 2; ++end) {
    const BoundaryTriple& b = end == 0 ? problem.start : problem.end;
    const double v[3] = {b.value, b.derivative, b.second};
    for (int d = 0; d < 3; ++d) {
      detail::checkFinite(where, v[d],
                          [&] { return std::string(end == 0 ? "start " : "end ") + names[d] + " boundary condition"; });
    }
  }
  if (options.residualSamplesPerSegment < 0) {
    throw InvalidArgumentError(std::string(where) + ": residualSamplesPerSegment must be >= 0, got " +
                               std::to_string(options.residualSamplesPerSegment));
  }
}

/// The coefficients at all `times`, from whichever form the problem gives.
std::vector<OdeCoefficients> coefficientsAt(const CollocationProblem& problem, const std::vector<double>& times) {
  std::vector<OdeCoefficients> c(times.size());
  if (problem.coefficientBatch) {
    problem.coefficientBatch(times, c);
  } else {
    for (std::size_t i = 0; i < times.size(); ++i) c[i] = problem.coefficients(times[i]);
  }
  return c;
}

/// Checks the coefficients c at site t: all finite and alpha not vanishing relative to the other
/// terms on the length scale `s` of the neighbouring segments.
const OdeCoefficients& checkedSite(const char* where, const OdeCoefficients& c, double t, double s) {
  auto at = [t] { return " at the collocation site t = " + timeText(t) + " s"; };
  detail::checkFinite(where, c.alpha, [&] { return "alpha" + at(); });
  detail::checkFinite(where, c.beta, [&] { return "beta" + at(); });
  detail::checkFinite(where, c.gamma, [&] { return "gamma" + at(); });
  detail::checkFinite(where, c.tau, [&] { return "tau" + at(); });
  const double reference = std::max(std::abs(c.beta) * s, std::abs(c.gamma) * s * s);
  if (c.alpha == 0.0 || std::abs(c.alpha) <= 1e-12 * reference) {
    throw InvalidArgumentError(std::string(where) + ": alpha vanishes" + at() + " (alpha = " + timeText(c.alpha) +
                               "); the ODE is not second order there");
  }
  return c;
}

/// The coefficients at the sites t_1..t_{n-1}, checked, as site[1..n-1] (site[0], site[n] unused).
std::vector<OdeCoefficients> checkedSites(const char* where, const CollocationProblem& problem,
                                          const detail::KnotScales& scales) {
  const std::vector<double>& t = problem.knots;
  const std::size_t n = t.size() - 1;
  const std::vector<OdeCoefficients> atSites = coefficientsAt(problem, collocationSites(t));
  std::vector<OdeCoefficients> site(n + 1);
  for (std::size_t i = 1; i < n; ++i) site[i] = checkedSite(where, atSites[i - 1], t[i], scales.scale[i]);
  return site;
}

/// RMS of the residual of `spline` at `times` with coefficients c.
double residualRms(const PiecewisePolynomial& spline, const std::vector<double>& times,
                   const std::vector<OdeCoefficients>& c) {
  MonotoneEvaluator evaluator(spline);
  double sum = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto f = evaluator.evaluateUpToSecond(times[i]);
    const double r = c[i].alpha * f[2] + c[i].beta * f[1] + c[i].gamma * f[0] - c[i].tau;
    sum += r * r;
  }
  return std::sqrt(sum / static_cast<double>(times.size()));
}

CollocationResult finish(const char* where, PiecewisePolynomial spline, CollocationSolver used,
                         const CollocationProblem& problem, const CollocationOptions& options) {
  CollocationResult result;
  result.spline = std::move(spline);
  result.solverUsed = used;
  if (options.residualSamplesPerSegment == 0) {
    result.residualRms = std::numeric_limits<double>::quiet_NaN();
    result.residualSamples = 0;
  } else {
    const std::vector<double> times = residualSampleTimes(problem.knots, options.residualSamplesPerSegment);
    result.residualRms = residualRms(result.spline, times, coefficientsAt(problem, times));
    result.residualSamples = times.size();
    if (!std::isfinite(result.residualRms)) {
      throw InvalidArgumentError(std::string(where) +
                                 ": the ODE residual is not finite (coefficients between the sites "
                                 "are NaN or inf)");
    }
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Quintic

/// The quintic collocation equations in unreduced form: unknowns (F_i, s_i F'_i, s_i^2 F''_i) per
/// interior knot, rows C3 * s_i^3, C4 * s_i^4 and ODE * s_i^2 / alpha_i.
std::vector<double> solveQuinticDense(const detail::KnotScales& k, const std::vector<OdeCoefficients>& site,
                                      const BoundaryTriple& start, const BoundaryTriple& end) {
  const std::size_t n = k.inverseLength.size();
  const std::vector<double>& s = k.scale;
  DenseSystem system(3 * (n - 1));
  const double known[2][3] = {{start.value, start.derivative, start.second}, {end.value, end.derivative, end.second}};
  for (std::size_t i = 1; i < n; ++i) {
    const auto jumps = detail::scaledQuinticKnotJumps(k, i);
    for (int r = 0; r < 2; ++r) {
      const std::size_t row = 3 * (i - 1) + r;
      for (std::size_t j = i - 1; j <= i + 1; ++j) {
        for (int order = 0; order < 3; ++order) {
          const double c = jumps.coefficient[r][3 * (j - (i - 1)) + order];
          if (j == 0 || j == n) {
            system.addRhs(row, -c * known[j == 0 ? 0 : 1][order]);
          } else {
            system.add(row, 3 * (j - 1) + order, c / std::pow(s[j], order));
          }
        }
      }
    }
    const OdeCoefficients& c = site[i];
    const std::size_t row = 3 * (i - 1) + 2;
    system.add(row, row - 2, c.gamma * s[i] * s[i] / c.alpha);
    system.add(row, row - 1, c.beta * s[i] / c.alpha);
    system.add(row, row, 1.0);
    system.addRhs(row, c.tau * s[i] * s[i] / c.alpha);
  }
  std::vector<double> x = system.solve("collocateQuintic (dense QR)");
  for (std::size_t i = 1; i < n; ++i) {
    x[3 * (i - 1) + 1] /= s[i];
    x[3 * (i - 1) + 2] /= s[i] * s[i];
  }
  return x;
}

/// Block row i - 1 of the reduced quintic system (unknowns (F_q, s_q F'_q) of the interior knots,
/// F''_q substituted from the ODE row): its blocks from alpha, beta, gamma at the sites, and its
/// right-hand side as weights on the end triples and on tau at the neighbouring sites, so that
/// one assembly serves any number of right-hand sides.
struct QuinticRow {
  Eigen::Matrix2d block[3];   ///< L, D, U
  double endWeight[2][3][3];  ///< [row r][offset + 1] on (F, F', F'') of an end (offsets at 0 or n)
  double tauWeight[2][3];     ///< [row r][offset + 1] on tau at an interior site

  /// b = -(end weights . end triples) - (tau weights . tau), tau[o] at site i - 1 + o (ends unused).
  Eigen::Vector2d rhs(const BoundaryTriple& start, const BoundaryTriple& end, const double tau[3], std::size_t i,
                      std::size_t n) const {
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (int offset = -1; offset <= 1; ++offset) {
      const std::size_t q = i + offset;
      for (int r = 0; r < 2; ++r) {
        if (q == 0 || q == n) {
          const BoundaryTriple& e = q == 0 ? start : end;
          const double* w = endWeight[r][offset + 1];
          b(r) -= w[0] * e.value + w[1] * e.derivative + w[2] * e.second;
        } else {
          b(r) -= tauWeight[r][offset + 1] * tau[offset + 1];
        }
      }
    }
    return b;
  }
};

QuinticRow quinticRow(const detail::KnotScales& k, const std::vector<OdeCoefficients>& site, std::size_t i) {
  const std::size_t n = k.inverseLength.size();
  const auto jumps = detail::scaledQuinticKnotJumps(k, i);
  QuinticRow row;
  for (int offset = -1; offset <= 1; ++offset) {
    const std::size_t q = i + offset;
    Eigen::Matrix2d& block = row.block[offset + 1];
    block.setZero();
    for (int r = 0; r < 2; ++r) {
      const double* c = &jumps.coefficient[r][3 * (offset + 1)];
      const double cy = c[0], cd = c[1], ca = c[2];
      row.tauWeight[r][offset + 1] = 0.0;
      for (int d = 0; d < 3; ++d) row.endWeight[r][offset + 1][d] = c[d];
      if (q == 0 || q == n) continue;
      const OdeCoefficients& o = site[q];
      const double inverseAlpha = 1.0 / o.alpha;
      block(r, 0) = cy - ca * o.gamma * inverseAlpha;
      block(r, 1) = (cd - ca * o.beta * inverseAlpha) * k.inverseScale[q];
      row.tauWeight[r][offset + 1] = ca * inverseAlpha;
    }
  }
  return row;
}

/// The knot triples (F, F', F'') of the interior knots from the reduced unknowns (F_i, s_i F'_i)
/// (unknown(i), a 2-vector), F''_i from the ODE row with tau(i) at site i.
template <class Unknown, class Tau>
std::vector<double> quinticTriples(const detail::KnotScales& k, const std::vector<OdeCoefficients>& site,
                                   Unknown&& unknown, Tau&& tau) {
  const std::size_t n = k.inverseLength.size();
  std::vector<double> triples;
  triples.reserve(3 * (n - 1));
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Vector2d x = unknown(i);
    const double y = x(0), d = x(1) * k.inverseScale[i];
    const OdeCoefficients& o = site[i];
    triples.push_back(y);
    triples.push_back(d);
    triples.push_back((tau(i) - o.beta * d - o.gamma * y) / o.alpha);
  }
  return triples;
}

/// The same equations with F''_i = (tau_i - beta_i F'_i - gamma_i F_i) / alpha_i substituted:
/// unknowns (F_i, s_i F'_i), block row i - 1 = the C3 * s_i^3 and C4 * s_i^4 rows of knot i.
std::vector<double> solveQuinticBlock(const detail::KnotScales& k, const std::vector<OdeCoefficients>& site,
                                      const BoundaryTriple& start, const BoundaryTriple& end,
                                      CollocationSolver& solver) {
  const std::size_t n = k.inverseLength.size();
  auto assembleKnot = [&](std::size_t row, BlockRow& equations) {
    const std::size_t i = row + 1;
    const QuinticRow q = quinticRow(k, site, i);
    for (int offset = -1; offset <= 1; ++offset) equations.block(offset) += q.block[offset + 1];
    const double tau[3] = {site[i - 1].tau, site[i].tau, site[i + 1].tau};
    equations.b += q.rhs(start, end, tau, i, n);
  };
  const BlockTridiagonalSolution solution = solveBlockTridiagonal(
      n - 1, assembleKnot,
      solver == CollocationSolver::kBlockLu ? BlockTridiagonalSolver::kBlockLu : BlockTridiagonalSolver::kBandedLu);
  if (solution.solvedBy == BlockTridiagonalSolver::kBandedLu) solver = CollocationSolver::kBandedLu;
  return quinticTriples(
      k, site, [&](std::size_t i) { return Eigen::Vector2d(solution.x[2 * (i - 1)], solution.x[2 * (i - 1) + 1]); },
      [&](std::size_t i) { return site[i].tau; });
}

// ---------------------------------------------------------------------------------------------
// Cubic

/// The cubic collocation equations, one block row per inner spline knot. Spline knots u_0..u_N,
/// N = n + 2: u_0 = t_0, u_1 virtual, u_k = t_{k-1} for k = 2..N-2, u_{N-1} virtual, u_N = t_n.
/// Unknowns of inner knot k = 1..N-1 (block row k - 1): (F_k, s_k^2 M_k).
struct CubicCollocationRows {
  const std::vector<double>& u;
  const std::vector<double>& s;
  const std::vector<OdeCoefficients>& site;
  const BoundaryTriple& start;
  const BoundaryTriple& end;

  enum Kind { kValue = 0, kMoment = 1 };

  void operator()(std::size_t blockRow, BlockRow& eq) const {
    const std::size_t N = u.size() - 1, k = blockRow + 1;
    // coefficient * (F_j or M_j) in row r, known end values moved to the right-hand side.
    auto term = [&](int r, std::size_t j, Kind kind, double coefficient) {
      if (j == 0 || j == N) {
        const BoundaryTriple& b = j == 0 ? start : end;
        eq.b(r) -= coefficient * (kind == kValue ? b.value : b.second);
      } else {
        eq.block(static_cast<int>(j) - static_cast<int>(k))(r, kind) +=
            kind == kValue ? coefficient : coefficient / (s[j] * s[j]);
      }
    };
    // weight * F'(u_j^-) (from segment j-1) or weight * F'(u_j^+) (from segment j).
    auto slopeFromLeft = [&](int r, std::size_t j, double weight) {
      const double g = u[j] - u[j - 1];
      term(r, j, kValue, weight / g);
      term(r, j - 1, kValue, -weight / g);
      term(r, j - 1, kMoment, weight * g / 6.0);
      term(r, j, kMoment, weight * g / 3.0);
    };
    auto slopeFromRight = [&](int r, std::size_t j, double weight) {
      const double g = u[j + 1] - u[j];
      term(r, j + 1, kValue, weight / g);
      term(r, j, kValue, -weight / g);
      term(r, j, kMoment, -weight * g / 3.0);
      term(r, j + 1, kMoment, -weight * g / 6.0);
    };
    // C1 at u_k, scaled by s_k: s_k (F'(u_k^-) - F'(u_k^+)) = 0.
    auto continuity = [&](int r) {
      slopeFromLeft(r, k, s[k]);
      slopeFromRight(r, k, -s[k]);
    };

    if (k == 1) {
      // F'(t_0) = F'_0, scaled by the first segment length; C1 at the first virtual knot.
      const double g = u[1] - u[0];
      slopeFromRight(0, 0, g);
      eq.b(0) += g * start.derivative;
      continuity(1);
    } else if (k == N - 1) {
      // C1 at the last virtual knot; F'(t_n) = F'_n, scaled by the last segment length.
      continuity(0);
      const double g = u[N] - u[N - 1];
      slopeFromLeft(1, N, g);
      eq.b(1) += g * end.derivative;
    } else {
      // C1 and the ODE at the original knot t_{k-1} = u_k, the latter scaled by s_k^2 / alpha.
      continuity(0);
      const OdeCoefficients& c = site[k - 1];
      const double w = s[k] * s[k] / c.alpha;
      term(1, k, kMoment, w * c.alpha);
      term(1, k, kValue, w * c.gamma);
      slopeFromLeft(1, k, 0.5 * w * c.beta);
      slopeFromRight(1, k, 0.5 * w * c.beta);
      eq.b(1) += w * c.tau;
    }
  }
};

/// The dense matrix of m block rows, for the QR oracle.
template <class AssembleRow>
DenseSystem denseFromBlockRows(std::size_t m, const AssembleRow& assembleRow) {
  DenseSystem dense(2 * m);
  for (std::size_t i = 0; i < m; ++i) {
    BlockRow row;
    row.setZero();
    assembleRow(i, row);
    for (int offset = -1; offset <= 1; ++offset) {
      if ((offset < 0 && i == 0) || (offset > 0 && i + 1 == m)) continue;
      for (std::size_t r = 0; r < 2; ++r) {
        for (std::size_t c = 0; c < 2; ++c) dense.add(2 * i + r, 2 * (i + offset) + c, row.block(offset)(r, c));
      }
    }
    dense.addRhs(2 * i, row.b(0));
    dense.addRhs(2 * i + 1, row.b(1));
  }
  return dense;
}

/// The C2 quintic spline of the knot triples: `start`, the interior ones (3 per knot), `end`.
PiecewisePolynomial quinticSpline(const std::vector<double>& t, const detail::KnotScales& k,
                                  const std::vector<double>& triples, const BoundaryTriple& start,
                                  const BoundaryTriple& end) {
  const std::size_t n = t.size() - 1;
  auto triple = [&](std::size_t k) -> BoundaryTriple {
    if (k == 0) return start;
    if (k == n) return end;
    return {triples[3 * (k - 1)], triples[3 * (k - 1) + 1], triples[3 * (k - 1) + 2]};
  };
  std::vector<Polynomial> segments;
  segments.reserve(n);
  BoundaryTriple left = triple(0);
  for (std::size_t i = 0; i < n; ++i) {
    const BoundaryTriple right = triple(i + 1);
    segments.push_back(Polynomial::quinticHermite(t[i + 1] - t[i], k.inverseLength[i], left.value, left.derivative,
                                                  left.second, right.value, right.derivative, right.second));
    left = right;
  }
  return PiecewisePolynomial(t, std::move(segments));
}

/// Whether x solves the block rows (L, D, U, b[i * K + j]) to a componentwise backward error of
/// kBlockLuBackwardError, as the block LU checks it.
bool accurate(const std::vector<Eigen::Matrix2d>& L, const std::vector<Eigen::Matrix2d>& D,
              const std::vector<Eigen::Matrix2d>& U, const std::vector<Eigen::Vector2d>& b, std::size_t K,
              std::size_t j, const std::vector<Eigen::Vector2d>& x) {
  const std::size_t m = D.size();
  for (std::size_t i = 0; i < m; ++i) {
    Eigen::Vector2d residual = b[i * K + j] - D[i] * x[i];
    Eigen::Vector2d magnitude = b[i * K + j].cwiseAbs() + D[i].cwiseAbs() * x[i].cwiseAbs();
    if (i > 0) residual -= L[i] * x[i - 1], magnitude += L[i].cwiseAbs() * x[i - 1].cwiseAbs();
    if (i + 1 < m) residual -= U[i] * x[i + 1], magnitude += U[i].cwiseAbs() * x[i + 1].cwiseAbs();
    if (!(std::abs(residual(0)) <= kBlockLuBackwardError * magnitude(0) &&
          std::abs(residual(1)) <= kBlockLuBackwardError * magnitude(1))) {
      return false;
    }
  }
  return true;
}

/// solveQuinticBlock for K right-hand sides that share alpha, beta, gamma (`site`; tau from
/// rhs[j]): one block Thomas elimination from the top, K substitutions. Empty when a pivot block
/// is near singular or a solution's componentwise backward error exceeds kBlockLuBackwardError
/// (the caller then solves each on its own).
std::vector<std::vector<double>> solveQuinticShared(const detail::KnotScales& k,
                                                    const std::vector<OdeCoefficients>& site,
                                                    const std::vector<CollocationRhs>& rhs) {
  const std::size_t n = k.inverseLength.size(), m = n - 1, K = rhs.size();
  std::vector<Eigen::Matrix2d> L(m), D(m), U(m);
  std::vector<Eigen::Vector2d> b(m * K);  // b[i * K + j]
  for (std::size_t row = 0; row < m; ++row) {
    const std::size_t i = row + 1;
    const QuinticRow q = quinticRow(k, site, i);
    L[row] = q.block[0], D[row] = q.block[1], U[row] = q.block[2];
    for (std::size_t j = 0; j < K; ++j) {
      const std::vector<double>& tau = rhs[j].tauAtSites;  // site q at tau[q - 1]
      const double near[3] = {i > 1 ? tau[i - 2] : 0.0, tau[i - 1], i + 1 < n ? tau[i] : 0.0};
      b[row * K + j] = q.rhs(rhs[j].start, rhs[j].end, near, i, n);
    }
  }
  // Forward: S_i = D_i - L_i G_{i-1}, G_i = S_i^-1 U_i, g_i = S_i^-1 (b_i - L_i g_{i-1}).
  std::vector<Eigen::Matrix2d> G(m);
  std::vector<Eigen::Vector2d> g(m * K);
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Matrix2d S = i == 0 ? D[i] : Eigen::Matrix2d(D[i] - L[i] * G[i - 1]);
    const double det = S(0, 0) * S(1, 1) - S(0, 1) * S(1, 0);
    if (!(std::abs(det) > kBlockPivotTolerance * (std::abs(S(0, 0) * S(1, 1)) + std::abs(S(0, 1) * S(1, 0))))) {
      return {};
    }
    Eigen::Matrix2d inverse;
    inverse << S(1, 1), -S(0, 1), -S(1, 0), S(0, 0);
    inverse /= det;
    G[i] = inverse * U[i];
    for (std::size_t j = 0; j < K; ++j) {
      g[i * K + j] = inverse * (i == 0 ? b[j] : Eigen::Vector2d(b[i * K + j] - L[i] * g[(i - 1) * K + j]));
    }
  }
  std::vector<std::vector<double>> triples;
  for (std::size_t j = 0; j < K; ++j) {
    std::vector<Eigen::Vector2d> x(m);
    x[m - 1] = g[(m - 1) * K + j];
    for (std::size_t i = m - 1; i-- > 0;) x[i] = g[i * K + j] - G[i] * x[i + 1];
    if (!accurate(L, D, U, b, K, j, x)) return {};
    triples.push_back(quinticTriples(
        k, site, [&](std::size_t i) { return x[i - 1]; }, [&](std::size_t i) { return rhs[j].tauAtSites[i - 1]; }));
  }
  return triples;
}

}  // namespace

std::vector<double> collocationSites(const std::vector<double>& knots) {
  if (knots.size() < 3) return {};
  return std::vector<double>(knots.begin() + 1, knots.end() - 1);
}

std::vector<double> residualSampleTimes(const std::vector<double>& knots, int samplesPerSegment) {
  if (samplesPerSegment < 1) {
    throw InvalidArgumentError("residualSampleTimes: samplesPerSegment must be >= 1, got " +
                               std::to_string(samplesPerSegment));
  }
  detail::checkKnots("residualSampleTimes", knots, 2);
  std::vector<double> times;
  times.reserve((knots.size() - 1) * static_cast<std::size_t>(samplesPerSegment));
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double h = (knots[i + 1] - knots[i]) / samplesPerSegment;
    for (int j = 0; j < samplesPerSegment; ++j) times.push_back(knots[i] + (j + 0.5) * h);
  }
  return times;
}

double odeResidualRms(const PiecewisePolynomial& spline, const std::vector<double>& knots,
                      const OdeCoefficientFunction& coefficients, int samplesPerSegment) {
  const std::vector<double> times = residualSampleTimes(knots, samplesPerSegment);
  std::vector<OdeCoefficients> c(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) c[i] = coefficients(times[i]);
  return residualRms(spline, times, c);
}

CollocationResult collocateQuintic(const CollocationProblem& problem, const CollocationOptions& options) {
  constexpr const char* kWhere = "collocateQuintic";
  checkProblem(kWhere, problem, options);
  const std::vector<double>& t = problem.knots;
  const detail::KnotScales scales = detail::knotScales(t);
  const std::vector<OdeCoefficients> site = checkedSites(kWhere, problem, scales);

  CollocationSolver used = options.solver;
  const std::vector<double> triples = used == CollocationSolver::kDenseQr
                                          ? solveQuinticDense(scales, site, problem.start, problem.end)
                                          : solveQuinticBlock(scales, site, problem.start, problem.end, used);

  return finish(kWhere, quinticSpline(t, scales, triples, problem.start, problem.end), used, problem, options);
}

CollocationResult collocateCubic(const CollocationProblem& problem, const CollocationOptions& options) {
  constexpr const char* kWhere = "collocateCubic";
  checkProblem(kWhere, problem, options);
  const std::vector<double>& t = problem.knots;
  const std::size_t n = t.size() - 1;

  // Spline knots with the two virtual knots at the midpoints of the first and last segment.
  std::vector<double> u;
  u.reserve(n + 3);
  u.push_back(t[0]);
  u.push_back(0.5 * (t[0] + t[1]));
  for (std::size_t i = 1; i < n; ++i) u.push_back(t[i]);
  u.push_back(0.5 * (t[n - 1] + t[n]));
  u.push_back(t[n]);
  const std::size_t N = u.size() - 1;
  const std::vector<double> s = detail::knotScales(u).scale;

  const std::vector<OdeCoefficients> atSites = coefficientsAt(problem, collocationSites(t));
  std::vector<OdeCoefficients> site(n + 1);
  for (std::size_t i = 1; i < n; ++i) site[i] = checkedSite(kWhere, atSites[i - 1], t[i], s[i + 1]);

  const CubicCollocationRows rows{u, s, site, problem.start, problem.end};
  std::vector<double> x;
  CollocationSolver used = options.solver;
  if (options.solver == CollocationSolver::kDenseQr) {
    x = denseFromBlockRows(N - 1, rows).solve("collocateCubic (dense QR)");
  } else {
    BlockTridiagonalSolution solution = solveBlockTridiagonal(
        N - 1, rows,
        used == CollocationSolver::kBlockLu ? BlockTridiagonalSolver::kBlockLu : BlockTridiagonalSolver::kBandedLu);
    if (solution.solvedBy == BlockTridiagonalSolver::kBandedLu) used = CollocationSolver::kBandedLu;
    x = std::move(solution.x);
  }

  std::vector<double> values(N + 1), moments(N + 1);
  values[0] = problem.start.value;
  moments[0] = problem.start.second;
  values[N] = problem.end.value;
  moments[N] = problem.end.second;
  for (std::size_t k = 1; k < N; ++k) {
    values[k] = x[2 * (k - 1)];
    moments[k] = x[2 * (k - 1) + 1] / (s[k] * s[k]);
  }
  std::vector<Polynomial> segments;
  segments.reserve(N);
  for (std::size_t k = 0; k < N; ++k) {
    segments.push_back(
        Polynomial::cubicFromMoments(u[k + 1] - u[k], values[k], values[k + 1], moments[k], moments[k + 1]));
  }
  return finish(kWhere, PiecewisePolynomial(std::move(u), std::move(segments)), used, problem, options);
}

namespace {

/// collocateQuinticSharedTriples on the knot scales of problem.knots.
std::vector<std::vector<double>> sharedTriples(const CollocationProblem& problem,
                                               const std::vector<CollocationRhs>& rhs,
                                               const detail::KnotScales& scales) {
  constexpr const char* kWhere = "collocateQuinticShared";
  const std::vector<double>& t = problem.knots;
  const std::size_t n = t.size() - 1;
  const std::vector<OdeCoefficients> site = checkedSites(kWhere, problem, scales);
  for (std::size_t j = 0; j < rhs.size(); ++j) {
    if (rhs[j].tauAtSites.size() != n - 1) {
      throw InvalidArgumentError(std::string(kWhere) + ": right-hand side " + std::to_string(j) + " has " +
                                 std::to_string(rhs[j].tauAtSites.size()) + " tau values for " + std::to_string(n - 1) +
                                 " sites");
    }
    for (double tau : rhs[j].tauAtSites) {
      detail::checkFinite(kWhere, tau, [&] { return "tau of right-hand side " + std::to_string(j); });
    }
    for (const BoundaryTriple& e : {rhs[j].start, rhs[j].end}) {
      for (double v : {e.value, e.derivative, e.second}) {
        detail::checkFinite(kWhere, v, [&] { return "boundary value of right-hand side " + std::to_string(j); });
      }
    }
  }
  std::vector<std::vector<double>> triples = solveQuinticShared(scales, site, rhs);
  if (!triples.empty()) return triples;
  // A near-singular pivot or an inaccurate solution: each on its own, with the checked solvers;
  // a segment's Taylor coefficients at its start are (F, F', F''/2) of the knot.
  for (std::size_t j = 0; j < rhs.size(); ++j) {
    std::vector<OdeCoefficients> own(site.begin() + 1, site.end() - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) own[i].tau = rhs[j].tauAtSites[i];
    CollocationProblem single;
    single.knots = t;
    single.coefficientBatch = [&own](const std::vector<double>&, std::vector<OdeCoefficients>& out) { out = own; };
    single.start = rhs[j].start;
    single.end = rhs[j].end;
    const PiecewisePolynomial spline = collocateQuintic(single, {0, CollocationSolver::kBlockLu}).spline;
    std::vector<double>& own3 = triples.emplace_back();
    for (std::size_t i = 1; i < n; ++i) {
      const Polynomial::Coefficients& c = spline.segment(i).coefficients();
      own3.insert(own3.end(), {c[0], c[1], 2.0 * c[2]});
    }
  }
  return triples;
}

}  // namespace

std::vector<std::vector<double>> collocateQuinticSharedTriples(const CollocationProblem& problem,
                                                               const std::vector<CollocationRhs>& rhs) {
  checkProblem("collocateQuinticShared", problem, {0, CollocationSolver::kBlockLu});
  return sharedTriples(problem, rhs, detail::knotScales(problem.knots));
}

std::vector<PiecewisePolynomial> collocateQuinticShared(const CollocationProblem& problem,
                                                        const std::vector<CollocationRhs>& rhs) {
  checkProblem("collocateQuinticShared", problem, {0, CollocationSolver::kBlockLu});
  const detail::KnotScales scales = detail::knotScales(problem.knots);
  const std::vector<std::vector<double>> triples = sharedTriples(problem, rhs, scales);
  std::vector<PiecewisePolynomial> splines;
  for (std::size_t j = 0; j < rhs.size(); ++j) {
    splines.push_back(quinticSpline(problem.knots, scales, triples[j], rhs[j].start, rhs[j].end));
  }
  return splines;
}

PiecewisePolynomial quinticSplineOfTriples(const std::vector<double>& knots, const std::vector<double>& triples,
                                           const BoundaryTriple& start, const BoundaryTriple& end) {
  detail::checkKnots("quinticSplineOfTriples", knots, 2);
  if (triples.size() != 3 * (knots.size() - 2)) {
    throw InvalidArgumentError("quinticSplineOfTriples: need 3 values per interior knot, got " +
                               std::to_string(triples.size()) + " for " + std::to_string(knots.size() - 2));
  }
  return quinticSpline(knots, detail::knotScales(knots), triples, start, end);
}

}  // namespace wpg::planner
