#include "wpg/planner/block_tridiagonal.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "wpg/planner/error.h"

namespace wpg::planner {
namespace {

/// A random block-tridiagonal system and its dense copy; `weakDiagonal` leaves the diagonal
/// blocks unboosted so that block pivots can be arbitrarily bad.
struct RandomSystem {
  BlockTridiagonalSystem system;
  Eigen::MatrixXd dense;
  Eigen::VectorXd rhs;
};

RandomSystem randomSystem(std::mt19937& rng, std::size_t blocks, bool weakDiagonal) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  RandomSystem r{BlockTridiagonalSystem(blocks), Eigen::MatrixXd::Zero(2 * blocks, 2 * blocks),
                 Eigen::VectorXd(2 * blocks)};
  const std::size_t n = 2 * blocks;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = i / 2 == 0 ? 0 : 2 * (i / 2 - 1);
    const std::size_t last = std::min(n - 1, 2 * (i / 2 + 1) + 1);
    for (std::size_t j = first; j <= last; ++j) {
      const double v = value(rng) + (!weakDiagonal && i == j ? 6.0 : 0.0);
      r.system.add(i, j, v);
      r.dense(i, j) = v;
    }
    r.rhs(i) = value(rng);
    r.system.addRhs(i, r.rhs(i));
  }
  return r;
}

TEST(BlockTridiagonalSystem, MatchesDenseLuOnRandomSystems) {
  std::mt19937 rng(11);
  for (std::size_t blocks : {1u, 2u, 5u, 50u, 400u}) {
    for (bool weak : {false, true}) {
      for (int draw = 0; draw < 5; ++draw) {
        RandomSystem r = randomSystem(rng, blocks, weak);
        Eigen::PartialPivLU<Eigen::MatrixXd> lu(r.dense);
        if (!(lu.rcond() >= 1e-9)) continue;  // nearly singular draw: nothing to compare
        const Eigen::VectorXd expected = lu.solve(r.rhs);
        const std::vector<double> x = r.system.solve();
        if (!weak) {
          EXPECT_TRUE(r.system.solvedByBlockLu()) << "a diagonally dominant system needs no pivoting";
        }
        const Eigen::VectorXd actual = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
        EXPECT_LT((r.dense * actual - r.rhs).norm(), 1e-9 * (1.0 + r.rhs.norm()))
            << blocks << " blocks, weak diagonal " << weak;
        EXPECT_LT((actual - expected).norm(), 1e-7 * (1.0 + expected.norm()));
      }
    }
  }
}

TEST(BlockTridiagonalSystem, FallsBackToPivotingWhenABlockPivotIsSingular) {
  // D_0 = [[1, 1], [1, 1]] is singular, the whole matrix is not: block LU breaks down at once.
  BlockTridiagonalSystem system(2);
  const double A[4][4] = {{1, 1, 1, 0}, {1, 1, 0, 1}, {1, 0, 2, 0}, {0, 1, 0, 3}};
  Eigen::Matrix4d dense;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      system.add(i, j, A[i][j]);
      dense(i, j) = A[i][j];
    }
    system.addRhs(i, 1.0 + i);
  }
  const std::vector<double> x = system.solve();
  EXPECT_FALSE(system.solvedByBlockLu());
  const Eigen::Vector4d expected = dense.partialPivLu().solve(Eigen::Vector4d(1, 2, 3, 4));
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(x[i], expected(i), 1e-12);
}

TEST(BlockTridiagonalSystem, DetectsSingularMatricesAndRejectsOutOfBlockEntries) {
  BlockTridiagonalSystem singular(2);
  for (std::size_t i = 0; i < 4; ++i) singular.add(i, 0, 1.0);  // rank one in column 0
  EXPECT_THROW(singular.solve(), SingularSystemError);

  BlockTridiagonalSystem system(3);
  EXPECT_THROW(system.add(0, 4, 1.0), InvalidArgumentError);
  EXPECT_THROW(system.add(5, 1, 1.0), InvalidArgumentError);
  EXPECT_THROW(system.add(6, 0, 1.0), InvalidArgumentError);
  EXPECT_THROW(BlockTridiagonalSystem(0), InvalidArgumentError);
  system.add(1, 3, 2.5);
  EXPECT_EQ(system.coefficient(1, 3), 2.5);
  EXPECT_EQ(system.coefficient(0, 5), 0.0);
}

}  // namespace
}  // namespace wpg::planner
