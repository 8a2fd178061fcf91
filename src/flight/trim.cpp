#include "airplane/flight/trim.hpp"

#include <fmt/format.h>

#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "airplane/aero/aero.hpp"
#include "airplane/aero/vortex_lattice.hpp"
#include "airplane/core/error.hpp"
#include "airplane/core/units.hpp"
#include "airplane/flight/dynamics.hpp"
#include "airplane/flight/integrate.hpp"
#include "airplane/model/atmosphere.hpp"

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

// Why a glide's state does not balance, from what it is made of.
std::string glide_imbalance_cause(const Airframe& af, const TrimResult& t, const Wrench& total,
                                  const Environment& env) {
  if (const std::string fault =
          lattice_fault(af, t.state.v_b, t.state.omega_b, t.density, env.controls);
      !fault.empty())
    return fault;
  if (!total.F_b.allFinite() || !total.M_b.allFinite() || !std::isfinite(t.q))
    return "the forces or moments there are not finite (a panel or a mass at an absurd "
           "distance, or a surface of absurd size?)";
  if (std::abs(t.cl) < 1e-3)
    return fmt::format(
        "the airframe has almost no lift there (C_L {:.3g}), so the glide's dynamic pressure "
        "q = {:.4g} Pa magnifies the pitching moment left by the root of Cm(alpha)",
        t.cl, t.q);
  return fmt::format(
      "the aerodynamic force at the glide's airspeed ({:.4g} m/s) is not the one the glide was "
      "solved with at unit dynamic pressure: the aerodynamics are not quadratic in the airspeed "
      "there",
      t.tas);
}

constexpr double deg = units::deg;

// The length that makes the moment equations dimensionless, m: S_ref / b_ref, a scale of the
// solver's equations and not a reference quantity of a coefficient (a model's c_ref, its MAC,
// would change where Newton's method stops, and with it the last digits of every study).
double moment_length(const Airframe& af) { return af.reference_area / af.reference_span; }
// m/s: no trim slower than a flight of panels may go (FlightOptions::min_airspeed, 1 m/s):
// the panels' forces need a moving airframe, and a flight from such a trim stops at once.
double min_panel_airspeed() { return FlightOptions{}.min_airspeed; }

}  // namespace

double pitching_moment_coefficient(const Airframe& af, double alpha) { return cm_of(af, alpha); }

namespace {
TrimResult trim_straight(const Airframe& af, double altitude_m, const Environment& env, bool level);
}

TrimResult trim(const Airframe& af, double altitude_m, const Environment& env) {
  return trim_straight(af, altitude_m, env, false);
}

TrimResult level_trim(const Airframe& af, double altitude_m, const Environment& env) {
  if (has_propulsion(af))
    throw InputError(fmt::format(
        "cannot trim level flight of model '{}' without a speed: it has propulsion, whose "
        "throttle holds the flight at a given speed (give --cas-kt, --velocity-m-s, --alpha-deg "
        "or --cl with --level)",
        af.name));
  return trim_straight(af, altitude_m, env, true);
}

