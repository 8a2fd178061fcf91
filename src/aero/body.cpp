#include "airplane/aero/body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace airplane {

ApparentMassFactors ellipsoid_apparent_mass(double fineness) {
  // Lamb, Hydrodynamics, sec. 373: a prolate spheroid of semi-axes a > b, e = sqrt(1 - b^2/a^2).
  if (!(fineness > 1.0 + 1e-9)) return {};
  const double e = std::sqrt(1.0 - 1.0 / (fineness * fineness));
  const double e2 = e * e, e3 = e2 * e;
  const double L = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e2) / e3 * (0.5 * L - e);
  const double beta0 = 1.0 / e2 - (1.0 - e2) / (2.0 * e3) * L;
  return {alpha0 / (2.0 - alpha0), beta0 / (2.0 - beta0)};
}

double crossflow_eta(double fineness) {
  // Allen & Perkins (NACA TR 1048) fig. 7, eta against l/d, as read from the figure.
  static constexpr std::array<std::array<double, 2>, 8> eta = {{{1.0, 0.55},
                                                                {4.0, 0.60},
                                                                {8.0, 0.66},
                                                                {12.0, 0.69},
                                                                {16.0, 0.72},
                                                                {20.0, 0.74},
                                                                {28.0, 0.78},
                                                                {36.0, 0.82}}};
  if (fineness <= eta.front()[0]) return eta.front()[1];
  for (std::size_t i = 1; i < eta.size(); ++i)
    if (fineness <= eta[i][0]) {
      const double t = (fineness - eta[i - 1][0]) / (eta[i][0] - eta[i - 1][0]);
      return (1.0 - t) * eta[i - 1][1] + t * eta[i][1];
    }
  return eta.back()[1];
}

double fuselage_form_factor(double fineness) {
  // Raymer eq. 12.31.
  return 1.0 + 60.0 / (fineness * fineness * fineness) + fineness / 400.0;
}

double turbulent_skin_friction(double reynolds) {
  // Raymer eq. 12.27 (Prandtl-Schlichting) without its compressibility factor.
  const double lg = std::log10(std::max(reynolds, 1e3));
  return 0.455 / std::pow(lg, 2.58);
}

double body_skin_friction(const Body& body) {
  return turbulent_skin_friction(1.225 * body_reference_speed * body.length / sea_level_viscosity);
}

namespace {

constexpr double pi = std::numbers::pi;

// The crossflow apparent-mass "momentum per unit density" of a station, S v_c, with S the
// 2-D apparent-mass area of its elliptic section for each direction of the crossflow:
// pi b^2 for motion along y, pi a^2 along z (a along y, b along z; Lamb sec. 72).
Vec3 crossflow_momentum(const Body& body, std::size_t i, const Vec3& v) {
  const double a = body.half_width[i], b = body.half_height[i];
  return {0.0, pi * b * b * v.y(), pi * a * a * v.z()};
}

// Slender-body potential loads (Munk 1924; Katz & Plotkin sec. 8.2): per unit length along s
// (aft from the nose) f = -rho k u d/ds [S v_c], by segments between stations, each at its
// midpoint. The sum telescopes: a closed body (S = 0 at both ends) has no net force in a
// uniform crossflow, only the Munk moment rho k u w Vol.
Wrench potential_loads(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho) {
  Wrench w;
  const std::size_t n = body.r_cg_b.size();
  Vec3 v0 = v_b + omega_b.cross(body.r_cg_b[0]);
  Vec3 p0 = crossflow_momentum(body, 0, v0);
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 v1 = v_b + omega_b.cross(body.r_cg_b[i]);
    const Vec3 p1 = crossflow_momentum(body, i, v1);
    const double u = 0.5 * (v0.x() + v1.x());
    const Vec3 F = -rho * body.munk_factor * u * (p1 - p0);
    const Vec3 r = 0.5 * (body.r_cg_b[i - 1] + body.r_cg_b[i]);
    w.F_b += F;
    w.M_b += r.cross(F);
    v0 = v1;
    p0 = p1;
  }
  return w;
}

// Viscous crossflow (Allen & Perkins 1951): per unit length f = -eta c_dc (rho/2) |v_c| v_c d_c,
// d_c = 2 sqrt(a^2 n_z^2 + b^2 n_y^2) the section's width across the crossflow n = v_c / |v_c|,
// so |v_c| d_c = 2 sqrt(a^2 v_z^2 + b^2 v_y^2); each segment at its midpoint.
Wrench crossflow_loads(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho) {
  Wrench w;
  for (std::size_t i = 1; i < body.r_cg_b.size(); ++i) {
    const Vec3 r = 0.5 * (body.r_cg_b[i - 1] + body.r_cg_b[i]);
    const double ds = body.r_cg_b[i - 1].x() - body.r_cg_b[i].x();
    const double a = 0.5 * (body.half_width[i - 1] + body.half_width[i]);
    const double b = 0.5 * (body.half_height[i - 1] + body.half_height[i]);
    const Vec3 v = v_b + omega_b.cross(r);
    const Vec3 v_c(0.0, v.y(), v.z());
    const double width_speed = 2.0 * std::sqrt(a * a * v.z() * v.z() + b * b * v.y() * v.y());
    const Vec3 F = -body.eta * crossflow_cd * 0.5 * rho * width_speed * ds * v_c;
    w.F_b += F;
    w.M_b += r.cross(F);
  }
  return w;
}

