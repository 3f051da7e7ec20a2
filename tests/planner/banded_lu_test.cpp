#include "wpg/planner/banded_lu.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "wpg/error.h"

namespace wpg::planner {
namespace {

// One seeded random banded system, with zero diagonals (row exchanges needed) when both
// bandwidths are positive, against Eigen's dense partial-pivoting LU.
template <int KL, int KU>
void checkRandomSystem(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const bool zeroDiagonal = KL > 0 && KU > 0;
  BandedSystem<KL, KU> system(n);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = (i > KL ? i - KL : 0); j <= std::min(n - 1, i + KU); ++j) {
      double v = value(rng);
      if (i == j) v = zeroDiagonal ? 0.0 : v + 4.0;  // triangular cases stay well conditioned
      system.add(i, j, v);
      dense(i, j) = v;
    }
    b(i) = value(rng);
    system.addRhs(i, b(i));
  }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(dense);
  if (!(lu.rcond() >= 1e-8)) {
    // A zero diagonal of odd size is structurally singular (tridiagonal, n odd): must be detected.
    if (lu.determinant() == 0.0) {
      EXPECT_THROW(system.solve(), SingularSystemError) << "n " << n << " kl " << KL;
    }
    return;
  }
  const Eigen::VectorXd expected = lu.solve(b);
  const std::vector<double> x = system.solve();
  const Eigen::VectorXd actual = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  EXPECT_LT((dense * actual - b).norm(), 1e-10 * b.norm()) << "n " << n << " kl " << KL << " ku " << KU;
  EXPECT_LT((actual - expected).norm(), 1e-8 * (1.0 + expected.norm())) << "n " << n << " kl " << KL << " ku " << KU;
}

TEST(BandedSystem, MatchesDenseLuOnRandomSystems) {
  std::mt19937 rng(2026);
  for (std::size_t n : {1u, 2u, 7u, 40u, 300u}) {
    checkRandomSystem<0, 0>(rng, n);
    checkRandomSystem<1, 1>(rng, n);
    checkRandomSystem<0, 2>(rng, n);
    checkRandomSystem<3, 0>(rng, n);
    checkRandomSystem<3, 3>(rng, n);
    checkRandomSystem<5, 2>(rng, n);
  }
}

TEST(BandedSystem, NeedsPivotingForAZeroLeadingEntry) {
  // [0 1; 1 0] x = [2; 3]  ->  x = [3; 2]
  BandedSystem<1, 1> system(2);
  system.add(0, 1, 1.0);
  system.add(1, 0, 1.0);
  system.addRhs(0, 2.0);
  system.addRhs(1, 3.0);
  const auto x = system.solve();
  EXPECT_DOUBLE_EQ(x[0], 3.0);
  EXPECT_DOUBLE_EQ(x[1], 2.0);
}

TEST(BandedSystem, DetectsSingularMatrices) {
  BandedSystem<1, 1> system(3);
  // Rows 0 and 1 are equal.
  system.add(0, 0, 1.0);
  system.add(0, 1, 2.0);
  system.add(1, 0, 1.0);
  system.add(1, 1, 2.0);
  system.add(2, 2, 1.0);
  EXPECT_THROW(system.solve(), SingularSystemError);
}

TEST(BandedSystem, RejectsEntriesOutsideTheBandAndReuse) {
  BandedSystem<1, 2> system(4);
  EXPECT_THROW(system.add(2, 0, 1.0), InvalidArgumentError);
  EXPECT_THROW(system.add(0, 3, 1.0), InvalidArgumentError);
  EXPECT_THROW(system.add(4, 4, 1.0), InvalidArgumentError);
  EXPECT_THROW((BandedSystem<1, 1>(0)), InvalidArgumentError);
  for (std::size_t i = 0; i < 4; ++i) system.add(i, i, 1.0);
  system.solve();
  EXPECT_THROW(system.solve(), InvalidArgumentError);
}

}  // namespace
}  // namespace wpg::planner
