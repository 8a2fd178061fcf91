// airplane converge: the step-size study of the note's Table A1.

#include <fmt/format.h>

#include "cli.hpp"

namespace airplane::cli {
namespace {

namespace u = units;

struct Options {
  ModelOptions model;
  double altitude_ft = default_altitude_ft;
  double duration = 100.0;
  int threads = 0;
};

int run(const Options& o) {
  const LoadedModel m = load(o.model);
  const TrimResult t = trim(m.airframe, o.altitude_ft * u::ft);
  ConvergenceOptions co;
  co.threads = o.threads;
  ConvergenceStudy s;
  {
    Progress progress("converge: flights",
                      co.euler_dt.size() + co.rk4_dt.size() + co.dopri5_tol.size());
    co.done = [&](std::size_t n) { progress.update(n); };
    s = convergence_study(m.airframe, with_sideslip(t, 1.0 * u::deg), o.duration, co);
  }
  if (o.model.json) {
    print_json(to_json(s));
    return 0;
  }
  fmt::print("Precision at t = {:g} s (the note's Table A1), {}\n", o.duration, m.airframe.name);
  fmt::print("  {:<7} {:>8} {:>8} {:>12} {:>12} {:>12} {:>8} {:>8} {:>8} {:>9}\n", "scheme",
             "dt, s", "tol", "p, rad/s", "q, rad/s", "r, rad/s", "p err %", "q err %", "r err %",
             "steps");
  for (const ConvergenceRow& r : s.rows)
    fmt::print("  {:<7} {:>8g} {:>8g} {:12.8f} {:12.8f} {:12.8f} {:8.4f} {:8.4f} {:8.4f} {:>9}{}\n",
               to_string(r.method), r.dt, r.tolerance, r.omega.x(), r.omega.y(), r.omega.z(),
               r.percent.x(), r.percent.y(), r.percent.z(), r.steps, r.reference ? "  reference" : "");
  fmt::print("  observed order: note's scheme {:.3f}, RK4 {:.3f}\n", s.order_euler, s.order_rk4);
  return 0;
}

}  // namespace

void add_converge(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "converge", "the step-size study of the note's Table A1: omega at t = 100 s for "
                  "several steps of each integrator, errors and observed orders");
  add_model_options(cmd, o->model);
  add_altitude_option(cmd, o->altitude_ft);
  cmd->add_option("--duration", o->duration, "flight time, s (default 100)")
      ->check(CLI::PositiveNumber);
  add_threads_option(cmd, o->threads);
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
