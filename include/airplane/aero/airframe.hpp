#pragma once
/// @file aero/airframe.hpp
/// The compiled, immutable Airframe that the algorithms use, made by compile() from an
/// AirframeSpec (spec.hpp): panels expanded from the surface generators, mass properties
/// aggregated, every position relative to the centre of gravity.
///
/// Axes: body axes x forward, y right, z down. Spec positions are given in the same axes about
/// the model's own datum; compile() moves the origin to the CG.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "airplane/aero/apparent_mass.hpp"
#include "airplane/aero/controls.hpp"
#include "airplane/aero/vortex_lattice.hpp"
#include "airplane/core/error.hpp"
#include "airplane/core/math.hpp"
#include "airplane/core/simd.hpp"
#include "airplane/core/units.hpp"
#include "airplane/core/wrench.hpp"
#include "airplane/model/airfoil.hpp"
#include "airplane/model/mass.hpp"
#include "airplane/model/spec.hpp"

namespace airplane {

/// One compiled flat aerodynamic panel, everything relative to the CG in body axes.
struct Panel {
  Vec3 r_cg_b;          ///< c.p. relative to the CG, m
  Vec3 e_chord_b;       ///< unit, along the chord towards the leading edge
  Vec3 e_normal_b;      ///< unit, normal to the chord: lift direction at zero angle of attack
  Vec3 e_span_b;        ///< e_chord x e_normal: the axis about which cm > 0 turns the nose up
  double area;          ///< m^2
  double chord;         ///< m (mean chord of the strip)
  int airfoil;          ///< index into Airframe::airfoils
  int surface;          ///< index into Airframe::surfaces
  double span_station;  ///< m, distance of the c.p. from its surface's root along the span
};

/// One surface of the compiled airframe (a generator, or one explicit panel).
struct SurfaceInfo {
  std::string name;
  SurfaceRole role;
  double area;       ///< m^2: as specified (both sides if mirrored, one copy if paired)
  double span;       ///< m: as specified
  double dihedral;   ///< rad
  double incidence;  ///< rad
  bool mirror;
  bool opposed_pair;
  Planform planform;
  int first_panel;
  int panel_count;
  Vec3 cp_cg_b;  ///< area-weighted mean c.p. relative to the CG, m
  /// Made from sections (spec.hpp): `planform` is then unused, `incidence` is the root
  /// section's and `dihedral` the inboard segment's.
  bool sectioned = false;
};

/// One compiled thrust item (ThrustSpec), relative to the CG in body axes; propulsion.hpp
/// computes its force.
struct Thrust {
  std::string name;
  Vec3 r_cg_b;               ///< m, the point the thrust acts at, relative to the CG
  Vec3 e_b;                  ///< unit, the thrust line's direction
  double static_thrust;      ///< N, T0 (full throttle, at rest, sea-level density)
  double zero_thrust_speed;  ///< m/s, V0 (> 0)
};

/// One compiled parasite drag item (DragSpec), relative to the CG in body axes;
/// aero/profile_drag.hpp computes its force.
struct DragItem {
  std::string name;
  Vec3 r_cg_b;  ///< m, the point the drag acts at, relative to the CG
  double area;  ///< m^2, the drag area f = D/q
};

/// One compiled body (BodySpec), its stations nose first, relative to the CG in body axes;
/// body.hpp computes its loads.
struct Body {
  std::string name;
  std::vector<Vec3> r_cg_b;  ///< m, each station's section centre, relative to the CG
  std::vector<double> half_width, half_height;  ///< m, the sections' semi-axes along y and z
  double length = 0.0;                          ///< m
  double fineness = 1.0;     ///< length / the largest equivalent diameter sqrt(width height)
  double munk_factor = 1.0;  ///< k2 - k1 of the ellipsoid of that fineness ratio
  double eta = 1.0;          ///< Allen & Perkins' crossflow factor at that fineness ratio
  double volume = 0.0;       ///< m^3
  double wetted_area = 0.0;  ///< m^2
  double form_factor = 1.0;  ///< Raymer's FF
  Vec3 centroid_cg_b = Vec3::Zero();  ///< m, the volume's centroid, relative to the CG
  /// DATCOM 5.1.2.1's wing-body Delta C_l_beta (per rad) on `wing_area` (m^2) and `wing_span`
  /// (m); 0 when the body carries no wing root (body.hpp).
  double wing_body_clb = 0.0, wing_area = 0.0, wing_span = 0.0;
  /// The terms of it: the wing root's height below the axis z_w (m), the equivalent diameter
  /// there D (m) and the wing's aspect ratio A.
  double wing_z = 0.0, wing_diameter = 0.0, wing_aspect = 0.0;
  /// The vortex lattice feels the body's sources and doublets (body_onset()): the DATCOM term
  /// above is then left out of its loads, the lattice's coupling taking its place.
  bool in_lattice = false;
};

/// The outline of a panel made from sections: its strip's trapezoid, m, body axes relative to
/// the CG, in the order leading edge at the strip's inner edge, leading edge at its outer edge,
/// trailing edge at the outer edge, trailing edge at the inner edge. For drawings only.
struct PanelOutline {
  int panel = 0;  ///< index into Airframe::panels
  std::array<Vec3, 4> corners_b;
};

struct Airframe;
struct PanelArrays;  // the panels as vector lanes: private to the aerodynamics (src/)

/// The aerodynamics of an airframe: its force and moment about the CG, body axes, for the CG
/// velocity relative to the air v_b (m/s, body axes), the body rates omega_b (rad/s), the
/// air density rho (kg/m^3) and the control deflections. compile() chooses one for the
/// airframe once (aero.hpp).
using AeroFunction = Wrench (*)(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b,
                                double rho, const Controls& controls);

/// The compiled airframe. Built once by compile(); the algorithms take it by const reference
/// and never change it, so one Airframe can serve many threads.
struct Airframe {
  std::string name;
  std::string source;  ///< model file it came from (may be empty)
  /// Why the airframe cannot fly (AirframeSpec::no_mass: its masses are a nominal stand-in);
  /// empty when it can. trim() and simulate() throw InputError with this reason.
  std::string no_mass;
  /// The gravity the model flies in unless the Environment says otherwise, m/s^2 (an AVL mass
  /// file's g; AirframeSpec::environment).
  double gravity = units::g0;
  /// The model's constant air density, kg/m^3, used instead of the standard atmosphere unless
  /// the Environment says otherwise (an AVL mass file's rho); none: the standard atmosphere.
  std::optional<double> density;
  double mass;                    ///< kg
  double inverse_mass;            ///< 1/kg
  Vec3 cg_datum;                  ///< CG in the spec's datum axes, m
  Mat3 inertia_b;                 ///< about the CG, body axes, kg m^2
  Mat3 inertia_inv_b;             ///< its inverse, 1/(kg m^2)
  std::vector<PointMass> masses;  ///< every point mass (panel masses included), r about CG
  std::vector<std::string> mass_names;
  std::vector<Panel> panels;
  std::vector<SurfaceInfo> surfaces;
  std::vector<AirfoilTable> airfoils;
  /// m^2, S_ref of every coefficient: the model's own (ReferenceSpec), else the wing area (sum
  /// of role-wing surfaces), else the panel area.
  double reference_area;
  /// m, b_ref of the rolling and yawing moments and of p b/2V, r b/2V: the model's own, else
  /// the wing span tip to tip (a wing surface that is not mirrored counts as the right half of
  /// one: twice its root-to-tip span), else sqrt(reference_area).
  double reference_span;
  /// m, c_ref of the pitching moment and of q c/2V: the model's own, else the wing's mean
  /// aerodynamic chord (mean_aerodynamic_chord), else reference_area / reference_span.
  double reference_chord;
  /// m, the wing's mean aerodynamic chord, int c^2 dy / int c dy over the role-wing surfaces
  /// (docs/equations.md, "Reference quantities"); reference_area / reference_span without a
  /// wing. A rectangular wing's is its chord, S / b.
  double mean_aerodynamic_chord;
  /// The aerodynamics stage, chosen by compile(); aero_wrench() calls it.
  AeroFunction aero = nullptr;
  /// The surfaces' own stage (strip theory or the lattice): `aero` itself, or what `aero`
  /// adds the profile drag and the drag items to (aero/profile_drag.hpp).
  AeroFunction surface_aero = nullptr;
  /// The stage without the bodies' loads: `aero` itself, or what `aero` adds them to
  /// (aero/body.hpp).
  AeroFunction body_free_aero = nullptr;
  /// The bodies, in the order of the spec (none: the surfaces alone).
  std::vector<Body> bodies;
  /// m^2: the profile drag area along the flight path at the CG (AirframeSpec's; 0: none).
  double profile_drag_area = 0.0;
  /// The parasite drag items ([[drag]]), in the order of the spec; aero adds them with the
  /// profile drag (aero/profile_drag.hpp).
  std::vector<DragItem> drags;
  /// The instruction set that aero and derivative() were chosen for.
  SimdVariant simd = SimdVariant::baseline;
  /// `panels` as vector lanes, derived once for the strip-theory kernels (private type).
  std::shared_ptr<const PanelArrays> panel_arrays;
  /// The aerodynamics model compile() built `aero` for.
  AeroModel aerodynamics = AeroModel::strip;
  /// The vortex lattice of every surface, in the order of `surfaces` (vortex-lattice only).
  std::shared_ptr<const VortexLattice> lattice;
  /// The control surfaces' names (declared on sections), in the order of first declaration;
  /// Controls are indexed alike (at most max_controls).
  std::vector<std::string> controls;
  /// The travel of each control, indexed like `controls` (from any of its declarations; all
  /// that give limits give the same ones).
  std::vector<ControlLimits> control_limits;
  /// Every panel a control covers (both copies of an opposed pair), in the order of panels.
  std::vector<ControlPanel> control_panels;
  /// Every lattice strip a control covers, in the order of strips (vortex-lattice only).
  std::vector<ControlPanel> control_strips;
  /// The outlines of the panels made from sections; a panel without one (a generator's, an
  /// explicit one) is drawn as a rectangle of its chord and width about its c.p.
  std::vector<PanelOutline> panel_outlines;
  /// The thrust items, in the order of the spec (none: power off, a glider).
  std::vector<Thrust> thrusts;
  /// Whether the equations of motion add the air's apparent mass (AirframeSpec::apparent_mass).
  bool apparent_mass = false;
  /// The apparent mass matrix per unit air density about the CG, body axes, on
  /// nu = (v_b, omega_b) (aero/apparent_mass.hpp; m^3, m^4, m^5): the air's kinetic energy
  /// is rho nu^T apparent_mass_b nu / 2. Zero when apparent_mass is off.
  Mat6 apparent_mass_b = Mat6::Zero();
};

/// Whether the airframe has propulsion (at least one thrust item): then Controls::throttle
/// acts and a level flight can be trimmed.
inline bool has_propulsion(const Airframe& airframe) { return !airframe.thrusts.empty(); }

/// Compiles a spec: expands the surfaces into panels, checks every reference, aggregates the
/// mass properties and moves the origin to the CG. Throws InputError (with the position of
/// the value at fault, else of its item) when the spec cannot make an airframe: unknown or
/// duplicate names, a missing airfoil, no mass, mass properties that overflow (masses or
/// distances too large for double precision), or an inertia tensor that is singular (all
/// masses on one line).
/// The kernels are those of default_simd_variant() (simd.hpp).
Airframe compile(const AirframeSpec& spec);

/// compile() with the kernels built for `simd`. Throws InputError when this processor or
/// build cannot run them (see supported_simd_variants()).
Airframe compile(const AirframeSpec& spec, SimdVariant simd);

}  // namespace airplane