// Skin friction and form drag (Raymer eqs. 12.27, 12.31): D = (rho/2) |v| v S_wet C_f FF
// against the local velocity at the volume's centroid, C_f the body's (at its one Reynolds
// number).
Wrench friction_loads(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho) {
  const Vec3 v = v_b + omega_b.cross(body.centroid_cg_b);
  const double speed = v.norm();
  const Vec3 F =
      -0.5 * rho * speed * body.wetted_area * body_skin_friction(body) * body.form_factor * v;
  return {F, body.centroid_cg_b.cross(F)};
}

// DATCOM 5.1.2.1: the rolling moment of the wing-body interference, L = q S b Delta C_l_beta
// sin(beta) = (rho/2) S b Delta C_l_beta |v| v_y, about body x; none where the lattice feels
// the body (its coupling takes the term's place).
Wrench wing_body_loads(const Body& body, const Vec3& v_b, double rho) {
  if (body.wing_body_clb == 0.0 || body.in_lattice) return {};
  const double L =
      0.5 * rho * body.wing_area * body.wing_span * body.wing_body_clb * v_b.norm() * v_b.y();
  return {Vec3::Zero(), Vec3(L, 0.0, 0.0)};
}

}  // namespace

BodyLoads body_loads(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho) {
  return {potential_loads(body, v_b, omega_b, rho), crossflow_loads(body, v_b, omega_b, rho),
          friction_loads(body, v_b, omega_b, rho), wing_body_loads(body, v_b, rho)};
}

Wrench body_wrench(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho) {
  const BodyLoads l = body_loads(body, v_b, omega_b, rho);
  Wrench w;
  for (const Wrench* p : {&l.potential, &l.crossflow, &l.friction, &l.wing_body}) {
    w.F_b += p->F_b;
    w.M_b += p->M_b;
  }
  return w;
}

Wrench with_bodies(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b, double rho,
                   const Controls& controls) {
  Wrench w = airframe.body_free_aero(airframe, v_b, omega_b, rho, controls);
  for (const Body& body : airframe.bodies) {
    const Wrench b = body_wrench(body, v_b, omega_b, rho);
    w.F_b += b.F_b;
    w.M_b += b.M_b;
  }
  return w;
}

namespace {

[[noreturn]] void body_fault(const BodySpec& s, const std::string& what) {
  throw InputError(s.where, fmt::format("body '{}': {}", s.name, what));
}

// The spec's tables checked: stations from 0 to the length, increasing; widths and heights
// finite and >= 0; every table as long as the stations.
void check_body(const BodySpec& s) {
  const std::size_t n = s.stations.size();
  if (!(s.length > 0.0 && std::isfinite(s.length)))
    body_fault(s, fmt::format("length: expected a finite number > 0 m, found {}", s.length));
  if (n < 2) body_fault(s, fmt::format("stations: expected at least 2, found {}", n));
  if (s.width.size() != n || s.height.size() != n ||
      (!s.center_z.empty() && s.center_z.size() != n))
    body_fault(s, fmt::format("expected width, height (and center_z) tables of {} values, as the "
                              "stations, found {}, {} (and {})",
                              n, s.width.size(), s.height.size(), s.center_z.size()));
  const double tol = 1e-9 * s.length;
  if (std::abs(s.stations.front()) > tol || std::abs(s.stations.back() - s.length) > tol)
    body_fault(s, fmt::format("stations: expected them from 0 (the nose) to the length {:g} m, "
                              "found {:g} ... {:g} m",
                              s.length, s.stations.front(), s.stations.back()));
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && !(s.stations[i] > s.stations[i - 1]))
      body_fault(s, fmt::format("stations: expected increasing values, found {:g} after {:g} m",
                                s.stations[i], s.stations[i - 1]));
    if (!(s.width[i] >= 0.0 && s.height[i] >= 0.0 && std::isfinite(s.width[i]) &&
          std::isfinite(s.height[i])))
      body_fault(s, fmt::format("station {}: expected a width and height >= 0 m, found {:g}, {:g}",
                                i + 1, s.width[i], s.height[i]));
    if (!s.center_z.empty() && !std::isfinite(s.center_z[i]))
      body_fault(s, fmt::format("station {}: center_z: expected a finite number", i + 1));
  }
}

