#pragma once
// Spline collocation of the over-determined second-order linear boundary value problem
//
//   alpha(t) F''(t) + beta(t) F'(t) + gamma(t) F(t) = tau(t),   t in [t_0, t_n],
//   (F, F', F'')(t_0) and (F, F', F'')(t_n) given (six conditions),
//
// which is eq. (5) of the paper for the horizontal torso motion x_t(t), y_t(t) (there
// alpha = m_t z_t, beta = 0, gamma = -m_t (z''_t + g), tau = RHS_1 or RHS_2). With six boundary
// conditions a true solution usually does not exist; collocation finds a spline that meets the
// boundary conditions and satisfies the ODE at the collocation sites, the interior knots.

#include <cstddef>
#include <functional>
#include <vector>

#include "wpg/planner/piecewise_polynomial.h"
#include "wpg/planner/spline_interpolation.h"

namespace wpg::planner {

/// alpha, beta, gamma and tau of the ODE at one instant; units follow the ODE (for eq. 5:
/// alpha [kg m], beta [kg m/s] (zero), gamma [kg/s^2], tau [N m]).
struct OdeCoefficients {
  double alpha = 0.0;
  double beta = 0.0;
  double gamma = 0.0;
  double tau = 0.0;
};

/// t -> (alpha, beta, gamma, tau)(t). Called once per collocation site and residual sample.
using OdeCoefficientFunction = std::function<OdeCoefficients(double t)>;

/// The coefficients at all of `times` (nondecreasing) at once: out[i] for times[i], `out` sized
/// by the caller. For providers that evaluate many splines, in one monotone sweep.
using OdeCoefficientBatch = std::function<void(const std::vector<double>& times, std::vector<OdeCoefficients>& out)>;

/// The boundary value problem: knots t_0 < ... < t_n (n >= 2 segments; the sites are
/// t_1..t_{n-1}), the ODE coefficients (exactly one of the two forms) and the end conditions.
struct CollocationProblem {
  std::vector<double> knots;
  OdeCoefficientFunction coefficients;
  OdeCoefficientBatch coefficientBatch;
  BoundaryTriple start;  ///< (F, F', F'')(t_0)
  BoundaryTriple end;    ///< (F, F', F'')(t_n)
};

/// How the collocation system is solved.
enum class CollocationSolver {
  kBlockLu,   ///< O(n) block LU of the 2x2 block-tridiagonal system, kBandedLu if a pivot block is
              ///< near singular (the planner's solver)
  kBandedLu,  ///< O(n) banded LU with partial pivoting of the same system
  kDenseQr,   ///< O(n^3) dense Householder QR of the same equations: a test oracle only
};

struct CollocationOptions {
  /// Residual samples per segment for residualRms, at the midpoints of m equal sub-intervals;
  /// 0 skips the residual (residualRms is then NaN).
  int residualSamplesPerSegment = 8;
  CollocationSolver solver = CollocationSolver::kBlockLu;
};

struct CollocationResult {
  /// The collocation spline F(t) on [t_0, t_n]. Quintic: breakpoints are the knots. Cubic: the
  /// knots plus the two virtual knots at the midpoints of the first and last segment.
  PiecewisePolynomial spline;
  /// RMS of r(t) = alpha F'' + beta F' + gamma F - tau over the residual samples, in the unit of
  /// tau; the paper's divergence indicator (Sec. IV, Stage 4).
  double residualRms = 0.0;
  std::size_t residualSamples = 0;
  /// The solver that produced the spline: kBlockLu may have fallen back to kBandedLu.
  CollocationSolver solverUsed = CollocationSolver::kBlockLu;
};

/// Quintic spline collocation (the paper's method, Seiwald & Rixen [5]). F is a C4 quintic
/// spline on the knots; each segment is the quintic Hermite polynomial of its end triples
/// (F, F', F''), so C2 holds by construction and the six boundary conditions are the end triples
/// themselves, met exactly. Per interior knot t_i three equations fix its triple:
/// [F'''](t_i) = 0, [F''''](t_i) = 0 and alpha_i F''_i + beta_i F'_i + gamma_i F_i = tau_i.
/// The O(n) solvers eliminate F''_i with the ODE row (needs alpha_i != 0) and solve the
/// remaining 2(n-1) unknowns, a 2x2 block-tridiagonal system; the dense oracle solves all 3(n-1).
///
/// Throws InvalidArgumentError for n < 2 segments, non-increasing or non-finite knots, non-finite
/// boundary values or coefficients, alpha vanishing at a site, a missing coefficient function;
/// SingularSystemError when the collocation matrix is singular.
CollocationResult collocateQuintic(const CollocationProblem& problem, const CollocationOptions& options = {});

/// One right-hand side of collocateQuinticShared: tau at the sites t_1..t_{n-1} and the end triples.
struct CollocationRhs {
  std::vector<double> tauAtSites;
  BoundaryTriple start, end;
};

/// collocateQuintic of several problems that differ only in tau and the boundary conditions:
/// alpha, beta, gamma from `problem` (its own tau and end triples are not used), one block
/// elimination for all right-hand sides, one spline per rhs[j]. Falls back to collocateQuintic per
/// right-hand side when a pivot block is near singular or a solution's componentwise backward
/// error exceeds kBlockLuBackwardError. No residual. Throws as collocateQuintic does, and when a
/// right-hand side has the wrong number of tau values or non-finite ones.
std::vector<PiecewisePolynomial> collocateQuinticShared(const CollocationProblem& problem,
                                                        const std::vector<CollocationRhs>& rhs);

/// collocateQuinticShared's solutions as their knot triples, (F, F', F'') of t_1..t_{n-1} in a
/// row per rhs (the end triples are rhs[j]'s): solutions can be combined linearly before one
/// spline is made of them (quinticSplineOfTriples).
std::vector<std::vector<double>> collocateQuinticSharedTriples(const CollocationProblem& problem,
                                                               const std::vector<CollocationRhs>& rhs);

/// The C2 quintic spline whose segments are the quintic Hermite polynomials of the knot triples
/// `start`, triples (3 per interior knot), `end`. Throws for bad knots or a wrong triple count.
PiecewisePolynomial quinticSplineOfTriples(const std::vector<double>& knots, const std::vector<double>& triples,
                                           const BoundaryTriple& start, const BoundaryTriple& end);

/// Cubic spline collocation (the earlier method, Buschmann et al. [4]). F is a C2 cubic spline
/// stored by knot values and moments F''. F(t_0), F''(t_0), F(t_n), F''(t_n) hold by
/// construction. F'(t_0) and F'(t_n) are met through two virtual knots at the midpoints of the
/// first and last segment, whose two extra (value, moment) pairs are fixed by the two derivative
/// conditions and C1 continuity there. At each original interior knot: C1 continuity and the ODE,
/// with F'(t_i) the mean of its two one-sided formulas (equal under C1). 2(n+1) unknowns,
/// 2x2 block-tridiagonal, O(n). Same errors as collocateQuintic.
CollocationResult collocateCubic(const CollocationProblem& problem, const CollocationOptions& options = {});

/// The collocation sites t_1..t_{n-1} of `knots`.
std::vector<double> collocationSites(const std::vector<double>& knots);

/// The residual sample times: midpoints of samplesPerSegment (>= 1) equal sub-intervals of
/// every interval between consecutive `knots`.
std::vector<double> residualSampleTimes(const std::vector<double>& knots, int samplesPerSegment);

/// RMS of alpha F'' + beta F' + gamma F - tau for F = spline at residualSampleTimes(knots,
/// samplesPerSegment).
double odeResidualRms(const PiecewisePolynomial& spline, const std::vector<double>& knots,
                      const OdeCoefficientFunction& coefficients, int samplesPerSegment);

}  // namespace wpg::planner
