#pragma once
/// @file study/convergence.hpp
/// The step-size study (the note's Table A1): omega at the end of the note's run for each
/// integrator and step; errors against the finest run of the same integrator; observed
/// orders of accuracy.

#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "airplane/airframe.hpp"
#include "airplane/integrate.hpp"
#include "airplane/state.hpp"

namespace airplane {

struct ConvergenceRow {
  Method method;
  double dt;         ///< s (dopri5: the output interval)
  double tolerance;  ///< dopri5 rtol = atol; NaN otherwise
  Vec3 omega;        ///< rad/s at t = duration
  Vec3 error;        ///< |omega - omega of the reference run|, rad/s
  Vec3 percent;      ///< error / |reference| * 100
  long long steps;
  long long evaluations;
  bool reference;  ///< this row is its integrator's reference
};
struct ConvergenceStudy {
  double duration;
  std::vector<ConvergenceRow> rows;
  /// Observed order from the three note's-scheme runs dt, dt/10, dt/100:
  /// log10(|w(dt) - w(dt/10)| / |w(dt/10) - w(dt/100)|).
  double order_euler;
  /// Observed RK4 order between successive halvings, log2(e(2h) / e(h)) against the
  /// reference; the value reported is that of the finest pair.
  double order_rk4;
  std::vector<double> rk4_orders;
};
struct ConvergenceOptions {
  std::vector<double> euler_dt = {0.01, 0.001, 0.0001};  ///< the note's; the last is the reference
  std::vector<double> rk4_dt = {0.16, 0.08, 0.04, 0.02, 0.001};  ///< the last is the reference
  std::vector<double> dopri5_tol = {1e-4, 1e-6, 1e-8, 1e-10};    ///< against the RK4 reference
  double dopri5_interval = 1.0;                                  ///< s
  int threads = 0;
  const std::atomic<bool>* cancel = nullptr;
  /// Called from the worker thread after each flight, with the number finished so far.
  std::function<void(std::size_t)> done;
};
ConvergenceStudy convergence_study(const Airframe& airframe, const State& start, double duration,
                                   const ConvergenceOptions& options = {});

}  // namespace airplane