// The volume, wetted area and centroid of the segments (a, b linear along each: the volume
// pi int a b ds exactly; the wetted area with Ramanujan's ellipse perimeter at mid-segment
// times the slant length).
void add_geometry(Body& b) {
  double volume = 0.0, wetted = 0.0;
  Vec3 moment = Vec3::Zero();
  for (std::size_t i = 1; i < b.r_cg_b.size(); ++i) {
    const double a0 = b.half_width[i - 1], a1 = b.half_width[i];
    const double b0 = b.half_height[i - 1], b1 = b.half_height[i];
    const double ds = b.r_cg_b[i - 1].x() - b.r_cg_b[i].x();
    const double v = pi * ds * (a0 * b0 + 0.5 * (a0 * b1 + a1 * b0) + a1 * b1) / 3.0;
    const double am = 0.5 * (a0 + a1), bm = 0.5 * (b0 + b1);
    const double perimeter = pi * (3.0 * (am + bm) - std::sqrt((3.0 * am + bm) * (am + 3.0 * bm)));
    const double dr = 0.5 * ((a1 + b1) - (a0 + b0));
    wetted += perimeter * std::hypot(ds, dr);
    volume += v;
    moment += v * 0.5 * (b.r_cg_b[i - 1] + b.r_cg_b[i]);
  }
  b.volume = volume;
  b.wetted_area = wetted;
  b.centroid_cg_b = volume > 0.0 ? Vec3(moment / volume) : b.r_cg_b.front();
}

// The body's section centre height and equivalent diameter at body x (relative to the CG),
// linear between stations; nullopt outside the body.
std::optional<std::pair<double, double>> section_at(const Body& b, double x) {
  for (std::size_t i = 1; i < b.r_cg_b.size(); ++i) {
    const double x0 = b.r_cg_b[i - 1].x(), x1 = b.r_cg_b[i].x();
    if (x > x0 || x < x1) continue;
    const double t = (x0 - x) / (x0 - x1);
    const double z = (1.0 - t) * b.r_cg_b[i - 1].z() + t * b.r_cg_b[i].z();
    const double a = (1.0 - t) * b.half_width[i - 1] + t * b.half_width[i];
    const double h = (1.0 - t) * b.half_height[i - 1] + t * b.half_height[i];
    return std::pair{z, 2.0 * std::sqrt(a * h)};
  }
  return std::nullopt;
}

// DATCOM 5.1.2.1's wing-body term, for a body on the plane of symmetry that carries the
// wing's root (the first role-wing surface's root quarter-chord point within its length):
//   Delta C_l_beta = 1.2 sqrt(A) (z_w / b) (2 D / b) per rad,
// z_w > 0 for a wing root below the body's axis (a low wing: destabilising).
void add_wing_body(const AirframeSpec& spec, const Airframe& af, Body& b) {
  if (std::abs(b.r_cg_b.front().y()) > 1e-6 * b.length) return;
  const auto wing = std::find_if(spec.surfaces.begin(), spec.surfaces.end(),
                                 [](const SurfaceSpec& s) { return s.role == SurfaceRole::wing; });
  if (wing == spec.surfaces.end()) return;
  Vec3 root = wing->root;
  if (wing->sectioned())
    root =
        wing->sections.front().leading_edge - 0.25 * wing->sections.front().chord * Vec3::UnitX();
  const Vec3 r = root - af.cg_datum;
  const auto section = section_at(b, r.x());
  if (!section) return;
  b.wing_area = af.reference_area;
  b.wing_span = af.reference_span;
  b.wing_z = r.z() - section->first;
  b.wing_diameter = section->second;
  b.wing_aspect = b.wing_span * b.wing_span / b.wing_area;
  b.wing_body_clb = 1.2 * std::sqrt(b.wing_aspect) * (b.wing_z / b.wing_span) *
                    (2.0 * b.wing_diameter / b.wing_span);
}

Body compiled_body(const AirframeSpec& spec, const Airframe& af, const BodySpec& s) {
  check_body(s);
  Body b;
  b.name = s.name;
  b.length = s.length;
  double largest = 0.0;
  for (std::size_t i = 0; i < s.stations.size(); ++i) {
    const double dz = s.center_z.empty() ? 0.0 : s.center_z[i];
    b.r_cg_b.push_back(s.nose + Vec3(-s.stations[i], 0.0, dz) - af.cg_datum);
    b.half_width.push_back(0.5 * s.width[i]);
    b.half_height.push_back(0.5 * s.height[i]);
    largest = std::max(largest, std::sqrt(s.width[i] * s.height[i]));
  }
  add_geometry(b);
  if (!(b.volume > 0.0)) body_fault(s, "expected a body of some volume, found every section empty");
  b.fineness = std::max(1.0, s.length / largest);
  const ApparentMassFactors k = ellipsoid_apparent_mass(b.fineness);
  b.munk_factor = k.k2 - k.k1;
  b.eta = crossflow_eta(b.fineness);
  b.form_factor = fuselage_form_factor(b.fineness);
  add_wing_body(spec, af, b);
  return b;
}

}  // namespace

void compile_bodies(const AirframeSpec& spec, Airframe& af) {
  for (const BodySpec& s : spec.bodies) af.bodies.push_back(compiled_body(spec, af, s));
}

void add_bodies(Airframe& af) {
  af.body_free_aero = af.aero;
  if (!af.bodies.empty()) af.aero = &with_bodies;
}

}  // namespace airplane
