// airplane trim: the steady power-off glide.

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
  if (o.model.json) {
    // The trim's own keys after the model's name; altitude_ft as given on the command line.
    Json j = {{"model", m.airframe.name}};
    j.update(to_json(t));
    j["altitude_ft"] = o.altitude_ft;
    print_json(j);
    return 0;
  }
  fmt::print("{}: steady glide at {:.0f} ft\n", m.airframe.name, o.altitude_ft);
  fmt::print("  angle of attack   {:8.3f} deg (body)\n", t.alpha / u::deg);
  fmt::print("  flight path       {:8.3f} deg\n", t.gamma / u::deg);
  fmt::print("  pitch attitude    {:8.3f} deg\n", t.theta / u::deg);
  fmt::print("  airspeed          {:8.2f} kt CAS, {:.2f} kt TAS\n", t.cas / u::kt, t.tas / u::kt);
  fmt::print("  dynamic pressure  {:8.3f} lbf/ft^2\n", t.q / u::lbf_ft2);
  fmt::print("  C_L, C_D, L/D     {:.4f}, {:.5f}, {:.2f}\n", t.cl, t.cd, t.cl / t.cd);
  fmt::print("  static margin     {:8.3f} of the wing chord\n", t.static_margin);
  fmt::print("  residual          {:.2e}\n", t.residual);
  return 0;
}

}  // namespace

void add_trim(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("trim", "the steady power-off glide");
  add_model_options(cmd, o->model);
  add_altitude_option(cmd, o->altitude_ft);
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
