#pragma once
// Block-tridiagonal linear systems with 2 x 2 blocks, the shape of every spline system in the
// planner (two unknowns per knot, two equations per knot coupling it to its neighbours):
//
//   L_i x_{i-1} + D_i x_i + U_i x_{i+1} = b_i,   i = 0..m-1,  x_i in R^2  (L_0, U_{m-1} unused).
//
// A callback assembles row i right before it is eliminated, so the processor assembles the next
// rows while the elimination, a chain of dependent operations, waits on the current one. The
// elimination is block LU without pivoting between blocks, run from both ends towards the middle
// row at once (a twisted factorisation: two independent chains of half the length). Block LU
// without pivoting is not backward stable for every matrix, so its answer is accepted only when
// its componentwise backward error (Oettli-Prager: max_i |b - A x|_i / (|A| |x| + |b|)_i) is at
// most kBlockLuBackwardError; otherwise, or when a pivot block is near singular, the stored rows
// are solved by banded LU with partial pivoting (also O(m)).
//
// Systems known to be symmetric positive definite up to a diagonal scaling and a reordering of
// the two rows inside each block row (spline interpolation: its rows are the gradient of the
// energy integral of F''', see spline_interpolation.h) skip the check: Gaussian elimination
// without pivoting is backward stable for them (growth factor <= 1, Wilkinson), in any symmetric
// ordering of the unknowns, and row scaling or a row swap inside a pivot block changes neither the
// multipliers G_i nor the solution. They store no rows either.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "wpg/error.h"
#include "wpg/planner/banded_lu.h"

namespace wpg::planner {

/// One block row L x_{i-1} + D x_i + U x_{i+1} = b. The solver zeroes it before handing it to
/// the assembly callback (not the constructor: a vector of them is allocated uninitialised).
struct BlockRow {
  BlockRow() {}  // user-provided: std::vector<BlockRow>(m) must not zero-initialise (slow rep stos)

  Eigen::Matrix2d L, D, U;
  Eigen::Vector2d b;

