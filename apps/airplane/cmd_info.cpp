// airplane info: mass properties and geometry of a model.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cli.hpp"

namespace airplane::cli {
namespace {

namespace u = units;

// Area and area-weighted arm (CG x minus c.p. x, m) of all surfaces of a role.
struct RoleSummary {
  double area = 0.0;
  double arm = 0.0;
  bool present = false;
};

RoleSummary summary_of(const Airframe& af, SurfaceRole role) {
  RoleSummary r;
  for (const SurfaceInfo& s : af.surfaces) {
    if (s.role != role) continue;
    r.present = true;
    r.arm += -s.cp_cg_b.x() * s.area;
    r.area += s.area;
  }
  if (r.area > 0.0) r.arm /= r.area;
  return r;
}

const SurfaceInfo* first_of(const Airframe& af, SurfaceRole role) {
  for (const SurfaceInfo& s : af.surfaces)
    if (s.role == role) return &s;
  return nullptr;
}

// Whether every fin surface is an opposed pair (two superposed panels facing opposite ways).
bool fin_is_opposed_pair(const Airframe& af) {
  bool any = false;
  for (const SurfaceInfo& s : af.surfaces) {
    if (s.role != SurfaceRole::fin) continue;
    if (!s.opposed_pair) return false;
    any = true;
  }
  return any;
}

// The air's apparent mass beside the rigid body's (aero/apparent_mass.hpp), or that it is off.
void print_apparent_mass(const Airframe& af) {
  if (!af.apparent_mass) {
    fmt::print("  apparent mass     off (--apparent-mass on adds the air's; docs/equations.md)\n");
    return;
  }
  const double rho = apparent_mass_display_density(af);
  const ApparentMassBlocks am = apparent_mass_blocks(af, rho);
  // Entries below 1e-12 of their block's largest are rounding (a symmetric model's zeros).
  const auto rows = [](const Mat3& m) {
    const double tiny = 1e-12 * m.cwiseAbs().maxCoeff();
    for (int i = 0; i < 3; ++i) {
      fmt::print("                    [");
      for (int j = 0; j < 3; ++j)
        fmt::print("{}{:10.4g}", j ? " " : "", std::abs(m(i, j)) > tiny ? m(i, j) : 0.0);
      fmt::print("]\n");
    }
  };
  const Mat3 I = am.inertia / u::slug_ft2;
  fmt::print("  apparent mass     of the air, at {:.5g} kg/m^3 ({}), body axes about the CG\n", rho,
             af.density ? "the model's density" : "5000 ft");
  fmt::print("    mass, kg        normal to the wing {:.3g} % of the body's {:.2f} kg\n",
             100.0 * am.mass(2, 2) / af.mass, af.mass);
  rows(am.mass);
  fmt::print(
      "    inertia         slug ft^2: Ixx {:.3g} %, Iyy {:.3g} %, Izz {:.3g} % of the body's\n",
      100.0 * am.inertia(0, 0) / af.inertia_b(0, 0), 100.0 * am.inertia(1, 1) / af.inertia_b(1, 1),
      100.0 * am.inertia(2, 2) / af.inertia_b(2, 2));
  rows(I);
  const Mat3 C = am.coupling / (u::slug * u::ft);
  fmt::print("    coupling        slug ft: force per angular acceleration (rows x y z)\n");
  rows(C);
}

int run(const ModelOptions& o) {
  const LoadedModel m = load(o);
  const Airframe& af = m.airframe;
  const RoleSummary wing = summary_of(af, SurfaceRole::wing);
  const RoleSummary htail = summary_of(af, SurfaceRole::htail);
  const RoleSummary fin = summary_of(af, SurfaceRole::fin);
  const SurfaceInfo* wing_surface = first_of(af, SurfaceRole::wing);
  const double dihedral_deg = wing_surface ? wing_surface->dihedral / u::deg : 0.0;
  const Mat3 I = af.inertia_b / u::slug_ft2;
  const Vec3 cg = af.cg_datum / u::ft;
  const double weight_lb = af.mass / u::lb;
  if (o.json) {
    Json j = info_json(af);
    j.update(aerodynamics_json(af));
    print_json(j);
    return 0;
  }
  fmt::print("{} ({})\n", af.name, af.source);
  if (!m.spec.description.empty()) fmt::print("  {}\n", m.spec.description);
  fmt::print("  weight            {:.1f} lb ({:.2f} kg), {} point masses, {} panels\n", weight_lb,
             af.mass, af.masses.size(), af.panels.size());
  fmt::print("  aerodynamics      {}\n", aerodynamics_text(af));
  if (!af.no_mass.empty())
    fmt::print("  no masses         {}; the weight above is a nominal stand-in\n", af.no_mass);
  if (af.gravity != u::g0 || af.density)
    fmt::print("  environment       g {:.5g} m/s^2, {}\n", af.gravity,
               af.density ? fmt::format("air of {:.5g} kg/m^3 at every altitude", *af.density)
                          : std::string("the standard atmosphere"));
  fmt::print("  CG (datum axes)   x {:.3f}, y {:.3f}, z {:.3f} ft\n", cg.x(), cg.y(), cg.z());
  fmt::print("  inertia about CG  slug ft^2, body axes\n");
  for (int i = 0; i < 3; ++i)
    fmt::print("                    [{:10.2f} {:10.2f} {:10.2f}]\n", I(i, 0), I(i, 1), I(i, 2));
  print_apparent_mass(af);
  // Items with an inertia of their own about their own CG (already in the tensor above, by
  // the parallel-axis theorem): Ixx Iyy Izz and the products Ixy Ixz Iyz = int x y dm, ...
  bool header = false;
  for (std::size_t k = 0; k < af.masses.size(); ++k) {
    if (af.masses[k].inertia.isZero(0.0)) continue;
    if (!header)
      fmt::print("  own inertia       slug ft^2 about the item's CG: Ixx Iyy Izz, Ixy Ixz Iyz\n");
    header = true;
    const InertiaComponents c = inertia_components(af.masses[k].inertia / u::slug_ft2);
    fmt::print("    {:<15} {:.4g} {:.4g} {:.4g}, {:.4g} {:.4g} {:.4g}\n",
               k < af.mass_names.size() ? af.mass_names[k] : std::string("?"), c[0], c[1], c[2],
               c[3], c[4], c[5]);
  }
  if (wing.present)
    fmt::print("  wing              S {:.1f} ft^2, b {:.2f} ft, dihedral {:.2f} deg\n",
               wing.area / u::ft2, af.reference_span / u::ft, dihedral_deg);
  fmt::print(
      "  reference         S_ref {:.6g} ft^2, c_ref {:.6g} ft, b_ref {:.6g} ft{} (the wing's mean "
      "aerodynamic chord {:.6g} ft)\n",
      af.reference_area / u::ft2, af.reference_chord / u::ft, af.reference_span / u::ft,
      m.spec.reference.area || m.spec.reference.chord || m.spec.reference.span
          ? " ([model] reference_*, as given)"
          : "",
      af.mean_aerodynamic_chord / u::ft);
  if (htail.present)
    fmt::print("  horizontal tail   S_t {:.1f} ft^2, arm {:.2f} ft\n", htail.area / u::ft2,
               htail.arm / u::ft);
  // The note's fin is an opposed pair whose area is that of one of its two panels.
  if (fin.present)
    fmt::print("  fin               S_v {:.1f} ft^2{}, arm {:.2f} ft\n", fin.area / u::ft2,
               fin_is_opposed_pair(af) ? " per panel of the opposed pair" : "", fin.arm / u::ft);
  // Surfaces made of sections: their span along the quarter-chord line and segment count.
  for (const SurfaceInfo& s : af.surfaces)
    if (s.sectioned)
      fmt::print(
          "  {:<17} of sections: S {:.2f} ft^2, span {:.2f} ft, {} panels, root incidence "
          "{:.2f} deg, inboard dihedral {:.2f} deg\n",
          s.name, s.area / u::ft2, s.span / u::ft, s.panel_count, s.incidence / u::deg,
          s.dihedral / u::deg);
  // Control surfaces: where each acts, and its thin-airfoil flap effectiveness tau.
  for (std::size_t c = 0; c < af.controls.size(); ++c) {
    int panels = 0;
    double xc_lo = 1e300, xc_hi = -1e300, gain_lo = 1e300, gain_hi = -1e300, mirror = 1.0;
    std::string surface;
    for (const ControlPanel& p : af.control_panels) {
      if (p.control != static_cast<int>(c)) continue;
      ++panels;
      xc_lo = std::min(xc_lo, p.hinge_xc), xc_hi = std::max(xc_hi, p.hinge_xc);
      gain_lo = std::min(gain_lo, p.gain), gain_hi = std::max(gain_hi, p.gain);
      if (p.sign != 1.0) mirror = p.sign;
      const std::string& name =
          af.surfaces[static_cast<std::size_t>(
                          af.panels[static_cast<std::size_t>(p.index)].surface)]
              .name;
      if (surface.find(name) == std::string::npos) surface += (surface.empty() ? "" : ", ") + name;
    }
    const auto range = [](double lo, double hi) {
      return lo == hi ? fmt::format("{:.3g}", lo) : fmt::format("{:.3g}...{:.3g}", lo, hi);
    };
    const double tau_a = flap_effectiveness(xc_lo), tau_b = flap_effectiveness(xc_hi);
    const ControlLimits limits =
        c < af.control_limits.size() ? af.control_limits[c] : ControlLimits{};
    const auto end = [](const std::optional<double>& v) {
      return v ? fmt::format("{:g}", *v / u::deg) : std::string("unlimited");
    };
    fmt::print(
        "  {:<17} {} on {} ({} panels), hinge x/c {}, gain {}, mirror sign {:+g}, tau {}, "
        "travel {}\n",
        c == 0 ? "controls" : "", af.controls[c], surface, panels, range(xc_lo, xc_hi),
        range(gain_lo, gain_hi), mirror, range(std::min(tau_a, tau_b), std::max(tau_a, tau_b)),
        limits.min || limits.max ? fmt::format("{} ... {} deg", end(limits.min), end(limits.max))
                                 : std::string("not limited"));
  }
  // Thrust items: where each pushes, along what, and its thrust law (propulsion.hpp).
  for (std::size_t k = 0; k < af.thrusts.size(); ++k) {
    const Thrust& t = af.thrusts[k];
    const Vec3 p = (t.r_cg_b + af.cg_datum) / u::ft;
    fmt::print(
        "  {:<17} {} at x {:.3f}, y {:.3f}, z {:.3f} ft along [{:.4f}, {:.4f}, {:.4f}]: T0 {:.1f} "
        "lbf, zero at {:.1f} kt (throttle x T0 (1 - V/V0) rho/rho0)\n",
        k == 0 ? "thrust" : "", t.name, p.x(), p.y(), p.z(), t.e_b.x(), t.e_b.y(), t.e_b.z(),
        t.static_thrust / u::lbf, t.zero_thrust_speed / u::kt);
  }
  // The bodies (aero/body.hpp): slender-body loads, crossflow and friction drag.
  for (std::size_t k = 0; k < af.bodies.size(); ++k) {
    const Body& b = af.bodies[k];
    const Vec3 p = (b.r_cg_b.front() + af.cg_datum) / u::ft;
    fmt::print(
        "  {:<17} {}: nose at x {:.3f}, y {:.3f}, z {:.3f} ft, {:.2f} ft long, fineness {:.2f}, "
        "wetted area {:.1f} ft^2\n",
        k == 0 ? "body" : "", b.name, p.x(), p.y(), p.z(), b.length / u::ft, b.fineness,
        b.wetted_area / u::ft2);
  }
  // Parasite drag: the profile drag area at the CG and the drag items (aero/profile_drag.hpp).
  if (af.profile_drag_area > 0.0)
    fmt::print("  {:<17} {:.3f} ft^2 along the flight path at the CG (D = q f)\n", "profile drag",
               af.profile_drag_area / u::ft2);
  for (std::size_t k = 0; k < af.drags.size(); ++k) {
    const DragItem& d = af.drags[k];
    const Vec3 p = (d.r_cg_b + af.cg_datum) / u::ft;
    fmt::print(
        "  {:<17} {} at x {:.3f}, y {:.3f}, z {:.3f} ft: drag area {:.3f} ft^2 (D = q f, "
        "along the local airflow)\n",
        k == 0 ? "drag" : "", d.name, p.x(), p.y(), p.z(), d.area / u::ft2);
  }
  return 0;
}

}  // namespace

void add_info(CLI::App& app, Registry& r) {
  auto o = std::make_shared<ModelOptions>();
  CLI::App* cmd = app.add_subcommand("info", "mass properties and geometry of a model");
  add_model_options(cmd, *o);
  r.add(cmd, [o] { return run(*o); });
}

}  // namespace airplane::cli
