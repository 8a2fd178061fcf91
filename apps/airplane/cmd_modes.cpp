// airplane modes: linearise about trim and name the modes.

#include <fmt/format.h>

#include "cli.hpp"

namespace airplane::cli {
namespace {

namespace u = units;

struct Options {
  ModelOptions model;
  double altitude_ft = default_altitude_ft;
};

int run(const Options& o) {
  const LoadedModel m = load(o.model);
  const TrimResult t = trim(m.airframe, o.altitude_ft * u::ft);
  const Linearization lin = linearize(m.airframe, t.state);
  const std::vector<Mode> modes = find_modes(m.airframe, lin);
  if (o.model.json) {
    Json j = {{"model", m.airframe.name}, {"trim", to_json(t)}, {"modes", Json::array()}};
    for (const Mode& mode : modes) j["modes"].push_back(to_json(mode));
    j.update(to_json(lin));
    print_json(j);
    return 0;
  }
  fmt::print("{}: modes about the glide at {:.0f} ft ({:.2f} kt CAS, alpha {:.3f} deg)\n",
             m.airframe.name, o.altitude_ft, t.cas / u::kt, t.alpha / u::deg);
  fmt::print("  {:<14} {:>11} {:>11} {:>9} {:>8} {:>9} {:>12}\n", "mode", "real, 1/s",
             "imag, rad/s", "wn, rad/s", "zeta", "period, s", "t_half/dbl, s");
  for (const Mode& mode : modes) {
    const double t2 = mode.stable ? mode.time_to_half : mode.time_to_double;
    fmt::print("  {:<14} {:>11.5f} {:>11.5f} {:>9.4f} {:>8.4f} {:>9.3f} {:>11.2f} {}\n", mode.name,
               mode.eigenvalue.real(), mode.eigenvalue.imag(), mode.natural_frequency,
               mode.damping_ratio, mode.period, t2, mode.stable ? "half" : "double");
  }
  return 0;
}

}  // namespace

void add_modes(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "modes",
      "linearise about trim and name the modes by their eigenvectors: short period, "
      "phugoid, roll, dutch roll, spiral");
  add_model_options(cmd, o->model);
  add_altitude_option(cmd, o->altitude_ft);
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
