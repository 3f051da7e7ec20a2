#pragma once
// Banded linear systems A x = b solved by Gaussian elimination with partial pivoting in
// O(n KL (KL + KU)) time and O(n (2 KL + KU + 1)) memory (the scheme of LAPACK's gbsv).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "wpg/error.h"

namespace wpg::planner {

/// Relative pivot size below which a banded matrix counts as singular.
inline constexpr double kSingularTolerance = 1e-12;

/// A square n x n matrix with KL sub-diagonals and KU super-diagonals, plus one right-hand side.
/// Entry (i, j) may be nonzero only for i - KL <= j <= i + KU. The bandwidths are compile-time
/// constants so that the elimination loops unroll.
template <int KL, int KU>
class BandedSystem {
  static_assert(KL >= 0 && KU >= 0, "bandwidths must be non-negative");

 public:
  explicit BandedSystem(std::size_t n) : n_(n), band_(n * kWidth, 0.0), rhs_(n, 0.0) {
    if (n == 0) throw InvalidArgumentError("BandedSystem: the system must have at least one unknown");
  }

  std::size_t size() const { return n_; }

  /// A(i, j) += value. Throws InvalidArgumentError if (i, j) lies outside the band.
  void add(std::size_t i, std::size_t j, double value) {
    if (i >= n_ || j >= n_ || j + KL < i || j > i + KU) throwOutsideBand(i, j);
    at(i, j) += value;
  }
  /// b(i) += value.
  void addRhs(std::size_t i, double value) { rhs_[i] += value; }

  /// Solves A x = b; the factorisation overwrites the system, so call once. A pivot below
  /// kSingularTolerance * max|A_ij| throws SingularSystemError naming its column; a NaN or inf
  /// entry throws InvalidArgumentError.
  std::vector<double> solve();

 private:
  // Row i holds columns i - KL .. i + KL + KU: the band plus the fill-in of row exchanges.
  static constexpr std::size_t kWidth = 2 * KL + KU + 1;
  double& at(std::size_t i, std::size_t j) { return band_[i * kWidth + (j + KL - i)]; }

  /// max |A_ij| over the band, with four independent running maxima so the loop pipelines.
  /// Throws InvalidArgumentError on a NaN or infinite entry.
  double largestMagnitude() const {
    double m[4] = {0.0, 0.0, 0.0, 0.0};
    bool finite = true;
    const std::size_t size = band_.size(), blocks = size / 4 * 4;
    for (std::size_t i = 0; i < blocks; i += 4) {
      for (std::size_t j = 0; j < 4; ++j) {
        const double a = std::abs(band_[i + j]);
        finite &= a <= std::numeric_limits<double>::max();  // false for NaN and inf
        m[j] = a > m[j] ? a : m[j];
      }
    }
    for (std::size_t i = blocks; i < size; ++i) {
      const double a = std::abs(band_[i]);
      finite &= a <= std::numeric_limits<double>::max();
      m[0] = a > m[0] ? a : m[0];
    }
    if (!finite) throw InvalidArgumentError("BandedSystem::solve: the matrix has NaN or inf entries");
    return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
  }

  /// One step of the elimination: pivot in column k, then clear the `rows` entries below it;
  /// `cols` is the number of entries right of the diagonal that the pivot row may hold.
  template <class Rows, class Cols>
  void eliminateColumn(std::size_t k, Rows rows, Cols cols, double tiny);

  [[noreturn]] void throwOutsideBand(std::size_t i, std::size_t j) const {
    throw InvalidArgumentError("BandedSystem::add: entry (" + std::to_string(i) + ", " + std::to_string(j) +
                               ") is outside the band (kl = " + std::to_string(KL) + ", ku = " + std::to_string(KU) +
                               ", n = " + std::to_string(n_) + ")");
  }

  std::size_t n_;
  std::vector<double> band_;
  std::vector<double> rhs_;
  bool solved_ = false;
};

template <int KL, int KU>
std::vector<double> BandedSystem<KL, KU>::solve() {
  if (solved_) throw InvalidArgumentError("BandedSystem::solve: the system was already solved");
  solved_ = true;

  const double tiny = kSingularTolerance * largestMagnitude();
  constexpr std::size_t kSpan = KL + KU;  // upper bandwidth of U after row exchanges

  // Columns far from the end have the full band: compile-time loop bounds let them unroll.
  const std::size_t fullColumns = n_ > kSpan ? n_ - kSpan : 0;
  std::size_t k = 0;
  for (; k < fullColumns; ++k)
    eliminateColumn(k, std::integral_constant<std::size_t, KL>{}, std::integral_constant<std::size_t, kSpan>{}, tiny);
  for (; k < n_; ++k) eliminateColumn(k, std::min<std::size_t>(KL, n_ - 1 - k), n_ - 1 - k, tiny);

  // Back substitution on the upper triangle, column by column: once x_i is known it leaves the
  // right-hand sides of the kSpan rows above (no vector loads of just-stored values).
  std::vector<double> x(n_);
  for (std::size_t i = n_; i-- > 0;) {
    const double xi = rhs_[i] * at(i, i);  // the diagonal holds 1 / U_ii, see eliminateColumn
    x[i] = xi;
    const std::size_t above = std::min(kSpan, i);
    for (std::size_t c = 1; c <= above; ++c) rhs_[i - c] -= at(i - c, i) * xi;
  }
  return x;
}

template <int KL, int KU>
template <class Rows, class Cols>
void BandedSystem<KL, KU>::eliminateColumn(std::size_t k, Rows rows, Cols cols, double tiny) {
  double* pivotRow = &at(k, k);

  // Partial pivoting within the band below the diagonal.
  std::size_t pivot = 0;
  double largest = std::abs(pivotRow[0]);
  for (std::size_t r = 1; r <= rows; ++r) {
    const double candidate = std::abs(at(k + r, k));
    if (candidate > largest) {
      largest = candidate;
      pivot = r;
    }
  }
  if (!(largest > tiny)) {
    throw SingularSystemError("BandedSystem::solve: the matrix is singular to working precision (column " +
                              std::to_string(k) + " of " + std::to_string(n_) + ")");
  }
  if (pivot != 0) {
    double* other = &at(k + pivot, k);
    for (std::size_t c = 0; c <= cols; ++c) std::swap(pivotRow[c], other[c]);
    std::swap(rhs_[k], rhs_[k + pivot]);
  }

  // Eliminate column k below the pivot; row k + r holds columns k.. contiguously from &at(k + r, k).
  const double inversePivot = 1.0 / pivotRow[0];
  for (std::size_t r = 1; r <= rows; ++r) {
    double* row = &at(k + r, k);
    const double factor = row[0] * inversePivot;
    row[0] = 0.0;
    for (std::size_t c = 1; c <= cols; ++c) row[c] -= factor * pivotRow[c];
    rhs_[k + r] -= factor * rhs_[k];
  }
  // Keep the reciprocal: back substitution multiplies instead of dividing.
  pivotRow[0] = inversePivot;
}

}  // namespace wpg::planner
