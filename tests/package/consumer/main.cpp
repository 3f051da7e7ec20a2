// Interpolates a quintic through three knots with the installed wpg::planner; exits 0 on success.
#include <wpg/planner/spline_interpolation.h>
#include <cmath>
#include <cstdio>

int main() {
  const auto spline =
      wpg::planner::interpolateQuintic({0.0, 0.5, 1.0}, {0.0, 0.25, 1.0}, {0.0, 0.0, 2.0}, {0.0, 2.0, 2.0});
  const double error = std::abs(spline.evaluate(0.75) - 0.5625);  // t^2 is reproduced exactly
  std::printf("wpg consumer: |s(0.75) - 0.5625| = %.3g\n", error);
  return error < 1e-12 ? 0 : 1;
}
