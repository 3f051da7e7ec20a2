#include "wpg/planner/block_tridiagonal.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>

#include "wpg/planner/banded_lu.h"
#include "wpg/planner/error.h"

namespace wpg::planner {

BlockTridiagonalSystem::BlockTridiagonalSystem(std::size_t blocks)
    : lower_(blocks, Eigen::Matrix2d::Zero()),
      diagonal_(blocks, Eigen::Matrix2d::Zero()),
      upper_(blocks, Eigen::Matrix2d::Zero()),
      rhs_(blocks, Eigen::Vector2d::Zero()) {
  if (blocks == 0) throw InvalidArgumentError("BlockTridiagonalSystem: the system must have at least one block");
}

void BlockTridiagonalSystem::add(std::size_t i, std::size_t j, double value) {
  const std::size_t bi = i / 2, bj = j / 2;
  if (i >= size() || j >= size() || bj + 1 < bi || bj > bi + 1) {
    throw InvalidArgumentError("BlockTridiagonalSystem::add: entry (" + std::to_string(i) + ", " +
                               std::to_string(j) + ") is outside the block tridiagonal (n = " +
                               std::to_string(size()) + ")");
  }
  Eigen::Matrix2d& block = bj < bi ? lower_[bi] : (bj == bi ? diagonal_[bi] : upper_[bi]);
  block(i % 2, j % 2) += value;
}

double BlockTridiagonalSystem::coefficient(std::size_t i, std::size_t j) const {
  const std::size_t bi = i / 2, bj = j / 2;
  if (i >= size() || j >= size() || bj + 1 < bi || bj > bi + 1) return 0.0;
  const Eigen::Matrix2d& block = bj < bi ? lower_[bi] : (bj == bi ? diagonal_[bi] : upper_[bi]);
  return block(i % 2, j % 2);
}

std::vector<double> BlockTridiagonalSystem::solve() {
  return assembleAndSolve([](std::size_t, BlockTridiagonalSystem&) {});
}

std::vector<double> BlockTridiagonalSystem::backSubstitute() const {
  // x_{m-1} = g_{m-1}, x_i = g_i - G_i x_{i+1}; empty when the result is not finite.
  const std::size_t m = diagonal_.size();
  std::vector<double> x(2 * m);
  double n0 = g_[m - 1](0), n1 = g_[m - 1](1);
  x[2 * m - 2] = n0;
  x[2 * m - 1] = n1;
  for (std::size_t i = m - 1; i-- > 0;) {
    const Eigen::Matrix2d& G = G_[i];
    const double x0 = g_[i](0) - (G(0, 0) * n0 + G(0, 1) * n1);
    const double x1 = g_[i](1) - (G(1, 0) * n0 + G(1, 1) * n1);
    x[2 * i] = n0 = x0;
    x[2 * i + 1] = n1 = x1;
  }
  bool finite = true;
  for (double v : x) finite &= std::abs(v) <= std::numeric_limits<double>::max();
  if (!finite) return {};
  return x;
}

std::vector<double> BlockTridiagonalSystem::solveBandedLu() const {
  // Scalar row 2i + r couples columns 2(i-1) .. 2(i+1) + 1: kl = ku = 3.
  const std::size_t m = diagonal_.size();
  BandedSystem<3, 3> banded(2 * m);
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t r = 0; r < 2; ++r) {
      const std::size_t row = 2 * i + r;
      for (std::size_t c = 0; c < 2; ++c) {
        if (i > 0) banded.add(row, 2 * (i - 1) + c, lower_[i](r, c));
        banded.add(row, 2 * i + c, diagonal_[i](r, c));
        if (i + 1 < m) banded.add(row, 2 * (i + 1) + c, upper_[i](r, c));
      }
      banded.addRhs(row, rhs_[i](r));
    }
  }
  return banded.solve();
}

}  // namespace wpg::planner