namespace {
TrimResult trim_straight(const Airframe& af, double altitude_m, const Environment& env,
                         bool level) {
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
  // The range of the finite Cm scanned (min > max: none was finite).
  double cm_min = std::numeric_limits<double>::infinity(), cm_max = -cm_min;
  const auto span_cm = [&](double c) {
    if (!std::isfinite(c)) return;
    cm_min = std::min(cm_min, c);
    cm_max = std::max(cm_max, c);
  };
  span_cm(cm_at(mid));
  // The angles where the aerodynamics give no finite Cm (loads that overflow): no root is
  // sought there.
  int unsolved = 0;
  double unsolved_lo = 0.0, unsolved_hi = 0.0;
  const auto note_unsolved = [&](int i) {
    if (std::isfinite(cm_at(i))) return;
    unsolved_lo = unsolved++ ? std::min(unsolved_lo, grid(i)) : grid(i);
    unsolved_hi = unsolved > 1 ? std::max(unsolved_hi, grid(i)) : grid(i);
  };
  note_unsolved(mid);
  // The step [grid(i - 1), grid(i)], its ends' Cm known.
  const auto scan_step = [&](int i) {
    const double a0 = grid(i - 1), a1 = grid(i), c0 = cm_at(i - 1), c1 = cm_at(i);
    if (!std::isfinite(c0) || !std::isfinite(c1)) return;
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
      span_cm(cm_at(right));
      note_unsolved(right);
      scan_step(right);
    } else {
      --left;
      cm_at(left) = cm_of(af, grid(left));
      span_cm(cm_at(left));
      note_unsolved(left);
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
    const std::string lattice =
        unsolved == 0 ? std::string()
                      : fmt::format(
                            "; and at {} of the angles scanned, from {:.2f} to {:.2f} deg, "
                            "the pitching moment is not finite, so no glide there can be "
                            "found",
                            unsolved, unsolved_lo / deg, unsolved_hi / deg);
    if (roots.empty() && unsolved > 0)
      throw RuntimeFailure(fmt::format(
          "cannot trim: no glide found: at {} of the {} angles of attack scanned, from {:.2f} to "
          "{:.2f} deg, the pitching moment is not finite (a panel or a mass at an absurd "
          "distance, or a surface of absurd size?), and between the others it does not change "
          "sign",
          unsolved, n + 1, unsolved_lo / deg, unsolved_hi / deg));
    if (roots.empty())
      throw RuntimeFailure(fmt::format(
          "cannot trim: the pitching moment never vanishes between -89 and 89 deg of angle of "
          "attack (Cm from {:.4g} to {:.4g}); it is always {}: {}{}",
          cm_min, cm_max, cm_max < 0 ? "nose-down" : "nose-up",
          cm_max < 0 ? "the CG is too far forward for the tail to balance"
                     : "the CG is too far aft (or the tail too small) to balance",
          lattice));
    std::string list;
    bool any_stable = false;
    for (const Root& r : roots) {
      list += fmt::format("{}{:.2f} deg ({}, lift {})", list.empty() ? "" : ", ", r.alpha / deg,
                          r.stable ? "stable" : "unstable", r.lift > 0 ? "positive" : "negative");
      any_stable |= r.stable;
    }
    throw RuntimeFailure(fmt::format(
        "cannot trim: no statically stable glide with positive lift; the pitching moment "
        "vanishes at {}: {}{}",
        list,
        any_stable ? "where the airframe is stable in pitch it has negative lift, so it could "
                     "only glide inverted (the CG is too far forward for the tail to hold the "
                     "nose up)"
                   : "dCm/dalpha > 0 at every equilibrium, so the CG lies aft of the neutral "
                     "point (the CG is too far aft)",
        lattice));
  }
  TrimResult t;
  t.altitude = altitude_m;
  t.density = rho;
  t.alpha = best->alpha;

  // 2. Flight path: the aerodynamic force balances the weight, tan(gamma) = -D/L; level, an
  // ideal thrust T = D along the flight path balances the drag and the lift the weight.
  const Wrench w = unit_q_wrench(af, t.alpha);
  const LiftDrag ld = lift_drag(w.F_b, t.alpha);
  t.gamma = level ? 0.0 : std::atan2(-ld.D, ld.L);
  t.theta = t.alpha + t.gamma;

  // 3. Airspeed: q |C_F| = W (level: q L = W).
  t.q = level ? W / ld.L : W / std::hypot(ld.L, ld.D);
  if (level && !(ld.L > 0.0))
    throw RuntimeFailure("cannot trim level flight: the lift at the equilibrium is not positive");
  if (level) t.ideal_thrust = t.q * ld.D;
  t.tas = std::sqrt(2.0 * t.q / rho);
  if (!(t.tas >= min_panel_airspeed()))
    throw RuntimeFailure(fmt::format(
        "cannot trim: the glide at alpha {:.4g} deg would fly at {:.4g} m/s ({:.3g} kt), below "
        "the {:g} m/s the panel aerodynamics need (a flight stops there): the aerodynamic force "
        "coefficient |C_F| S = {:.4g} m^2 is far too large for the weight {:.4g} N",
        t.alpha / deg, t.tas, t.tas / units::kt, min_panel_airspeed(), std::hypot(ld.L, ld.D), W));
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
  Environment e = env;
  e.ideal_thrust_b = t.ideal_thrust * Vec3(std::cos(t.alpha), 0.0, std::sin(t.alpha));
  const Wrench total = total_wrench(af, t.state, e);
  t.residual = std::max(total.F_b.norm() / W, total.M_b.norm() / (W * moment_length(af)));
  // A trim is a success only when it balances: its residual finite and within the tolerance.
  if (!(t.residual <= trim_tolerance))
    throw RuntimeFailure(fmt::format(
        "cannot trim: the glide found at alpha {:.6g} deg does not balance: the residual is {:.3g} "
        "(tolerance {:.0e}; |sum F| / W = {:.3g}, |sum M| / (W S_ref/b_ref) = {:.3g}): {}",
        t.alpha / deg, t.residual, trim_tolerance, total.F_b.norm() / W,
        total.M_b.norm() / (W * moment_length(af)), glide_imbalance_cause(af, t, total, e)));
  if (const std::string fault =
          lattice_fault(af, t.state.v_b, t.state.omega_b, t.density, e.controls);
      !fault.empty())
    throw RuntimeFailure(
        fmt::format("cannot trim: the glide found at alpha {:.6g} deg: {}", t.alpha / deg, fault));
  return t;
}
}  // namespace

State with_sideslip(const TrimResult& t, double beta) {
  State x = t.state;
  x.v_b = t.tas * Vec3(std::cos(t.alpha) * std::cos(beta), std::sin(beta),
                       std::sin(t.alpha) * std::cos(beta));
  return x;
}

State with_bank(const State& x, double phi) {
  // The wind x axis in earth axes, x_w,n = R_nb v_b / |v_b|; the new attitude
  // R'_nb = R(phi about x_w,n) R_nb leaves v_b = R'_bn v_n as it was, since the rotation keeps
  // v_n.
  const double V = x.v_b.norm();
  if (!(V > 0.0))
    throw InputError("a bank about the wind axis needs an airspeed, found a state at rest");
  const Vec3 x_w_n = x.q_nb.normalized() * (x.v_b / V);
  State banked = x;
  banked.q_nb = (Quat(Eigen::AngleAxisd(phi, x_w_n)) * x.q_nb.normalized()).normalized();
  return banked;
}

}  // namespace airplane

// ---- The general trim ----

namespace airplane {
namespace {

// The parameters of a steady flight, of which a trim solves for some and holds the others.
enum Param : int {
  p_alpha,
  p_speed,
  p_gamma,
  p_throttle,
  p_elevator,
  p_aileron,
  p_rudder,
  p_sideslip,
  p_bank,
  p_rate,
  param_count
};
constexpr std::array<const char*, param_count> param_names = {
    "alpha_rad",   "tas_m_s",    "gamma_rad",    "throttle", "elevator_rad",
    "aileron_rad", "rudder_rad", "sideslip_rad", "bank_rad", "turn_rate_rad_s"};
using Params = std::array<double, param_count>;

// The equations: body-axis accelerations (dv/dt over g, I domega/dt over W c_ref) and, for a
// C_L target, the lift coefficient's error.
constexpr int dynamics_rows = 6;
constexpr std::array<const char*, dynamics_rows + 1> residual_names = {
    "u_dot_g", "v_dot_g", "w_dot_g", "l_wc", "m_wc", "n_wc", "cl_error"};

// The wind axes in body axes for angle of attack alpha and sideslip beta (Etkin & Reid,
// "Dynamics of Flight", 3rd ed., sec. 4.2; Stevens, Lewis & Johnson, sec. 2.3): x_w along
// the air velocity, z_w in the plane of symmetry, y_w = z_w x x_w. Columns of R_bw.
Mat3 wind_axes_in_body(double alpha, double beta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  Mat3 R_bw;
  R_bw.col(0) = Vec3(ca * cb, sb, sa * cb);
  R_bw.col(1) = Vec3(-ca * sb, cb, -sa * sb);
  R_bw.col(2) = Vec3(-sa, 0.0, ca);
  return R_bw;
}

// Everything the trim's residual needs, fixed for one trim.
struct Problem {
  const Airframe& af;
  Environment env;  // with the density fixed, controls set per evaluation
  double altitude, rho, W;
  int elevator = -1, aileron = -1, rudder = -1;
  std::optional<double> cl_target;
  std::vector<int> unknowns;  // into Params
  std::vector<int> rows;      // into the residual (0 ... 6)
  Controls held;              // the held controls' deflections (TrimTarget::held)
  // Level flight without propulsion: p_throttle is an ideal thrust along the flight path, in
  // units of the weight (TrimTarget::level).
  bool ideal = false;

