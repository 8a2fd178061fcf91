// airplane atmosphere: the US Standard Atmosphere 1976 at one altitude.

#include <fmt/format.h>

#include "cli.hpp"

namespace airplane::cli {
namespace {

struct Options {
  double altitude_ft = 0.0;
  bool json = false;
};

int run(const Options& o) {
  const double h = o.altitude_ft * units::ft;
  const AtmosphereState s = standard_atmosphere(h);
  if (o.json) {
    print_json({{"altitude_ft", o.altitude_ft},
                {"altitude_m", h},
                {"temperature_K", s.temperature_K},
                {"pressure_Pa", s.pressure_Pa},
                {"density_kg_m3", s.density_kg_m3},
                {"speed_of_sound_m_s", s.speed_of_sound_m_s}});
    return 0;
  }
  fmt::print("US Standard Atmosphere 1976 at {:.1f} ft ({:.1f} m)\n", o.altitude_ft, h);
  fmt::print("  temperature     {:.3f} K\n", s.temperature_K);
  fmt::print("  pressure        {:.2f} Pa\n", s.pressure_Pa);
  fmt::print("  density         {:.6f} kg/m^3\n", s.density_kg_m3);
  fmt::print("  speed of sound  {:.3f} m/s\n", s.speed_of_sound_m_s);
  return 0;
}

}  // namespace

void add_atmosphere(CLI::App& app, Registry& r) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("atmosphere", "US Standard Atmosphere 1976 at one altitude");
  cmd->add_option("--altitude-ft", o->altitude_ft, "geometric altitude, ft (-16404 ... 262467)")
      ->required()
      ->check(number_in(-16404.0, 262467.0, "ft"));
  cmd->add_flag("--json", o->json, "print one JSON object on stdout");
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
