#include "airplane/trim.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "airplane/aero.hpp"
#include "airplane/atmosphere.hpp"
#include "airplane/dynamics.hpp"
#include "airplane/error.hpp"
#include "airplane/units.hpp"

namespace airplane {
namespace {

// Aerodynamic force and moment per unit dynamic pressure (m^2 and m^3) at angle of attack
// alpha, unit airspeed, no sideslip, no rotation: with rho = 2 and V = 1, q = 1.
Wrench unit_q_wrench(const Airframe& af, double alpha) {
  return aero_wrench(af, Vec3(std::cos(alpha), 0.0, std::sin(alpha)), Vec3::Zero(), 2.0);
}

// Lift and drag per unit q: L along (sin a, 0, -cos a), D against (cos a, 0, sin a).
struct LiftDrag {
  double L, D;
};
LiftDrag lift_drag(const Vec3& F, double alpha) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  return {F.x() * sa - F.z() * ca, -(F.x() * ca + F.z() * sa)};
}

double cm_of(const Airframe& af, double alpha) {
  return unit_q_wrench(af, alpha).M_b.y() / (af.reference_area * af.reference_chord);
}

constexpr double deg = units::deg;

}  // namespace

double pitching_moment_coefficient(const Airframe& af, double alpha) { return cm_of(af, alpha); }