  void setZero() {
    L.setZero();
    D.setZero();
    U.setZero();
    b.setZero();
  }
  /// The block of block column i + offset: offset -1 is L, 0 is D, +1 is U.
  Eigen::Matrix2d& block(int offset) { return offset < 0 ? L : (offset == 0 ? D : U); }
  const Eigen::Matrix2d& block(int offset) const { return offset < 0 ? L : (offset == 0 ? D : U); }
};

namespace detail {
/// Zeroes rows[i] and lets assembleRow fill it.
template <class AssembleRow>
inline BlockRow& assemble(std::vector<BlockRow>& rows, std::size_t i, AssembleRow& assembleRow) {
  rows[i].setZero();
  assembleRow(i, rows[i]);
  return rows[i];
}
}  // namespace detail

enum class BlockTridiagonalSolver {
  kBlockLu,   ///< twisted block LU, banded LU when a pivot block is near singular
  kBandedLu,  ///< banded LU with partial pivoting (kl = ku = 3)
  /// Twisted block LU without the backward-error check, for matrices that are SPD up to diagonal
  /// scaling and row swaps inside block rows (the caller vouches); banded LU only when a pivot
  /// block is near singular, for which every row is assembled a second time.
  kBlockLuSpd,
};

struct BlockTridiagonalSolution {
  std::vector<double> x;            ///< x_0, x_1, ... as 2m scalars
  BlockTridiagonalSolver solvedBy;  ///< kBandedLu also when block LU fell back
};

/// Relative cancellation in the determinant of a pivot block that makes block LU give up.
inline constexpr double kBlockPivotTolerance = 1e-8;
/// Largest componentwise backward error of a block LU solution that is accepted.
inline constexpr double kBlockLuBackwardError = 1e-12;

namespace detail {

/// One elimination step: S = D - C P, r = b - C p, then F = S^-1 Far and f = S^-1 r. From the
/// top C = L, Far = U, (P, p) = (G, g) of the row above; from the bottom C = U, Far = L.
/// False when S is near singular.
inline bool eliminateBlock(const Eigen::Matrix2d& C, const Eigen::Matrix2d& D, const Eigen::Matrix2d& Far,
                           const Eigen::Vector2d& b, const Eigen::Matrix2d& P, const Eigen::Vector2d& p,
                           Eigen::Matrix2d& F, Eigen::Vector2d& f) {
  const double S00 = D(0, 0) - (C(0, 0) * P(0, 0) + C(0, 1) * P(1, 0));
  const double S01 = D(0, 1) - (C(0, 0) * P(0, 1) + C(0, 1) * P(1, 1));
  const double S10 = D(1, 0) - (C(1, 0) * P(0, 0) + C(1, 1) * P(1, 0));
  const double S11 = D(1, 1) - (C(1, 0) * P(0, 1) + C(1, 1) * P(1, 1));
  const double r0 = b(0) - (C(0, 0) * p(0) + C(0, 1) * p(1));
  const double r1 = b(1) - (C(1, 0) * p(0) + C(1, 1) * p(1));
  const double det = S00 * S11 - S01 * S10;
  if (!(std::abs(det) > kBlockPivotTolerance * (std::abs(S00 * S11) + std::abs(S01 * S10)))) return false;
  const double q = 1.0 / det;
  const double I00 = S11 * q, I01 = -S01 * q, I10 = -S10 * q, I11 = S00 * q;
  F(0, 0) = I00 * Far(0, 0) + I01 * Far(1, 0);
  F(0, 1) = I00 * Far(0, 1) + I01 * Far(1, 1);
  F(1, 0) = I10 * Far(0, 0) + I11 * Far(1, 0);
  F(1, 1) = I10 * Far(0, 1) + I11 * Far(1, 1);
  f(0) = I00 * r0 + I01 * r1;
  f(1) = I10 * r0 + I11 * r1;
  return true;
}

/// Twisted block LU of the stored rows; an empty vector when a pivot block is near singular,
/// x is not finite or its backward error exceeds kBlockLuBackwardError. rows[i] is assembled by
/// assembleRow right before its elimination.
/// With checked false (kBlockLuSpd) rows is empty and the rows are assembled into scratch
/// space: nothing is stored and no backward error is computed.
template <bool checked, class AssembleRow>
std::vector<double> twistedBlockLu(std::size_t m, std::vector<BlockRow>& rows, AssembleRow& assembleRow) {
  // Rows 0..p-1 eliminated downwards (x_i = g_i - G_i x_{i+1}), rows m-1..p+1 upwards
  // (x_i = g_i - G_i x_{i-1}), the middle row p last.
  const std::size_t p = m / 2, bottomRows = m - 1 - p;
  // Checked: the rows are kept for the backward error; unchecked: two scratch rows suffice (the
  // top and the bottom chain each use theirs while the other's is live).
  BlockRow scratch[2];
  auto assembleInto = [&](std::size_t i, int chain) -> BlockRow& {
    if constexpr (checked) {
      return assemble(rows, i, assembleRow);
    } else {
      scratch[chain].setZero();
      assembleRow(i, scratch[chain]);
      return scratch[chain];
    }
  };
  std::vector<Eigen::Matrix2d> G(m);
  std::vector<Eigen::Vector2d> g(m);
  const Eigen::Matrix2d zero = Eigen::Matrix2d::Zero();
  const Eigen::Vector2d zeroVector = Eigen::Vector2d::Zero();
  bool stable = true;
  std::size_t j = 0;
  for (; j < p && stable; ++j) {
    BlockRow& top = assembleInto(j, 0);
    stable =
        eliminateBlock(top.L, top.D, top.U, top.b, j > 0 ? G[j - 1] : zero, j > 0 ? g[j - 1] : zeroVector, G[j], g[j]);
    if (j < bottomRows) {
      const std::size_t i = m - 1 - j;
      BlockRow& bottom = assembleInto(i, 1);
      stable = stable && eliminateBlock(bottom.U, bottom.D, bottom.L, bottom.b, j > 0 ? G[i + 1] : zero,
                                        j > 0 ? g[i + 1] : zeroVector, G[i], g[i]);
    }
  }
  if (!stable) {
    if constexpr (!checked) return {};
    // Assemble the rows not reached for the banded fallback.
    for (; j < p; ++j) {
      assemble(rows, j, assembleRow);
      if (j < bottomRows) assemble(rows, m - 1 - j, assembleRow);
    }
    assemble(rows, p, assembleRow);
    return {};
  }
  // Middle row: (D - L G_{p-1} - U G_{p+1}) x_p = b - L g_{p-1} - U g_{p+1}.
  BlockRow& middle = assembleInto(p, 0);
  Eigen::Matrix2d M = middle.D;
  Eigen::Vector2d r = middle.b;
  if (p > 0) {
    M -= middle.L * G[p - 1];
    r -= middle.L * g[p - 1];
  }
  if (p + 1 < m) {
    M -= middle.U * G[p + 1];
    r -= middle.U * g[p + 1];
  }
  Eigen::Matrix2d unusedF;
  Eigen::Vector2d xp;
  if (!eliminateBlock(zero, M, zero, r, zero, zeroVector, unusedF, xp)) return {};

  std::vector<double> x(2 * m);
  x[2 * p] = xp(0);
  x[2 * p + 1] = xp(1);
  Eigen::Vector2d next = xp;
  for (std::size_t i = p; i-- > 0;) {
    next = g[i] - G[i] * next;
    x[2 * i] = next(0);
    x[2 * i + 1] = next(1);
  }
  next = xp;
  for (std::size_t i = p + 1; i < m; ++i) {
    next = g[i] - G[i] * next;
    x[2 * i] = next(0);
    x[2 * i + 1] = next(1);
  }

  if constexpr (!checked) {
    bool finite = true;  // v - v is NaN exactly for NaN and inf; independent comparisons, no branch
    for (double v : x) finite &= v - v == 0.0;
    if (!finite) return {};
    return x;
  }
  // Componentwise backward error: |b - A x|_k <= kBlockLuBackwardError (|A| |x| + |b|)_k for every
  // row k; the comparison also fails for non-finite x.
  bool accurate = true;
  for (std::size_t i = 0; i < m; ++i) {
    const BlockRow& row = rows[i];
    const Eigen::Vector2d xi(x[2 * i], x[2 * i + 1]);
    Eigen::Vector2d residual = row.b - row.D * xi;
    Eigen::Vector2d magnitude = row.b.cwiseAbs() + row.D.cwiseAbs() * xi.cwiseAbs();
    if (i > 0) {
      const Eigen::Vector2d xl(x[2 * i - 2], x[2 * i - 1]);
      residual -= row.L * xl;
      magnitude += row.L.cwiseAbs() * xl.cwiseAbs();
    }
    if (i + 1 < m) {
      const Eigen::Vector2d xr(x[2 * i + 2], x[2 * i + 3]);
      residual -= row.U * xr;
      magnitude += row.U.cwiseAbs() * xr.cwiseAbs();
    }
    accurate &= std::abs(residual(0)) <= kBlockLuBackwardError * magnitude(0);
    accurate &= std::abs(residual(1)) <= kBlockLuBackwardError * magnitude(1);
  }
  if (!accurate) return {};
  return x;
}

/// Banded LU with partial pivoting of the stored rows.
inline std::vector<double> blockRowsBandedLu(const std::vector<BlockRow>& rows) {
  const std::size_t m = rows.size();
  BandedSystem<3, 3> banded(2 * m);
  for (std::size_t i = 0; i < m; ++i) {
    const BlockRow& row = rows[i];
    for (std::size_t r = 0; r < 2; ++r) {
      for (std::size_t c = 0; c < 2; ++c) {
        if (i > 0) banded.add(2 * i + r, 2 * (i - 1) + c, row.L(r, c));
        banded.add(2 * i + r, 2 * i + c, row.D(r, c));
        if (i + 1 < m) banded.add(2 * i + r, 2 * (i + 1) + c, row.U(r, c));
      }
      banded.addRhs(2 * i + r, row.b(r));
    }
  }
  return banded.solve();
}

}  // namespace detail

/// Solves the m-block system whose block row i assembleRow(i, row) writes into a zeroed BlockRow,
/// once per row (twice with kBlockLuSpd when it falls back). Throws SingularSystemError when the matrix is singular to
/// working precision.
template <class AssembleRow>
BlockTridiagonalSolution solveBlockTridiagonal(std::size_t m, AssembleRow&& assembleRow,
                                               BlockTridiagonalSolver solver = BlockTridiagonalSolver::kBlockLu) {
  if (m == 0) throw InvalidArgumentError("solveBlockTridiagonal: the system must have at least one block row");
  std::vector<BlockRow> rows;
  if (solver == BlockTridiagonalSolver::kBlockLuSpd) {
    std::vector<double> x = detail::twistedBlockLu<false>(m, rows, assembleRow);
    if (!x.empty()) return {std::move(x), BlockTridiagonalSolver::kBlockLuSpd};
  }
  rows.resize(m);
  if (solver == BlockTridiagonalSolver::kBlockLu) {
    std::vector<double> x = detail::twistedBlockLu<true>(m, rows, assembleRow);
    if (!x.empty()) return {std::move(x), BlockTridiagonalSolver::kBlockLu};
  } else {
    for (std::size_t i = 0; i < m; ++i) detail::assemble(rows, i, assembleRow);
  }
  return {detail::blockRowsBandedLu(rows), BlockTridiagonalSolver::kBandedLu};
}

}  // namespace wpg::planner