  // The ideal thrust of `p` in body axes, N: T x_w at the CG.
  Vec3 ideal_thrust_b(const Params& p) const {
    if (!ideal) return Vec3::Zero();
    return p[p_throttle] * W * wind_axes_in_body(p[p_alpha], p[p_sideslip]).col(0);
  }

  Controls controls(const Params& p) const {
    Controls c = held;
    if (elevator >= 0) c[elevator] = p[p_elevator];
    if (aileron >= 0) c[aileron] = p[p_aileron];
    if (rudder >= 0) c[rudder] = p[p_rudder];
    c.throttle = ideal ? 0.0 : p[p_throttle];
    return c;
  }

  // The steady flight of `p`: wind axes turned from earth axes by heading 0, flight-path
  // angle gamma and bank mu (3-2-1: R_nw = R_z(0) R_y(gamma) R_x(mu)), the body from the wind
  // axes by alpha and beta (R_nb = R_nw R_bw^T); in a steady turn the body turns at the rate
  // of turn about the earth vertical, omega_b = psi_dot R_nb^T e_z (Stevens, Lewis &
  // Johnson, sec. 3.6, the turn's body rates).
  State state(const Params& p) const {
    const Mat3 R_nw = quat_from_euler({p[p_bank], p[p_gamma], 0.0}).toRotationMatrix();
    const Mat3 R_bw = wind_axes_in_body(p[p_alpha], p[p_sideslip]);
    const Mat3 R_nb = R_nw * R_bw.transpose();
    State x;
    x.p_n = Vec3(0.0, 0.0, -altitude);
    x.q_nb = Quat(R_nb).normalized();
    x.v_b = p[p_speed] * R_bw.col(0);
    x.omega_b = p[p_rate] * R_nb.transpose().col(2);
    return x;
  }

  // The aerodynamic force in wind axes (D, Y, L), N.
  Vec3 wind_forces(const Params& p, const State& x) const {
    const Wrench w = aero_wrench(af, x.v_b, x.omega_b, rho, controls(p));
    const Mat3 R_bw = wind_axes_in_body(p[p_alpha], p[p_sideslip]);
    const Vec3 F_w = R_bw.transpose() * w.F_b;
    return {-F_w.x(), F_w.y(), -F_w.z()};
  }

  double lift_coefficient(const Params& p) const {
    const double q = 0.5 * rho * p[p_speed] * p[p_speed];
    return wind_forces(p, state(p)).z() / (q * af.reference_area);
  }

  // All seven residuals (the last 0 without a C_L target).
  Eigen::Matrix<double, dynamics_rows + 1, 1> all_residuals(const Params& p) const {
    Environment e = env;
    e.controls = controls(p);
    e.ideal_thrust_b = ideal_thrust_b(p);
    const StateDerivative d = derivative(af, state(p), e);
    Eigen::Matrix<double, dynamics_rows + 1, 1> r;
    r.head<3>() = d.v_dot_b / *env.g;
    r.segment<3>(3) = af.inertia_b * d.omega_dot_b / (W * moment_length(af));
    r(6) = cl_target ? lift_coefficient(p) - *cl_target : 0.0;
    return r;
  }

  Eigen::VectorXd residual(const Params& p) const {
    const auto all = all_residuals(p);
    Eigen::VectorXd r(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) r(static_cast<Eigen::Index>(i)) = all(rows[i]);
    return r;
  }

