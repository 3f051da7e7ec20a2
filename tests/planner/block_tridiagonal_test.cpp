#include "wpg/planner/block_tridiagonal.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "wpg/error.h"

namespace wpg::planner {
namespace {

/// A block-tridiagonal matrix kept dense, with the row callback the solver wants.
struct DenseBlockSystem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  std::size_t blocks() const { return static_cast<std::size_t>(b.size()) / 2; }

  void operator()(std::size_t i, BlockRow& row) const {
    for (int offset = -1; offset <= 1; ++offset) {
      if ((offset < 0 && i == 0) || (offset > 0 && i + 1 == blocks())) continue;
      row.block(offset) = A.block<2, 2>(2 * i, 2 * (i + offset));
    }
    row.b = b.segment<2>(2 * i);
  }
};

/// Random entries in the block band; `boost` is added to the diagonal (0: pivots can be bad).
DenseBlockSystem randomSystem(std::mt19937& rng, std::size_t blocks, double boost) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const std::size_t n = 2 * blocks;
  DenseBlockSystem s{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd(n)};
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = i / 2 == 0 ? 0 : 2 * (i / 2 - 1);
    const std::size_t last = std::min(n - 1, 2 * (i / 2 + 1) + 1);
    for (std::size_t j = first; j <= last; ++j) s.A(i, j) = value(rng) + (i == j ? boost : 0.0);
    s.b(i) = value(rng);
  }
  return s;
}

TEST(BlockTridiagonal, BothSolversMatchDenseLuOnRandomSystems) {
  std::mt19937 rng(11);
  for (std::size_t blocks : {1u, 2u, 3u, 4u, 5u, 50u, 401u}) {
    for (double boost : {8.0, 0.0}) {
      for (int draw = 0; draw < 5; ++draw) {
        const DenseBlockSystem s = randomSystem(rng, blocks, boost);
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(s.A);
        if (!(lu.rcond() >= 1e-9)) continue;  // nearly singular draw: nothing to compare
        const Eigen::VectorXd expected = lu.solve(s.b);
        for (auto solver : {BlockTridiagonalSolver::kBlockLu, BlockTridiagonalSolver::kBandedLu}) {
          const auto solution = solveBlockTridiagonal(blocks, s, solver);
          const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(solution.x.data(), solution.x.size());
          EXPECT_LT((s.A * x - s.b).norm(), 1e-9 * (1.0 + s.b.norm())) << blocks << " blocks, boost " << boost;
          EXPECT_LT((x - expected).norm(), 1e-7 * (1.0 + expected.norm()));
          if (solver == BlockTridiagonalSolver::kBandedLu || boost > 0.0) {
            // Strictly block diagonally dominant systems need no pivoting.
            EXPECT_EQ(solution.solvedBy, solver) << blocks << " blocks";
          }
        }
      }
    }
  }
}

// kBlockLuSpd on matrices that are SPD up to row scaling and row swaps inside block rows, the
// class it is meant for: it matches dense LU and keeps its answer (no fallback).
TEST(BlockTridiagonal, SpdSolverMatchesDenseLuOnScaledSpdSystems) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> logScale(std::log(1e-4), std::log(1e4));
  std::bernoulli_distribution swap(0.5);
  for (std::size_t blocks : {1u, 2u, 3u, 7u, 200u}) {
    for (int draw = 0; draw < 5; ++draw) {
      // B^T B + I / 10 with B block upper bidiagonal is SPD and block tridiagonal.
      const DenseBlockSystem band = randomSystem(rng, blocks, 0.0);
      const std::size_t n = 2 * blocks;
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 2 * (i / 2); j < std::min(n, 2 * (i / 2) + 4); ++j) B(i, j) = band.A(i, j);
      }
      DenseBlockSystem s{B.transpose() * B + 0.1 * Eigen::MatrixXd::Identity(n, n), band.b};
      for (std::size_t i = 0; i < n; ++i) {
        const double scale = std::exp(logScale(rng));
        s.A.row(i) *= scale;
        s.b(i) *= scale;
      }
      for (std::size_t i = 0; i < blocks; ++i) {
        if (swap(rng)) {
          s.A.row(2 * i).swap(s.A.row(2 * i + 1));
          std::swap(s.b(2 * i), s.b(2 * i + 1));
        }
      }
      const Eigen::VectorXd expected = s.A.partialPivLu().solve(s.b);
      const auto solution = solveBlockTridiagonal(blocks, s, BlockTridiagonalSolver::kBlockLuSpd);
      EXPECT_EQ(solution.solvedBy, BlockTridiagonalSolver::kBlockLuSpd) << blocks << " blocks";
      const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(solution.x.data(), solution.x.size());
      EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm()) << blocks << " blocks, draw " << draw;
    }
  }
}

TEST(BlockTridiagonal, FallsBackToPivotingWhenABlockPivotIsSingular) {
  // D_0 = [[1, 1], [1, 1]] is singular, the whole matrix is not: block LU gives up at once.
  DenseBlockSystem s{Eigen::MatrixXd(4, 4), Eigen::VectorXd(4)};
  s.A << 1, 1, 1, 0, 1, 1, 0, 1, 1, 0, 2, 0, 0, 1, 0, 3;
  s.b << 1, 2, 3, 4;
  const Eigen::Vector4d expected = s.A.partialPivLu().solve(s.b);
  for (auto solver : {BlockTridiagonalSolver::kBlockLu, BlockTridiagonalSolver::kBlockLuSpd}) {
    const auto solution = solveBlockTridiagonal(2, s, solver);
    EXPECT_EQ(solution.solvedBy, BlockTridiagonalSolver::kBandedLu);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(solution.x[i], expected(i), 1e-12);
  }
}

TEST(BlockTridiagonal, DetectsSingularMatrices) {
  DenseBlockSystem s{Eigen::MatrixXd::Zero(4, 4), Eigen::VectorXd::Ones(4)};
  s.A.col(0).setOnes();  // rank one
  EXPECT_THROW(solveBlockTridiagonal(2, s), SingularSystemError);
  EXPECT_THROW(solveBlockTridiagonal(0, s), InvalidArgumentError);
}

}  // namespace
}  // namespace wpg::planner