TrimResult trim(const Airframe& af, double altitude_m, const Environment& env) {
  if (!af.no_mass.empty()) throw InputError("cannot trim: " + af.no_mass);
  if (af.panels.empty())
    throw RuntimeFailure(
        "cannot trim: the model has no aerodynamic panels, so a bare body has "
        "no glide (it can still be flown ballistically with --initial)");
  const double g = gravity(af, env);
  if (!(g > 0.0 && std::isfinite(g)))
    throw RuntimeFailure(fmt::format("cannot trim a glide in gravity g = {} m/s^2", g));
  const double rho = air_density(af, env, altitude_m);
  if (!(rho > 0.0 && std::isfinite(rho)))
    throw RuntimeFailure(fmt::format("cannot trim in air of density {} kg/m^3", rho));
  const double W = af.mass * g;

  // 1. Angle of attack: scan Cm over +-89 deg in steps of 0.25 deg for sign changes, refine
  // each by Brent. The scan runs outwards from 0 deg, both ways, and stops once the stable,
  // positive-lift root nearest 0 deg is known (no unscanned step lies nearer 0 than it): the
  // same grid, the same brackets, the same root as a scan of the whole range, in a fraction
  // of its evaluations (each one a lattice solution with the vortex lattice, which is
  // decambered past stall). Without such a root the whole range is scanned.
  struct Root {
    double alpha;
    bool stable;
    double lift;
  };
  std::vector<Root> roots;
  const double step = 0.25 * deg, lo = -89.0 * deg;
  const int n = static_cast<int>(std::lround(178.0 / 0.25));
  const auto grid = [&](int i) { return lo + i * step; };
  const int mid = n / 2;  // 0 deg
  std::vector<double> cm(static_cast<std::size_t>(n) + 1);
  const auto cm_at = [&](int i) -> double& { return cm[static_cast<std::size_t>(i)]; };
  cm_at(mid) = cm_of(af, grid(mid));
  double cm_min = cm_at(mid), cm_max = cm_at(mid);
  // The step [grid(i - 1), grid(i)], its ends' Cm known.
  const auto scan_step = [&](int i) {
    const double a0 = grid(i - 1), a1 = grid(i), c0 = cm_at(i - 1), c1 = cm_at(i);
    if ((c0 > 0.0) != (c1 > 0.0)) {
      const double a = find_root([&](double x) { return cm_of(af, x); }, a0, a1, c0, c1);
      roots.push_back({a, c1 < c0, lift_drag(unit_q_wrench(af, a).F_b, a).L});
    }
  };
  const auto qualifies = [](const Root& r) { return r.stable && r.lift > 0.0; };
  int left = mid, right = mid;  // grid points scanned: left ... right
  while (left > 0 || right < n) {
    // The nearest qualifying root so far; stop when every unscanned step lies farther out.
    double nearest = std::numeric_limits<double>::infinity();
    for (const Root& r : roots)
      if (qualifies(r)) nearest = std::min(nearest, std::abs(r.alpha));
    const double next_right =
        right < n ? std::abs(grid(right)) : std::numeric_limits<double>::infinity();
    const double next_left =
        left > 0 ? std::abs(grid(left)) : std::numeric_limits<double>::infinity();
    if (std::min(next_left, next_right) > nearest) break;
    if (right < n && (next_right <= next_left || left == 0)) {
      ++right;
      cm_at(right) = cm_of(af, grid(right));
      cm_min = std::min(cm_min, cm_at(right));
      cm_max = std::max(cm_max, cm_at(right));
      scan_step(right);
    } else {
      --left;
      cm_at(left) = cm_of(af, grid(left));
      cm_min = std::min(cm_min, cm_at(left));
      cm_max = std::max(cm_max, cm_at(left));
      scan_step(left + 1);
    }
  }
  // In the order of angle, as a scan from -89 deg finds them.
  std::sort(roots.begin(), roots.end(),
            [](const Root& a, const Root& b) { return a.alpha < b.alpha; });
  const Root* best = nullptr;
  for (const Root& r : roots)
    if (r.stable && r.lift > 0.0 && (!best || std::abs(r.alpha) < std::abs(best->alpha))) best = &r;
  if (!best) {
    if (roots.empty())
      throw RuntimeFailure(fmt::format(
          "cannot trim: the pitching moment never vanishes between -89 and 89 deg of angle of "
          "attack (Cm from {:.4g} to {:.4g}); it is always {}: {}",
          cm_min, cm_max, cm_max < 0 ? "nose-down" : "nose-up",
          cm_max < 0 ? "the CG is too far forward for the tail to balance"
                     : "the CG is too far aft (or the tail too small) to balance"));
    std::string list;
    bool any_stable = false;
    for (const Root& r : roots) {
      list += fmt::format("{}{:.2f} deg ({}, lift {})", list.empty() ? "" : ", ", r.alpha / deg,
                          r.stable ? "stable" : "unstable", r.lift > 0 ? "positive" : "negative");
      any_stable |= r.stable;
    }
    throw RuntimeFailure(fmt::format(
        "cannot trim: no statically stable glide with positive lift; the pitching moment "
        "vanishes at {}: {}",
        list,
        any_stable ? "where the airframe is stable in pitch it has negative lift, so it could "
                     "only glide inverted (the CG is too far forward for the tail to hold the "
                     "nose up)"
                   : "dCm/dalpha > 0 at every equilibrium, so the CG lies aft of the neutral "
                     "point (the CG is too far aft)"));
  }
  TrimResult t;
  t.altitude = altitude_m;
  t.alpha = best->alpha;

  // 2. Flight path: the aerodynamic force balances the weight, tan(gamma) = -D/L.
  const Wrench w = unit_q_wrench(af, t.alpha);
  const LiftDrag ld = lift_drag(w.F_b, t.alpha);
  t.gamma = std::atan2(-ld.D, ld.L);
  t.theta = t.alpha + t.gamma;

  // 3. Airspeed: q |C_F| = W.
  t.q = W / std::hypot(ld.L, ld.D);
  t.tas = std::sqrt(2.0 * t.q / rho);
  const AtmosphereState atm = standard_atmosphere(altitude_m);
  if (!(t.tas < atm.speed_of_sound_m_s))
    throw RuntimeFailure(
        fmt::format("cannot trim: the glide would need {:.4g} m/s, not subsonic "
                    "(Mach {:.3g}); the wing loading is too high",
                    t.tas, t.tas / atm.speed_of_sound_m_s));
  t.cas = cas_from_tas(t.tas, altitude_m);
  t.eas = eas_from_tas(t.tas, altitude_m);
  t.cl = ld.L / af.reference_area;
  t.cd = ld.D / af.reference_area;

  // Static stability by central differences of the exact functions.
  const double h = 1e-5;
  t.cm_alpha = (cm_of(af, t.alpha + h) - cm_of(af, t.alpha - h)) / (2.0 * h);
  t.cl_alpha = (lift_drag(unit_q_wrench(af, t.alpha + h).F_b, t.alpha + h).L -
                lift_drag(unit_q_wrench(af, t.alpha - h).F_b, t.alpha - h).L) /
               (2.0 * h * af.reference_area);
  t.static_margin = -t.cm_alpha / t.cl_alpha;

  // The state, and how well it balances.
  t.state.p_n = Vec3(0.0, 0.0, -altitude_m);
  t.state.q_nb = quat_from_euler({0.0, t.theta, 0.0});
  t.state.v_b = t.tas * Vec3(std::cos(t.alpha), 0.0, std::sin(t.alpha));
  t.state.omega_b = Vec3::Zero();
  const Wrench total = total_wrench(af, t.state, env);
  t.residual = std::max(total.F_b.norm() / W, total.M_b.norm() / (W * af.reference_chord));
  return t;
}

State with_sideslip(const TrimResult& t, double beta) {
  State x = t.state;
  x.v_b = t.tas * Vec3(std::cos(t.alpha) * std::cos(beta), std::sin(beta),
                       std::sin(t.alpha) * std::cos(beta));
  return x;
}

}  // namespace airplane
