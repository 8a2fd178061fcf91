// The benchmark suite (docs/performance.md). Run:
//   build/release/bench/airplane_bench --benchmark_repetitions=10
//       --benchmark_report_aggregates_only=true   (one command line)
// Figures are medians of the repetitions. AIRPLANE_SIMD chooses the kernels' build.

#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include <filesystem>

#include "airplane/report.hpp"

namespace {

using namespace airplane;

// The bundled model, its wing cut into `wing_strips` strips a side (the masses spread evenly
// over them), so that the panel count is 2 * wing_strips + 4.
Airframe fine_strip_model(int wing_strips) {
  const ModelSource s = ModelSource::read(resolve_model("cessna150"));
  AirframeSpec spec = s.spec();
  for (SurfaceSpec& w : spec.surfaces) {
    if (w.role != SurfaceRole::wing) continue;
    double total = 0.0;
    for (double m : w.strip_mass) total += m;
    w.strips = wing_strips;
    w.strip_mass.assign(static_cast<std::size_t>(wing_strips), total / wing_strips);
  }
  return compile(spec);
}

const Airframe& model() {
  static const Airframe af = compile(ModelSource::read(resolve_model("cessna150")).spec());
  return af;
}

State start(const Airframe& af) {
  return with_sideslip(trim(af, 5000.0 * units::ft), 1.0 * units::deg);
}

// One evaluation of the equations of motion, 12 panels.
void BM_Derivative(benchmark::State& st) {
  const Airframe& af = model();
  const State x = start(af);
  for (auto _ : st) benchmark::DoNotOptimize(derivative(af, x));
  st.counters["ns_per_panel"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * static_cast<double>(af.panels.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Derivative);

// The panel loads alone (aero_wrench), for 12, 120 and 1,200 panels: cost per panel.
void BM_PanelLoads(benchmark::State& st) {
  const Airframe af = st.range(0) == 12 ? model() : fine_strip_model(static_cast<int>((st.range(0) - 4) / 2));
  const State x = start(af);
  const double rho = standard_density(altitude(x));
  for (auto _ : st) benchmark::DoNotOptimize(aero_wrench(af, x.v_b, x.omega_b, rho));
  st.counters["panels"] = static_cast<double>(af.panels.size());
  st.counters["ns_per_panel"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * static_cast<double>(af.panels.size()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PanelLoads)->Arg(12)->Arg(120)->Arg(1200);

// One RK4 step, and a derivative, for 12, 120 and 1,200 panels.
void BM_Rk4Step(benchmark::State& st) {
  const Airframe af = st.range(0) == 12 ? model() : fine_strip_model(static_cast<int>((st.range(0) - 4) / 2));
  State x = start(af);
  for (auto _ : st) {
    x = step_rk4(af, x, 1e-9);  // a tiny step keeps the state (and the work) the same
    benchmark::DoNotOptimize(x);
  }
  st.counters["panels"] = static_cast<double>(af.panels.size());
}
BENCHMARK(BM_Rk4Step)->Arg(12)->Arg(120)->Arg(1200);

// 100 s at dt = 0.01 s with RK4 (10,000 steps), no output.
void BM_Flight100sRk4(benchmark::State& st) {
  const Airframe& af = model();
  const State x0 = start(af);
  FlightOptions o;
  o.method = Method::rk4;
  o.every = 1000000;
  for (auto _ : st) benchmark::DoNotOptimize(fly(af, x0, o));
  st.counters["us_per_step"] = benchmark::Counter(static_cast<double>(st.iterations()) * 10000.0,
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                                                  benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Flight100sRk4)->Unit(benchmark::kMillisecond);

// The Table A1 workload: the note's scheme at dt = 1e-4 s for 100 s (a million steps).
void BM_TableA1Workload(benchmark::State& st) {
  const Airframe& af = model();
  const State x0 = start(af);
  FlightOptions o;
  o.dt = 1e-4;
  o.every = 100000000;
  for (auto _ : st) benchmark::DoNotOptimize(fly(af, x0, o));
}
BENCHMARK(BM_TableA1Workload)->Unit(benchmark::kMillisecond);

// The note's 9-case dihedral sweep (trim, linearise, fly 100 s each) on 1 and 2 threads.
void BM_Sweep9(benchmark::State& st) {
  const ModelSource s = ModelSource::read(resolve_model("cessna150"));
  std::vector<std::vector<Override>> cases;
  std::vector<double> values;
  for (int g = 0; g <= 8; ++g) {
    cases.push_back(dihedral_overrides(s, g));
    values.push_back(g);
  }
  for (auto _ : st) benchmark::DoNotOptimize(run_cases(s, cases, values, StudyOptions{}, static_cast<int>(st.range(0))));
}
BENCHMARK(BM_Sweep9)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The machine's own ceiling for the sweep's speed-up: the same fixed amount of independent
// arithmetic per thread (nothing shared, no memory traffic) on 1 and 2 threads. With two
// full cores the time stays the same on 2 threads; where it doubles, the cores are not
// independent and no parallel code can gain there.
void BM_ParallelCeiling(benchmark::State& st) {
  const int threads = static_cast<int>(st.range(0));
  const auto work = [] {
    double s = 0.0;
    for (long i = 0; i < 20000000; ++i) s += static_cast<double>(i) * 1e-9;
    benchmark::DoNotOptimize(s);
  };
  for (auto _ : st) {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
}
BENCHMARK(BM_ParallelCeiling)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// `airplane paper` end to end, into a temporary folder.
void BM_Paper(benchmark::State& st) {
  PaperOptions o;
  o.out_dir = std::filesystem::temp_directory_path() / "airplane-bench-paper";
  for (auto _ : st) benchmark::DoNotOptimize(write_paper(o));
  std::filesystem::remove_all(o.out_dir);
}
BENCHMARK(BM_Paper)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
