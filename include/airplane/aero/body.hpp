#pragma once
/// @file aero/body.hpp
/// The aerodynamics of slender bodies (fuselages, nacelles; BodySpec), added to either stage
/// of the surfaces, strip theory or the vortex lattice, in the aerodynamics' front door
/// (docs/equations.md, "Bodies"):
///  - slender-body potential loads (Munk 1924; Katz & Plotkin 2001, sec. 8.2; Etkin & Reid
///    1996, sec. 3.5): per unit length f = -rho (k2 - k1) u d/ds [S v_c], the crossflow v_c of
///    each station's local velocity v + omega x r, S the section's apparent-mass area, with
///    Lamb's apparent-mass factor k2 - k1 of the ellipsoid of the body's fineness ratio;
///  - viscous crossflow (Allen & Perkins, NACA TR 1048, 1951; Jorgensen, NASA TR R-474,
///    1977): f = -eta c_dc (rho / 2) |v_c| v_c d_c on each station's projected width d_c;
///  - skin friction and form drag (Raymer, "Aircraft Design", 1992, eqs. 12.27 and 12.31):
///    D = q S_wet C_f FF along the flow at the body's centroid, C_f at one Reynolds number;
///  - the wing-body interference: in the vortex lattice, the body's line of sources
///    (thickness) and doublets (cross-flow) in the lattice's boundary conditions and in the
///    velocity of its Kutta-Joukowski forces (body_onset(); docs/equations.md, "Bodies in the
///    lattice"); with strip theory, in roll due to sideslip only, USAF DATCOM sec. 5.1.2.1:
///    Delta C_l_beta = 1.2 sqrt(A) (z_w / b) (2 D / b) per rad, z_w the wing root's height
///    below the body's axis, D the body's equivalent diameter at the wing root.

#include <Eigen/Core>
#include <vector>

#include "airplane/aero/airframe.hpp"
#include "airplane/core/math.hpp"
#include "airplane/core/wrench.hpp"
#include "airplane/model/spec.hpp"

namespace airplane {

/// The apparent-mass factors (k1 axial, k2 transverse) of a prolate ellipsoid of revolution of
/// fineness ratio `fineness` = length / diameter >= 1 (Lamb, "Hydrodynamics", 6th ed., sec.
/// 373): with e = sqrt(1 - 1/f^2) and L = ln((1 + e) / (1 - e)),
///   alpha0 = 2 (1 - e^2) / e^3 (L / 2 - e),   beta0 = 1 / e^2 - (1 - e^2) / (2 e^3) L,
///   k1 = alpha0 / (2 - alpha0),                k2 = beta0 / (2 - beta0);
/// a sphere (f = 1) has k1 = k2 = 1/2.
struct ApparentMassFactors {
  double k1 = 0.5, k2 = 0.5;
};
ApparentMassFactors ellipsoid_apparent_mass(double fineness);

/// Allen & Perkins' crossflow drag proportionality factor eta of a body of fineness ratio
/// `fineness` (NACA TR 1048, 1951, fig. 7; read from the figure as Jorgensen, NASA TR R-474,
/// table 1, tabulates it), linear between its points and held beyond them.
double crossflow_eta(double fineness);

/// Raymer's form factor of a fuselage, FF = 1 + 60 / f^3 + f / 400 (eq. 12.31).
double fuselage_form_factor(double fineness);

/// The turbulent flat-plate skin-friction coefficient C_f = 0.455 / (log10 Re)^2.58 (Prandtl-
/// Schlichting; Raymer eq. 12.27 at low Mach) of Reynolds number `reynolds` (> 1e3; below it,
/// the value at 1e3).
double turbulent_skin_friction(double reynolds);

/// The crossflow drag coefficient of a circular cylinder at subcritical crossflow Reynolds
/// numbers (Allen & Perkins 1951; Jorgensen 1977).
inline constexpr double crossflow_cd = 1.2;

/// The skin friction is taken at one Reynolds number, as the section tables are (their data do
/// not vary with the flight's Re): that of this speed (m/s) at sea level (ISA: rho 1.225
/// kg/m^3, mu 1.7894e-5 Pa s) over the body's length. So the body's loads, like the surfaces',
/// are quadratic in the airspeed, which the glide's trim relies on.
inline constexpr double body_reference_speed = 50.0;
inline constexpr double sea_level_viscosity = 1.7894e-5;

/// The body's C_f: turbulent_skin_friction() at that Reynolds number.
double body_skin_friction(const Body& body);

/// The aerodynamics' wrench of the surfaces (Airframe::body_free_aero) plus every body's
/// (body_wrench); same arguments as AeroFunction.
Wrench with_bodies(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b, double rho,
                   const Controls& controls);

/// The wrench of one body about the CG, body axes (N, N m): the sum of its potential,
/// crossflow, friction and wing-body loads.
/// @param v_b      CG velocity relative to the air, body axes, m/s
/// @param omega_b  body angular velocity, body axes, rad/s
/// @param rho      air density, kg/m^3
Wrench body_wrench(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho);

/// The parts of body_wrench, for tests and reports.
struct BodyLoads {
  Wrench potential, crossflow, friction, wing_body;
};
BodyLoads body_loads(const Body& body, const Vec3& v_b, const Vec3& omega_b, double rho);

/// The velocity (m/s) that the slender-body singularities of `body` induce at the point r_b
/// (m, body axes relative to the CG), per unit x = (v_b, omega_b) (3 x 6): a line of sources
/// sigma = (V . e) dS/ds and of doublets p = 2 pi C W (the far-field doublet of each section
/// moving through the local cross-flow W) along the body's axis, segment by segment between
/// stations, with V = -(v_b + omega_b x r) the air's velocity at the segment's midpoint
/// (Munk 1924; Katz & Plotkin 2001, sec. 8.2 and eqs. 3.12, 3.36). Inside the body (within
/// a section's ellipse) the air moves with the body: the point's own cross-flow cancelled,
/// -(I - e e^T) times the air's velocity there (docs/equations.md, "Bodies in the lattice").
Eigen::Matrix<double, 3, 6> body_onset(const Body& body, const Vec3& r_b);

/// The sum of body_onset() over `bodies`.
Eigen::Matrix<double, 3, 6> bodies_onset(const std::vector<Body>& bodies, const Vec3& r_b);

/// Compiles the bodies of `spec` into `af.bodies` (af's CG, wing and reference quantities
/// already set), before the lattice that feels them is built. Throws InputError at the body
/// for stations that do not increase from 0 to its length, tables of different lengths, a
/// negative width or height, or a body of no volume.
void compile_bodies(const AirframeSpec& spec, Airframe& af);

/// Makes `af.aero` add the loads of af.bodies (the surfaces' stage kept as
/// af.body_free_aero); without bodies, af.aero stays as it is.
void add_bodies(Airframe& af);

}  // namespace airplane