  // The scale of each parameter: finite-difference steps are 1e-6 of it, and Newton's steps
  // are limited to a fraction of it.
  double scale(int k, const Params& p) const {
    switch (k) {
      case p_speed:
        return std::max(p[p_speed], 1.0);
      case p_rate:
        return *env.g / std::max(p[p_speed], 1.0);
      default:
        return 1.0;
    }
  }
};

double max_norm(const Eigen::VectorXd& r) { return r.size() ? r.cwiseAbs().maxCoeff() : 0.0; }

// Newton's method on the problem's unknowns with a central-difference Jacobian, each step
// limited (alpha, angles and controls by 0.1 rad, the airspeed by a fifth, the throttle by
// 0.2) and halved until the residual's max norm falls (Dennis & Schnabel, "Numerical Methods
// for Unconstrained Optimization and Nonlinear Equations", 1983, sec. 6.3, backtracking).
// Returns the iterations taken; `p` ends at the best point found.
int solve(const Problem& pr, Params& p) {
  const auto n = static_cast<Eigen::Index>(pr.unknowns.size());
  Eigen::VectorXd r = pr.residual(p);
  double norm = max_norm(r);
  int it = 0;
  for (; it < 50 && norm > 1e-14; ++it) {
    // Jacobian by central differences: J e_j = (r(p + h e_j) - r(p - h e_j)) / (2 h).
    Eigen::MatrixXd J(r.size(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const int k = pr.unknowns[static_cast<std::size_t>(j)];
      const double h = 1e-6 * pr.scale(k, p);
      Params a = p, b = p;
      a[static_cast<std::size_t>(k)] += h;
      b[static_cast<std::size_t>(k)] -= h;
      J.col(j) = (pr.residual(a) - pr.residual(b)) / (2.0 * h);
    }
    const Eigen::VectorXd step = J.colPivHouseholderQr().solve(-r);
    if (!step.allFinite()) break;
    // Limit the step.
    double shrink = 1.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const int k = pr.unknowns[static_cast<std::size_t>(j)];
      const double limit = (k == p_speed ? 0.2 : k == p_throttle ? 0.2 : 0.1) * pr.scale(k, p);
      shrink = std::min(shrink, limit / std::max(std::abs(step(j)), 1e-300));
    }
    // Backtrack until the residual falls.
    double t = std::min(shrink, 1.0);
    bool better = false;
    Params next = p;
    Eigen::VectorXd r_next;
    for (int halvings = 0; halvings < 30; ++halvings, t *= 0.5) {
      next = p;
      for (Eigen::Index j = 0; j < n; ++j)
        next[static_cast<std::size_t>(pr.unknowns[static_cast<std::size_t>(j)])] += t * step(j);
      r_next = pr.residual(next);
      if (r_next.allFinite() && max_norm(r_next) < norm) {
        better = true;
        break;
      }
    }
    if (!better) break;
    const double previous = norm;
    p = next;
    r = r_next;
    norm = max_norm(r);
    // Converged to rounding: a full step that gains less than a factor 2 below the tolerance.
    if (norm < trim_tolerance && norm > 0.5 * previous) {
      ++it;
      break;
    }
  }
  return it;
}

// The lift curve of the airframe with its controls at zero and no rotation, per unit q, from
// -10 deg up to its first peak (at most 40 deg), in steps of 0.5 deg.
struct LiftCurve {
  std::vector<double> alpha, cl;
  double cl_max() const { return cl.empty() ? 0.0 : *std::max_element(cl.begin(), cl.end()); }
  double alpha_at_max() const {
    return alpha[static_cast<std::size_t>(std::max_element(cl.begin(), cl.end()) - cl.begin())];
  }
  // The smallest angle where the curve reaches `c`, by linear interpolation; nullopt above
  // the peak.
  std::optional<double> alpha_for(double c) const {
    if (cl.empty()) return std::nullopt;
    if (c <= cl.front()) {
      // Below the scan: extrapolate along its first step.
      const double slope = (cl[1] - cl[0]) / (alpha[1] - alpha[0]);
      return slope > 0.0 ? std::optional<double>(alpha[0] + (c - cl[0]) / slope) : std::nullopt;
    }
    for (std::size_t i = 1; i < cl.size(); ++i)
      if (cl[i] >= c)
        return alpha[i - 1] + (c - cl[i - 1]) / (cl[i] - cl[i - 1]) * (alpha[i] - alpha[i - 1]);
    return std::nullopt;
  }
};

LiftCurve lift_curve(const Airframe& af) {
  LiftCurve c;
  for (double a = -10.0 * deg; a <= 40.0 * deg + 1e-12; a += 0.5 * deg) {
    const double cl = lift_drag(unit_q_wrench(af, a).F_b, a).L / af.reference_area;
    if (!c.cl.empty() && cl < c.cl.back()) break;  // past the first peak
    c.alpha.push_back(a);
    c.cl.push_back(cl);
  }
  return c;
}

// The index of the control `name` of the airframe, or -1.
int control_named(const Airframe& af, const std::string& name) {
  const auto it = std::find(af.controls.begin(), af.controls.end(), name);
  return it == af.controls.end() ? -1 : static_cast<int>(it - af.controls.begin());
}

std::string controls_list(const Airframe& af) {
  std::string s;
  for (const std::string& c : af.controls) s += (s.empty() ? "" : ", ") + c;
  return s.empty() ? "none" : s;
}

// The angle of a table's lift peak, rad: its largest c_l within 40 deg above its zero-lift
// angle (the stall of the attached flow).
double stall_angle(const AirfoilTable& table) {
  const double a0 = table.zero_lift_alpha();
  double best = a0, cl_best = table.at(a0).cl;
  for (double a = a0; a <= a0 + 40.0 * units::deg; a += 0.1 * units::deg)
    if (const double cl = table.at(a).cl; cl > cl_best) cl_best = cl, best = a;
  return best;
}

// Why a trim with deflected flaps may not exist (vortex lattice): a deflected control moves
// its sections' zero-lift angle by tau delta but reads the section's own table there
// (controls.hpp, FlapEffect), so its c_l max does not rise and a strip of a large flap stalls
// at a small angle of attack; past the stall the lattice's decambering has more than one
// solution (one wing's flapped strips stalled and not the other's), and Newton's method may
// settle on none or on an asymmetric one. Empty when no flapped strip is past its stall.
std::string stalled_flaps(const Airframe& af, const State& x, const Controls& c, double rho) {
  if (!af.lattice) return {};
  const std::vector<FlapEffect> flaps = strip_flaps(af, c);
  const LatticeSolution s =
      lattice_solution(*af.lattice, af.airfoils, x.v_b, x.omega_b, rho, flaps.data());
  int stalled = 0, flapped = 0;
  double worst = 0.0, stall = 0.0;
  for (std::size_t j = 0; j < flaps.size(); ++j) {
    if (flaps[j].alpha_shift == 0.0) continue;
    ++flapped;
    const AirfoilTable& t = af.airfoils[static_cast<std::size_t>(af.lattice->strip_airfoil[j])];
    const double limit = stall_angle(t);
    if (s.strip_alpha(static_cast<Eigen::Index>(j)) > limit) {
      ++stalled;
      if (s.strip_alpha(static_cast<Eigen::Index>(j)) - limit > worst - stall)
        worst = s.strip_alpha(static_cast<Eigen::Index>(j)), stall = limit;
    }
  }
  if (stalled == 0) return {};
  return fmt::format(
      "the deflected controls' sections are stalled: {} of {} strips read their table at up "
      "to {:.1f} deg, past its lift peak at {:.1f} deg (a deflection moves a section's zero-lift "
      "angle by tau delta and keeps its c_l max; hold less flap or fly faster); ",
      stalled, flapped, worst / units::deg, stall / units::deg);
}

std::string describe(const TrimTarget& t) {
  std::string s;
  switch (t.speed) {
    case TrimTarget::Speed::cas:
      s = fmt::format("{:.4g} kt CAS", t.value / units::kt);
      break;
    case TrimTarget::Speed::alpha:
      s = fmt::format("alpha {:.4g} deg", t.value / deg);
      break;
    case TrimTarget::Speed::cl:
      s = fmt::format("C_L {:.4g}", t.value);
      break;
    case TrimTarget::Speed::tas:
      s = fmt::format("{:.4g} m/s TAS", t.value);
      break;
  }
  s += t.level ? ", level" : ", gliding";
  for (const auto& [name, value] : t.held) s += fmt::format(", {} {:.4g} deg", name, value / deg);
  if (t.turn == TrimTarget::Turn::bank) s += fmt::format(", banked {:.4g} deg", t.turn_value / deg);
  if (t.turn == TrimTarget::Turn::rate)
    s += fmt::format(", turning at {:.4g} deg/s", t.turn_value / deg);
  return s;
}

// The target's values, checked.
void check_target(const TrimTarget& target) {
  if (!std::isfinite(target.value))
    throw InputError(fmt::format("trim target: expected a finite value, found {}", target.value));
  if (target.speed == TrimTarget::Speed::cas && !(target.value > 0.0))
    throw InputError(fmt::format("trim target: CAS: expected a speed > 0, found {:g} kt",
                                 target.value / units::kt));
  if (target.speed == TrimTarget::Speed::tas && !(target.value > 0.0))
    throw InputError(
        fmt::format("trim target: TAS: expected a speed > 0, found {:g} m/s", target.value));
  if (target.speed == TrimTarget::Speed::cl && !(target.value > 0.0))
    throw InputError(
        fmt::format("trim target: C_L: expected a lift coefficient > 0, found {:g}", target.value));
  if (target.speed == TrimTarget::Speed::alpha && !(std::abs(target.value) < 90.0 * deg))
    throw InputError(
        fmt::format("trim target: alpha: expected an angle within +-90 deg, found {:g} deg",
                    target.value / deg));
  if (target.turn == TrimTarget::Turn::bank &&
      !(std::isfinite(target.turn_value) && std::abs(target.turn_value) < 90.0 * deg))
    throw InputError(
        fmt::format("trim target: bank: expected an angle within +-90 deg, found {:g} deg",
                    target.turn_value / deg));
  if (target.turn == TrimTarget::Turn::rate && !std::isfinite(target.turn_value))
    throw InputError(
        fmt::format("trim target: turn rate: expected a finite rate, found {}", target.turn_value));
}

// The controls the trim solves for, by name: the elevator, in a turn the aileron and rudder.
void find_trim_controls(Problem& pr, const TrimTarget& target, bool turning) {
  const Airframe& af = pr.af;
  pr.elevator = control_named(af, "elevator");
  if (turning) {
    pr.aileron = control_named(af, "aileron");
    pr.rudder = control_named(af, "rudder");
  }
  std::vector<std::string> missing;
  if (pr.elevator < 0) missing.push_back("elevator");
  if (turning && pr.aileron < 0) missing.push_back("aileron");
  if (turning && pr.rudder < 0) missing.push_back("rudder");
  if (!missing.empty()) {
    std::string m;
    for (const std::string& s : missing) m += (m.empty() ? "" : ", ") + s;
    throw InputError(fmt::format(
        "cannot trim {}: model '{}': expected the control{} {} (the trim finds {} by name), "
        "found the controls: {}",
        describe(target), af.name, missing.size() > 1 ? "s" : "", m,
        turning ? "elevator, aileron and rudder" : "the elevator", controls_list(af)));
  }
}

// The held controls, by name: any control the trim does not solve for.
void hold_controls(Problem& pr, const TrimTarget& target) {
  const Airframe& af = pr.af;
  std::vector<bool> is_held(af.controls.size(), false);
  for (const auto& [name, value] : target.held) {
    const int k = control_named(af, name);
    if (k < 0)
      throw InputError(fmt::format(
          "cannot trim {}: model '{}': expected a control to hold, one of: {}; found '{}'",
          describe(target), af.name, controls_list(af), name));
    if (k == pr.elevator || k == pr.aileron || k == pr.rudder)
      throw InputError(fmt::format(
          "cannot trim {}: the {} is solved for by the trim, it cannot be held (hold other "
          "controls, e.g. a flap)",
          describe(target), name));
    if (is_held[static_cast<std::size_t>(k)])
      throw InputError(fmt::format("cannot trim {}: the {} is held twice", describe(target), name));
    if (!std::isfinite(value))
      throw InputError(fmt::format("cannot trim {}: the {}: expected a finite deflection, found {}",
                                   describe(target), name, value));
    is_held[static_cast<std::size_t>(k)] = true;
    pr.held[k] = value;
  }
}

// The air: the environment's density when it fixes one, else the model's, else the standard
// atmosphere's; the gravity g and the weight.
void set_air(Problem& pr, const Environment& environment, const TrimTarget& target, double g) {
  const Airframe& af = pr.af;
  pr.rho = air_density(af, environment, target.altitude);
  if (!(pr.rho > 0.0 && std::isfinite(pr.rho)))
    throw RuntimeFailure(fmt::format("cannot trim in air of density {} kg/m^3", pr.rho));
  pr.env.density = pr.rho;
  pr.env.g = g;
  pr.W = af.mass * g;
}

// The unknowns and equations of the target, with the target's own values set in the
// parameters returned.
Params unknowns_and_equations(Problem& pr, const TrimTarget& target, bool turning) {
  Params p{};
  std::vector<int>& u = pr.unknowns;
  switch (target.speed) {
    case TrimTarget::Speed::cas:
      p[p_speed] = tas_from_cas(target.value, target.altitude);
      u.push_back(p_alpha);
      break;
    case TrimTarget::Speed::alpha:
      p[p_alpha] = target.value;
      u.push_back(p_speed);
      break;
    case TrimTarget::Speed::cl:
      pr.cl_target = target.value;
      u.push_back(p_alpha);
      u.push_back(p_speed);
      break;
    case TrimTarget::Speed::tas:
      p[p_speed] = target.value;
      u.push_back(p_alpha);
      break;
  }
  u.push_back(p_elevator);
  u.push_back(target.level ? p_throttle : p_gamma);
  if (turning) {
    u.push_back(p_aileron);
    u.push_back(p_rudder);
    u.push_back(target.turn == TrimTarget::Turn::bank ? p_rate : p_bank);
    if (target.turn == TrimTarget::Turn::bank) p[p_bank] = target.turn_value;
    if (target.turn == TrimTarget::Turn::rate) p[p_rate] = target.turn_value;
    pr.rows = {0, 1, 2, 3, 4, 5};
  } else {
    pr.rows = {0, 2, 4};  // straight: the lateral rows vanish by symmetry
  }
  if (pr.cl_target) pr.rows.push_back(6);
  return p;
}

// The first guess, from the lift curve at zero deflections: the C_L that carries the load
// factor of the turn, the angle that gives it, the glide's angle -atan(C_D / C_L).
void first_guess(const Problem& pr, const TrimTarget& target, bool turning, double g,
                 const LiftCurve& curve, Params& p) {
  const double S = pr.af.reference_area;
  const auto bank_for = [&](double V) {
    return target.turn == TrimTarget::Turn::rate ? std::atan(V * target.turn_value / g) : p[p_bank];
  };
  const auto stall = [&](double cl_needed) {
    return RuntimeFailure(fmt::format(
        "no trim at {}: stall: it needs C_L {:.4g}, beyond the airframe's maximum {:.4g} (at "
        "alpha {:.2f} deg, controls at zero)",
        describe(target), cl_needed, curve.cl_max(), curve.alpha_at_max() / deg));
  };
  if (target.speed == TrimTarget::Speed::cas || target.speed == TrimTarget::Speed::tas) {
    const double V = p[p_speed], q = 0.5 * pr.rho * V * V;
    p[p_bank] = bank_for(V);
    const double cl = pr.W / std::cos(p[p_bank]) / (q * S);
    const auto a = curve.alpha_for(cl);
    if (!a) throw stall(cl);
    p[p_alpha] = *a;
  } else {
    double cl = target.value;
    if (target.speed == TrimTarget::Speed::alpha) {
      if (!curve.alpha.empty() && target.value > curve.alpha_at_max())
        throw RuntimeFailure(fmt::format(
            "no trim at {}: stall: the angle of attack lies past the lift curve's peak (C_L "
            "max {:.4g} at alpha {:.2f} deg, controls at zero)",
            describe(target), curve.cl_max(), curve.alpha_at_max() / deg));
      cl = lift_drag(unit_q_wrench(pr.af, target.value).F_b, target.value).L / S;
      if (!(cl > 0.0))
        throw RuntimeFailure(fmt::format(
            "no trim at {}: the lift there is not positive (C_L {:.4g} with the controls at "
            "zero)",
            describe(target), cl));
    } else {
      const auto a = curve.alpha_for(cl);
      if (!a) throw stall(cl);
      p[p_alpha] = *a;
    }
    // q = n W / (C_L S), with the turn's bank from the airspeed (a few rounds for a rate).
    p[p_bank] = bank_for(0.0);
    for (int k = 0; k < 4; ++k) {
      p[p_speed] = std::sqrt(2.0 * pr.W / std::cos(p[p_bank]) / (cl * S) / pr.rho);
      p[p_bank] = bank_for(p[p_speed]);
    }
  }
  {
    const LiftDrag ld = lift_drag(unit_q_wrench(pr.af, p[p_alpha]).F_b, p[p_alpha]);
    p[p_gamma] = target.level ? 0.0 : std::atan2(-ld.D, ld.L);
  }
  if (turning && target.turn == TrimTarget::Turn::bank)
    p[p_rate] = g * std::tan(p[p_bank]) / p[p_speed];
  if (target.level) p[p_throttle] = pr.ideal ? 0.1 : 0.5;
}

// Newton's method that found no steady flight, said why: stalled flapped strips, an
// asymmetric airframe flown straight, not enough power, stall or the elevator at its stop.
void explain_failure(const Problem& pr, const Params& p, const TrimTarget& target, bool turning,
                     const LiftCurve& curve, double worst, double lateral, int iterations) {
  const Airframe& af = pr.af;
  // Stalled flapped strips first: they make both the non-convergence and an asymmetric
  // solution of a symmetric airframe.
  const bool failed = !(worst <= trim_tolerance) || (!turning && !(lateral <= trim_tolerance));
  const State x = pr.state(p);
  // A lattice that found no flow at the last iterate (its loads NaN): that is why.
  if (const std::string fault =
          failed ? lattice_fault(af, x.v_b, x.omega_b, pr.rho, pr.controls(p)) : std::string();
      !fault.empty())
    throw RuntimeFailure(fmt::format(
        "no trim at {}: stall: {}; Newton's method found no steady flight (residual {:.3g} after "
        "{} iterations)",
        describe(target), fault, worst, iterations));
  const std::string flaps_stalled =
      failed ? stalled_flaps(af, x, pr.controls(p), pr.rho) : std::string();
  if (!flaps_stalled.empty())
    throw RuntimeFailure(fmt::format(
        "no trim at {}: {}Newton's method found no steady flight (residual {:.3g} after {} "
        "iterations, lateral residual {:.3g})",
        describe(target), flaps_stalled, worst, iterations, lateral));
  if (!turning && lateral > trim_tolerance)
    throw RuntimeFailure(fmt::format(
        "no straight trim at {}: the airframe is not symmetric: with the aileron and rudder at "
        "zero (and the held controls as given) the lateral equations leave a residual {:.3g} (a "
        "straight trim solves the longitudinal ones only; hold only symmetric controls, or trim "
        "in a turn)",
        describe(target), lateral));
  if (!(worst <= trim_tolerance) && target.level && !pr.ideal) {
    // Level flight failed: the same flight at full throttle with the flight path free says
    // whether the power suffices (the thrust falls to zero at the propeller's V0, so the
    // throttle may have no effect at all).
    Problem full = pr;
    std::replace(full.unknowns.begin(), full.unknowns.end(), static_cast<int>(p_throttle),
                 static_cast<int>(p_gamma));
    Params q = p;
    q[p_throttle] = 1.0;
    solve(full, q);
    if (max_norm(full.residual(q)) <= trim_tolerance && q[p_gamma] < 0.0)
      throw RuntimeFailure(
          fmt::format("no trim at {}: not enough power: at full throttle it descends at {:.3f} deg",
                      describe(target), q[p_gamma] / deg));
  }
  if (!(worst <= trim_tolerance)) {
    std::string unk;
    for (int k : pr.unknowns)
      unk += fmt::format("{}{} {:.6g}", unk.empty() ? "" : ", ",
                         param_names[static_cast<std::size_t>(k)], p[static_cast<std::size_t>(k)]);
    // The likely causes first (stall, the elevator past its stop), then the solver's account.
    std::string causes;
    if (!curve.alpha.empty() && p[p_alpha] > curve.alpha_at_max() - 0.5 * deg)
      causes += fmt::format(
          "stall: the angle of attack reached the lift curve's peak at {:.2f} deg (C_L max "
          "{:.4g} with the controls at zero); ",
          curve.alpha_at_max() / deg, curve.cl_max());
    if (pr.elevator >= 0 &&
        !af.control_limits[static_cast<std::size_t>(pr.elevator)].within(p[p_elevator]))
      causes +=
          fmt::format("the elevator went to {:.2f} deg, beyond its stop; ", p[p_elevator] / deg);
    throw RuntimeFailure(
        fmt::format("no trim at {}: {}Newton's method did not converge (residual {:.3g} after {} "
                    "iterations, tolerance {:.0e}; last unknowns: {})",
                    describe(target), causes, worst, iterations, trim_tolerance, unk));
  }
}

// Stall: the lift must still grow with alpha at the trim (controls and rates held); the
// slopes dC_L/dalpha and dC_m/dalpha by central differences.
void static_slopes(const Problem& pr, const Params& p, const TrimTarget& target, double q,
                   TrimResult& t) {
  const Airframe& af = pr.af;
  const double S = af.reference_area;
  const auto cl_at = [&](double a) {
    Params b = p;
    b[p_alpha] = a;
    return pr.lift_coefficient(b);
  };
  const auto cm_at = [&](double a) {
    Params b = p;
    b[p_alpha] = a;
    const State xb = pr.state(b);
    return aero_wrench(af, xb.v_b, xb.omega_b, pr.rho, pr.controls(b)).M_b.y() /
           (q * S * af.reference_chord);
  };
  const double h = 1e-5;
  t.cl_alpha = (cl_at(p[p_alpha] + h) - cl_at(p[p_alpha] - h)) / (2.0 * h);
  t.cm_alpha = (cm_at(p[p_alpha] + h) - cm_at(p[p_alpha] - h)) / (2.0 * h);
  if (!(t.cl_alpha > 0.0))
    throw RuntimeFailure(fmt::format(
        "no trim at {}: stall: the trim's angle of attack {:.2f} deg lies past the lift curve's "
        "peak (dC_L/dalpha = {:.3g} per rad with the trim's controls)",
        describe(target), p[p_alpha] / deg, t.cl_alpha));
}

// The controls against their limits: each control's value and travel; beyond a stop, or a
// throttle outside 0 ... 1, an error when the target enforces the limits.
void check_limits(const Problem& pr, const TrimTarget& target, SteadyTrim& out) {
  const Airframe& af = pr.af;
  for (std::size_t i = 0; i < af.controls.size(); ++i) {
    TrimControl c;
    c.name = af.controls[i];
    c.index = static_cast<int>(i);
    c.value = out.controls[c.index];
    if (i < af.control_limits.size()) {
      c.min = af.control_limits[i].min;
      c.max = af.control_limits[i].max;
    }
    c.unknown = c.index == pr.elevator || c.index == pr.aileron || c.index == pr.rudder;
    c.within_limits = ControlLimits{c.min, c.max}.within(c.value);
    out.within_limits &= c.within_limits;
    out.control_values.push_back(c);
  }
  const bool throttle_ok =
      !target.level || pr.ideal || (out.throttle >= 0.0 && out.throttle <= 1.0);
  out.within_limits &= throttle_ok;
  if (target.enforce_limits) {
    for (const TrimControl& c : out.control_values)
      if (!c.within_limits)
        throw RuntimeFailure(
            fmt::format("no trim at {}: the {} would need {:.3f} deg, beyond its stop at {:g} deg "
                        "(travel {} ... {} deg){}",
                        describe(target), c.name, c.value / deg,
                        (c.min && c.value < *c.min ? *c.min : *c.max) / deg,
                        c.min ? fmt::format("{:g}", *c.min / deg) : "unlimited",
                        c.max ? fmt::format("{:g}", *c.max / deg) : "unlimited",
                        c.name == "elevator" && c.min && c.value < *c.min
                            ? ": the tail cannot hold the nose up this slow (or at this C_L)"
                            : ""));
    if (out.throttle > 1.0)
      throw RuntimeFailure(
          fmt::format("no trim at {}: not enough power: level flight needs throttle {:.3f} > 1",
                      describe(target), out.throttle));
    if (out.throttle < 0.0)
      throw RuntimeFailure(fmt::format(
          "no trim at {}: level flight needs throttle {:.3f} < 0, less thrust than at idle "
          "(the airframe would climb at idle; it can only descend here)",
          describe(target), out.throttle));
  }
}

}  // namespace

SteadyTrim trim(const Airframe& af, const TrimTarget& target, const Environment& environment) {
  if (!af.no_mass.empty()) throw InputError("cannot trim: " + af.no_mass);
  if (af.panels.empty()) throw RuntimeFailure("cannot trim: the model has no aerodynamic panels");
  // The gravity: the environment's, else the model's.
  const double g = gravity(af, environment);
  if (!(g > 0.0 && std::isfinite(g)))
    throw RuntimeFailure(fmt::format("cannot trim in gravity g = {} m/s^2", g));
  const bool turning = target.turn != TrimTarget::Turn::none;
  check_target(target);

  // The controls the trim needs, by name, and those held.
  Problem pr{af, environment, target.altitude, 0.0, 0.0, -1, -1, -1, std::nullopt, {}, {}, {}};
  find_trim_controls(pr, target, turning);
  hold_controls(pr, target);
  const bool propulsion = has_propulsion(af);
  pr.ideal = target.level && !propulsion;

  set_air(pr, environment, target, g);
  const double S = af.reference_area;

  // Unknowns and equations.
  Params p = unknowns_and_equations(pr, target, turning);

  const LiftCurve curve = lift_curve(af);
  first_guess(pr, target, turning, g, curve, p);

  // Newton.
  SteadyTrim out;
  out.iterations = solve(pr, p);
  const auto all = pr.all_residuals(p);
  double worst = 0.0;
  for (int row : pr.rows) worst = std::max(worst, std::abs(all(row)));
  for (int row = 0; row < dynamics_rows; ++row) worst = std::max(worst, std::abs(all(row)));
  double lateral = 0.0;
  for (int row : {1, 3, 5}) lateral = std::max(lateral, std::abs(all(row)));
  // No steady flight (or a straight one the lateral equations refuse): say why.
  if (!(worst <= trim_tolerance) || (!turning && lateral > trim_tolerance))
    explain_failure(pr, p, target, turning, curve, worst, lateral, out.iterations);
  if (!(p[p_speed] >= min_panel_airspeed()))
    throw RuntimeFailure(
        fmt::format("no trim at {}: the airspeed would be {:.4g} m/s, below the {:g} m/s the panel "
                    "aerodynamics need (a flight stops there)",
                    describe(target), p[p_speed], min_panel_airspeed()));
  const State x = pr.state(p);
  const double V = p[p_speed], q = 0.5 * pr.rho * V * V;
  const AtmosphereState atm = standard_atmosphere(target.altitude);
  if (!(V < atm.speed_of_sound_m_s))
    throw RuntimeFailure(
        fmt::format("no trim at {}: it would need {:.4g} m/s, not subsonic", describe(target), V));

  // Stall: the lift must still grow with alpha at the trim (controls and rates held), and no
  // deflected control's strips may be past their section's peak: there the lattice's
  // decambering has more than one solution (stalled_flaps()), and which one Newton's method
  // settles on is an accident of its path, not a flight to report.
  TrimResult& t = out.flight;
  static_slopes(pr, p, target, q, t);
  if (const std::string stalled = stalled_flaps(af, x, pr.controls(p), pr.rho); !stalled.empty())
    throw RuntimeFailure(fmt::format(
        "no trim at {}: stall: {}the balance found (alpha {:.2f} deg) is one of several the "
        "stalled strips allow, not a steady flight to trust",
        describe(target), stalled, p[p_alpha] / deg));
  // A balance of loads whose decambering did not converge is no trim.
  if (const std::string fault = lattice_fault(af, x.v_b, x.omega_b, pr.rho, pr.controls(p));
      !fault.empty())
    throw RuntimeFailure(fmt::format("no trim at {}: stall: {}", describe(target), fault));

  // The trim's flight.
  const Vec3 DYL = pr.wind_forces(p, x);
  const EulerAngles e = euler_from_quat(x.q_nb);
  t.altitude = target.altitude;
  t.density = pr.rho;
  t.alpha = p[p_alpha];
  t.gamma = p[p_gamma];
  t.theta = e.theta;
  t.tas = V;
  t.cas = cas_from_tas(V, target.altitude);
  t.eas = eas_from_tas(V, target.altitude);
  t.q = q;
  t.cl = DYL.z() / (q * S);
  t.cd = DYL.x() / (q * S);
  t.static_margin = -t.cm_alpha / t.cl_alpha;
  t.residual = worst;
  t.state = x;

  // The load factor: the non-gravitational force m (dv/dt + omega x v - R_nb^T g) in wind
  // axes; n = L / W = -Z_w / W.
  Environment ev = pr.env;
  ev.controls = pr.controls(p);
  ev.ideal_thrust_b = pr.ideal_thrust_b(p);
  const StateDerivative d = derivative(af, x, ev);
  const Mat3 R_nb = x.q_nb.toRotationMatrix();
  const Vec3 F_b = af.mass * (d.v_dot_b + x.omega_b.cross(x.v_b) - g * R_nb.row(2).transpose());
  const Vec3 F_w = wind_axes_in_body(p[p_alpha], p[p_sideslip]).transpose() * F_b;
  out.load_factor = -F_w.z() / pr.W;
  out.side_force = F_w.y() / pr.W;
  out.bank = p[p_bank];
  out.roll = e.phi;
  out.turn_rate = p[p_rate];
  out.sideslip = p[p_sideslip];
  out.has_propulsion = propulsion;
  out.throttle = pr.ideal ? 0.0 : p[p_throttle];
  out.ideal_thrust = pr.ideal ? p[p_throttle] * pr.W : 0.0;
  t.ideal_thrust = out.ideal_thrust;
  out.controls = pr.controls(p);
  for (int k : pr.unknowns)
    out.unknowns.emplace_back(k == p_throttle && pr.ideal
                                  ? "ideal_thrust_per_weight"
                                  : param_names[static_cast<std::size_t>(k)],
                              p[static_cast<std::size_t>(k)]);
  for (int row = 0; row < dynamics_rows; ++row)
    out.residuals.emplace_back(residual_names[static_cast<std::size_t>(row)], all(row));
  if (pr.cl_target) out.residuals.emplace_back(residual_names[6], all(6));

  check_limits(pr, target, out);
  return out;
}

Environment TrimStart::environment(Environment env) const {
  env.controls = controls();
  // The ideal thrust along the trim's flight path (the wind x axis), fixed in the body.
  if (flight.ideal_thrust != 0.0) {
    const double V = flight.state.v_b.norm();
    env.ideal_thrust_b = flight.ideal_thrust * flight.state.v_b / V;
  }
  return env;
}

TrimStart trim_start(const Airframe& af, const std::optional<TrimTarget>& target, double altitude_m,
                     const Environment& env, bool level) {
  if (!target && level) return {level_trim(af, altitude_m, env), std::nullopt};
  return trim_start(af, target, altitude_m, env);
}

TrimStart trim_start(const Airframe& af, const std::optional<TrimTarget>& target, double altitude_m,
                     const Environment& env) {
  if (!target) return {trim(af, altitude_m, env), std::nullopt};
  SteadyTrim s = trim(af, *target, env);
  TrimResult flight = s.flight;
  return {std::move(flight), std::move(s)};
}

}  // namespace airplane
