#pragma once
// Block-tridiagonal linear systems with 2 x 2 blocks, the shape of every spline system in the
// planner (two unknowns per knot, equations coupling a knot to its two neighbours):
//
//   L_i x_{i-1} + D_i x_i + U_i x_{i+1} = b_i,   i = 0..m-1,  x_i in R^2.
//
// Solved by block LU without pivoting between blocks (the block Thomas algorithm, O(m)); when a
// pivot block is near singular that elimination is abandoned and the same matrix is solved by
// banded LU with partial pivoting (also O(m), about twice the time). Block LU without pivoting is
// not backward stable for every matrix; the spline systems of the planner are checked against
// the pivoting and the dense QR solvers in the tests.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

namespace wpg::planner {

class BlockTridiagonalSystem {
 public:
  /// A system of `blocks` block rows, i.e. 2 * blocks scalar unknowns, all entries zero.
  explicit BlockTridiagonalSystem(std::size_t blocks);

  std::size_t blockCount() const { return diagonal_.size(); }
  std::size_t size() const { return 2 * diagonal_.size(); }

  /// A(i, j) += value in scalar indices. Throws InvalidArgumentError unless |i/2 - j/2| <= 1.
  void add(std::size_t i, std::size_t j, double value);
  /// b(i) += value.
  void addRhs(std::size_t i, double value) { rhs_[i / 2](i % 2) += value; }

  /// The block coupling block row i to block column i + offset (offset -1: L_i, 0: D_i, +1: U_i).
  /// Requires i < blockCount() and i + offset in range (unchecked: for assembly loops).
  Eigen::Matrix2d& block(std::size_t i, int offset) {
    return offset < 0 ? lower_[i] : (offset == 0 ? diagonal_[i] : upper_[i]);
  }
  /// b_i.
  Eigen::Vector2d& rhsBlock(std::size_t i) { return rhs_[i]; }

  /// A(i, j) as assembled; zero outside the blocks.
  double coefficient(std::size_t i, std::size_t j) const;

  /// Solves A x = b: block LU without pivoting when every pivot block is well conditioned
  /// (no cancellation in its determinant beyond kBlockPivotTolerance), else banded LU with
  /// partial pivoting. Throws SingularSystemError when A is singular to working precision.
  std::vector<double> solve();

  /// Calls assembleRow(i, *this) for i = 0..m-1, each right before block row i is eliminated,
  /// then solves as solve() does. Interleaving lets the processor assemble the next rows while
  /// the elimination, a chain of dependent operations, waits on the current one. assembleRow
  /// may only write block row i (block(i, .), rhsBlock(i)).
  /// With blockLu = false every row is assembled first and banded LU with partial pivoting
  /// solves the system.
  template <class AssembleRow>
  std::vector<double> assembleAndSolve(AssembleRow&& assembleRow, bool blockLu = true);

  /// Whether the last solve() / assembleAndSolve() completed by block LU (false: banded LU).
  bool solvedByBlockLu() const { return solvedByBlockLu_; }

  /// The banded LU with partial pivoting of solve(), public for tests and benchmarks.
  std::vector<double> solveBandedLu() const;

  static constexpr double kBlockPivotTolerance = 1e-8;

 private:
  /// Forward elimination of block row i; false when its pivot block is near singular.
  bool eliminate(std::size_t i);
  /// Back substitution after all rows were eliminated.
  std::vector<double> backSubstitute() const;

  std::vector<Eigen::Matrix2d> lower_, diagonal_, upper_;
  std::vector<Eigen::Vector2d> rhs_;
  // Elimination state: G_i = S_i^-1 U_i and g_i = S_i^-1 (b_i - L_i g_{i-1}).
  std::vector<Eigen::Matrix2d> G_;
  std::vector<Eigen::Vector2d> g_;
  bool solvedByBlockLu_ = false;
};

inline bool BlockTridiagonalSystem::eliminate(std::size_t i) {
  // S_i = D_i - L_i G_{i-1} and r_i = b_i - L_i g_{i-1}, in scalars to keep the dependency chain
  // from one block to the next short.
  static const Eigen::Matrix2d kZeroBlock = Eigen::Matrix2d::Zero();
  static const Eigen::Vector2d kZeroVector = Eigen::Vector2d::Zero();
  const Eigen::Matrix2d& L = lower_[i];
  const Eigen::Matrix2d& D = diagonal_[i];
  const Eigen::Matrix2d& U = upper_[i];
  const Eigen::Matrix2d& Gp = i > 0 ? G_[i - 1] : kZeroBlock;
  const Eigen::Vector2d& gp = i > 0 ? g_[i - 1] : kZeroVector;
  const double S00 = D(0, 0) - (L(0, 0) * Gp(0, 0) + L(0, 1) * Gp(1, 0));
  const double S01 = D(0, 1) - (L(0, 0) * Gp(0, 1) + L(0, 1) * Gp(1, 1));
  const double S10 = D(1, 0) - (L(1, 0) * Gp(0, 0) + L(1, 1) * Gp(1, 0));
  const double S11 = D(1, 1) - (L(1, 0) * Gp(0, 1) + L(1, 1) * Gp(1, 1));
  const double r0 = rhs_[i](0) - (L(0, 0) * gp(0) + L(0, 1) * gp(1));
  const double r1 = rhs_[i](1) - (L(1, 0) * gp(0) + L(1, 1) * gp(1));
  // The pivot block is near singular when its determinant cancels.
  const double det = S00 * S11 - S01 * S10;
  const double magnitude = std::abs(S00 * S11) + std::abs(S01 * S10);
  if (!(std::abs(det) > kBlockPivotTolerance * magnitude)) return false;
  const double f = 1.0 / det;
  const double I00 = S11 * f, I01 = -S01 * f, I10 = -S10 * f, I11 = S00 * f;
  Eigen::Matrix2d& G = G_[i];
  G(0, 0) = I00 * U(0, 0) + I01 * U(1, 0);
  G(0, 1) = I00 * U(0, 1) + I01 * U(1, 1);
  G(1, 0) = I10 * U(0, 0) + I11 * U(1, 0);
  G(1, 1) = I10 * U(0, 1) + I11 * U(1, 1);
  g_[i](0) = I00 * r0 + I01 * r1;
  g_[i](1) = I10 * r0 + I11 * r1;
  return true;
}

template <class AssembleRow>
std::vector<double> BlockTridiagonalSystem::assembleAndSolve(AssembleRow&& assembleRow, bool blockLu) {
  const std::size_t m = diagonal_.size();
  G_.resize(m);
  g_.resize(m);
  std::size_t i = 0;
  bool stable = blockLu;
  for (; i < m && stable; ++i) {
    assembleRow(i, *this);
    stable = eliminate(i);
  }
  for (; i < m; ++i) assembleRow(i, *this);
  std::vector<double> x;
  if (stable) x = backSubstitute();
  solvedByBlockLu_ = !x.empty();
  if (x.empty()) x = solveBandedLu();
  return x;
}

}  // namespace wpg::planner
