// Benchmarks of the spline and collocation core (issue 2). Run: tools/bench.
//
// The collocation problem mimics eq. (5) on the paper's platform scenario: a 17.6 s horizon at
// 0.1 s knot spacing (176 segments), alpha = m_t z_t, gamma = -m_t (z''_t + g) and tau varying in
// time. The coefficients are cheap polynomials in t so that the solver, not the coefficient
// function, is measured.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <cmath>
#include <string>
#include <vector>

#include "wpg/planner/collocation.h"
#include "wpg/planner/spline_interpolation.h"

namespace {

using namespace wpg::planner;
using Collocate = CollocationResult (*)(const CollocationProblem&, const CollocationOptions&);

CollocationProblem platformLikeProblem(std::size_t segments) {
  CollocationProblem p;
  const double horizon = 0.1 * static_cast<double>(segments);
  p.knots.resize(segments + 1);
  for (std::size_t i = 0; i <= segments; ++i) p.knots[i] = horizon * static_cast<double>(i) / segments;
  p.coefficients = [horizon](double t) {
    const double x = t / horizon;                     // 0..1 over the horizon
    const double zt = 0.92 + 0.04 * x * (1.0 - x);    // torso height, m
    const double ddzt = -0.32 / (horizon * horizon);  // its second derivative, m/s^2
    const double mt = 54.0;
    return OdeCoefficients{mt * zt, 0.0, -mt * (ddzt + 9.81), 600.0 * x * (1.0 - x) * (0.5 - x)};
  };
  p.start = {0.0, 0.0, 0.0};
  p.end = {0.02, 0.0, 0.0};
  return p;
}

void collocate(benchmark::State& state, Collocate method, CollocationSolver solver, int residualSamples) {
  const auto problem = platformLikeProblem(static_cast<std::size_t>(state.range(0)));
  const CollocationOptions options{residualSamples, solver};
  for (auto _ : state) {
    auto result = method(problem, options);
    benchmark::DoNotOptimize(result);
  }
  state.SetComplexityN(state.range(0));
  state.counters["segments"] = static_cast<double>(state.range(0));
}

void BM_CollocateQuintic(benchmark::State& s) { collocate(s, &collocateQuintic, CollocationSolver::kBlockLu, 0); }
void BM_CollocateQuinticWithResidual(benchmark::State& s) {
  collocate(s, &collocateQuintic, CollocationSolver::kBlockLu, 8);
}
void BM_CollocateQuinticBandedLu(benchmark::State& s) {
  collocate(s, &collocateQuintic, CollocationSolver::kBandedLu, 0);
}
void BM_CollocateQuinticDenseQr(benchmark::State& s) {
  collocate(s, &collocateQuintic, CollocationSolver::kDenseQr, 0);
}
void BM_CollocateCubic(benchmark::State& s) { collocate(s, &collocateCubic, CollocationSolver::kBlockLu, 0); }
void BM_CollocateCubicDenseQr(benchmark::State& s) { collocate(s, &collocateCubic, CollocationSolver::kDenseQr, 0); }

BENCHMARK(BM_CollocateQuintic)->Arg(176)->Arg(1760)->Arg(17600)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(BM_CollocateQuinticWithResidual)->Arg(176)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollocateQuinticBandedLu)->Arg(176)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollocateQuinticDenseQr)->Arg(176)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CollocateCubic)->Arg(176)->Arg(1760)->Arg(17600)->Unit(benchmark::kMicrosecond)->Complexity();
BENCHMARK(BM_CollocateCubicDenseQr)->Arg(176)->Unit(benchmark::kMicrosecond);

void interpolate(benchmark::State& state, bool quintic) {
  const std::size_t knots = static_cast<std::size_t>(state.range(0));
  std::vector<double> t(knots), y(knots);
  for (std::size_t i = 0; i < knots; ++i) {
    t[i] = 0.1 * static_cast<double>(i);
    y[i] = 0.9 + 0.03 * std::sin(3.0 * t[i]);
  }
  const BoundaryTriple start{y.front(), 0.0, 0.0}, end{y.back(), 0.0, 0.0};
  for (auto _ : state) {
    auto s = quintic ? interpolateQuintic(t, y, start, end) : interpolateCubic(t, y, start, end);
    benchmark::DoNotOptimize(s);
  }
  state.SetComplexityN(state.range(0));
}
void BM_InterpolateQuintic(benchmark::State& s) { interpolate(s, true); }
void BM_InterpolateCubic(benchmark::State& s) { interpolate(s, false); }
BENCHMARK(BM_InterpolateQuintic)->Arg(176)->Arg(1760)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InterpolateCubic)->Arg(176)->Unit(benchmark::kMicrosecond);

// Sampling a 176-knot spline at 1 kHz over its 17.5 s: monotone walk vs binary search.
void BM_SampleMonotone(benchmark::State& state) {
  const auto problem = platformLikeProblem(176);
  const auto spline = collocateQuintic(problem, {0, CollocationSolver::kBlockLu}).spline;
  std::vector<double> times;
  for (double t = 0.0; t <= spline.endTime(); t += 0.001) times.push_back(t);
  for (auto _ : state) {
    if (state.range(0) == 0) {
      auto v = spline.sample(times);
      benchmark::DoNotOptimize(v);
    } else {
      double sum = 0.0;
      for (double t : times) sum += spline.evaluate(t);
      benchmark::DoNotOptimize(sum);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(times.size()));
}
BENCHMARK(BM_SampleMonotone)->ArgName("binary_search")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

// --realtime-malloc: configure glibc's allocator the way a real-time process does (no returning
// of freed heap memory to the system, no mmap for large blocks), so that repeated plans do not
// page-fault on memory the previous plan freed. Without it, plans above ~1000 segments pay a
// few hundred page faults per call.
int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]) == "--realtime-malloc") {
      mallopt(M_TRIM_THRESHOLD, 1 << 30);
      mallopt(M_MMAP_THRESHOLD, 1 << 30);
      benchmark::AddCustomContext("malloc", "realtime (M_TRIM_THRESHOLD = M_MMAP_THRESHOLD = 1 GiB)");
    } else {
      args.push_back(argv[i]);
    }
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
