#pragma once
/// @file model/spec.hpp
/// The airframe as specified: what a model file says (AirframeSpec: airfoils, point masses,
/// surface generators and explicit panels), converted to SI, with the source position of
/// every item for messages. compile() (airframe.hpp) turns it into the immutable Airframe.
///
/// Axes: body axes x forward, y right, z down, about the model's own datum.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airplane/core/error.hpp"
#include "airplane/core/math.hpp"
#include "airplane/model/airfoil.hpp"

namespace airplane {

/// What a surface or panel is, for reports and for the rule of thumb.
enum class SurfaceRole { wing, htail, fin, other };

/// Spanwise chord distribution of a surface generator.
enum class Planform { rectangular, elliptic, triangular };

/// The aerodynamics model of an airframe, chosen once when it is compiled.
enum class AeroModel {
  strip,           ///< strip theory: every panel sees only its own local flow (src/aero/aero.cpp)
  vortex_lattice,  ///< a vortex lattice over every surface (src/aero/vortex_lattice.cpp)
};

/// How the strips or the chordwise elements of a lattice surface are spaced.
enum class LatticeSpacing {
  equal,   ///< equal widths
  cosine,  ///< cosine spacing: finer towards the free edges (tips, leading and trailing edge)
};

const char* to_string(SurfaceRole role);
const char* to_string(Planform planform);
/// "strip" or "vortex-lattice".
const char* to_string(AeroModel model);
/// "equal" or "cosine".
const char* to_string(LatticeSpacing spacing);
/// The model named `name`: "strip", "vortex-lattice" or its alias "lifting-line"; nullopt for
/// any other name.
std::optional<AeroModel> aero_model_named(std::string_view name);

/// A named mass item of the spec: a point mass, or a body with its own inertia tensor about
/// its own CG.
struct PointMassSpec {
  std::string name;
  double mass = 0.0;             ///< kg
  Vec3 position = Vec3::Zero();  ///< m, the item's CG, datum axes
  /// kg m^2, the item's own inertia tensor about its own CG, datum axes (zero: a point mass);
  /// the off-diagonal elements are minus the products of inertia (mass.hpp).
  Mat3 inertia = Mat3::Zero();
  SourceLocation where;          ///< the item in its file
  SourceLocation name_where;     ///< its name's value (empty: use `where`)
  SourceLocation inertia_where;  ///< where its inertia was last given (file value or --set)
  /// The inertia as an AVL mass file gives it: positive semi-definite but not held to the
  /// triangle inequality, as AVL does not (a slender item written with Ixx = 0).
  bool inertia_as_given = false;
};

/// A control surface declared on a section (AVL's CONTROL): it covers the segment from this
/// section to the next section that declares the same name (AVL's rule). Its gain and hinge
/// position vary linearly along the span between the two sections' declarations.
struct ControlSpec {
  std::string name;
  double gain = 1.0;  ///< flap degrees per control degree (AVL's gain)
  /// Hinge position x/c (AVL Xhinge): > 0 a trailing-edge flap from x/c to 1, < 0 a leading-
  /// edge flap from 0 to -x/c; 0: all-moving.
  double hinge_xc = 0.75;
  Vec3 hinge_axis = Vec3::Zero();  ///< datum axes; zero: along the hinge line (AVL's 0 0 0)
  /// Deflection sign on the mirrored half (AVL SgnDup): +1 elevator, -1 aileron.
  double mirror_sign = 1.0;
  /// The control's travel, rad (`min_deg`, `max_deg`): the least and the greatest value of the
  /// control (not of each flap: the gain and the mirror sign apply on top). Unset: unlimited.
  std::optional<double> min, max;
  SourceLocation where;
};

/// One section of a sectioned surface (AVL's SECTION), datum axes (x forward, y right, z down).
struct SectionSpec {
  Vec3 leading_edge = Vec3::Zero();  ///< m
  double chord = 0.0;                ///< m
  double incidence = 0.0;            ///< rad, leading edge up (twist)
  std::string airfoil;               ///< empty: the surface's airfoil
  int strips = 0;  ///< strips of the segment to the next section (0: the surface's rule)
  std::optional<double> spacing;  ///< AVL's Sspace of that segment (nullopt: the surface's)
  std::vector<ControlSpec> controls;
  SourceLocation where, airfoil_where;
};

/// A mass on a surface placed by spanwise station, independent of the strips (both halves
/// when mirrored).
struct SurfaceMassSpec {
  std::string name;
  double mass = 0.0;  ///< kg (each side when mirrored)
  /// m, distance along the surface's span from its root section (projected on the y-z plane)
  double station = 0.0;
  double chord_fraction = 0.25;  ///< x/c of the mass behind the leading edge at that station
  SourceLocation where;
};

/// A surface: either a generator (`sections` empty) or a sectioned surface.
///
/// A generator is a straight, unswept quarter-chord line from `root`, cut into strips of
/// equal width, each strip one panel whose c.p. is the strip's area centroid on the
/// quarter-chord line.
///
/// A sectioned surface is a list of sections (docs/model-format.md, "Sectioned surfaces"):
/// chord, incidence and the leading edge vary linearly between consecutive sections; each
/// segment is cut into strips by AVL's spacing rule (sections.hpp) and each strip is one panel
/// at its area centroid on the quarter-chord line. Its root, span, area, planform, incidence
/// and dihedral come from the sections (the fields below are then unused, except `dihedral`
/// and `incidence`, which edits set: see spec_edit.hpp).
struct SurfaceSpec {
  std::string name;
  SurfaceRole role = SurfaceRole::other;
  std::string airfoil;       ///< name of an airfoil of the spec
  Vec3 root = Vec3::Zero();  ///< m, root quarter-chord point, datum axes
  double span = 0.0;         ///< m: tip to tip when mirrored, root to tip otherwise
  double area = 0.0;         ///< m^2: both sides when mirrored; one copy of an opposed pair
  /// Strips per side; of a sectioned surface, the total per side, distributed over the
  /// segments by span unless a section gives its own (0: every segment gives its own).
  int strips = 1;
  Planform planform = Planform::rectangular;
  double incidence = 0.0;          ///< rad, leading edge up about the spanwise axis
  double dihedral = 0.0;           ///< rad, tip up (rotation of each half about the x axis)
  bool mirror = true;              ///< also build the left half (y -> -y)
  bool opposed_pair = false;       ///< superpose each panel with a copy facing the other way
  std::vector<double> strip_mass;  ///< kg per strip of one side, at the strip's c.p. (may be empty)
  /// The vortex lattice's discretisation, independent of `strips` (which places the masses
  /// and the strip theory's panels): spanwise strips per side and chordwise elements (0: the
  /// defaults, default_lattice_strips() and default_lattice_chordwise), and their spacing.
  int lattice_strips = 0;
  int lattice_chordwise = 0;
  LatticeSpacing lattice_spacing = LatticeSpacing::cosine;
  /// AVL's COMPONENT: surfaces with the same number > 0 are one component of the lattice (they
  /// act on each other without the other-surface core, as one surface does on itself); 0: a
  /// component of its own.
  int component = 0;
  /// The sections of a sectioned surface, root first (empty: a generator).
  std::vector<SectionSpec> sections;
  /// AVL's Sspace: the default spanwise spacing of a sectioned surface's segments (-3 ... 3:
  /// 0 equal, 1 cosine, 2 sine fine at a segment's start, -2 fine at its end, 3 equal).
  double spacing = 1.0;
  /// How a sectioned surface's own `strips` and `spacing` lay its strips: false, each segment
  /// its share of the strips with its own spacing; true (AVL's Nspan Sspace on the SURFACE
  /// line), one spacing over the whole span, each inner section on the strip edge nearest to
  /// it (sections.hpp, segment_strips()).
  bool spacing_over_span = false;
  /// Masses placed by spanwise station (a generator's or a sectioned surface's).
  std::vector<SurfaceMassSpec> station_masses;
  SourceLocation where;          ///< the item in its file
  SourceLocation name_where;     ///< its name's value (empty: use `where`)
  SourceLocation airfoil_where;  ///< its airfoil's value (empty: use `where`)
  /// A sectioned surface (`sections` not empty).
  bool sectioned() const { return !sections.empty(); }
};

/// One explicitly placed panel.
struct PanelSpec {
  std::string name;
  SurfaceRole role = SurfaceRole::other;
  std::string airfoil;
  Vec3 position = Vec3::Zero();       ///< m, c.p., datum axes
  double area = 0.0;                  ///< m^2
  double chord = 0.0;                 ///< m
  Vec3 chord_axis = Vec3::UnitX();    ///< unit, towards the leading edge, datum axes
  Vec3 normal_axis = -Vec3::UnitZ();  ///< unit, the lift direction at zero angle of attack
  /// rad: the angles the axes were made from with panel_axes(), so that an edit of one keeps
  /// the other; unused when `explicit_axes`.
  double incidence = 0.0, dihedral = 0.0;
  bool explicit_axes = false;    ///< the axes were given as vectors, not as angles
  double mass = 0.0;             ///< kg at the c.p. (0: none)
  SourceLocation where;          ///< the item in its file
  SourceLocation name_where;     ///< its name's value (empty: use `where`)
  SourceLocation airfoil_where;  ///< its airfoil's value (empty: use `where`)
};

/// A thrust item: a propeller (or any thruster) of the airframe, pushing along `direction` at
/// `position` with a thrust that the throttle scales and the airspeed and the density reduce
/// (propulsion.hpp; docs/equations.md, "Propulsion"):
///   T = throttle T0 (1 - V_a / V0) rho / rho0, V_a clamped to [0, V0].
struct ThrustSpec {
  std::string name;
  Vec3 position = Vec3::Zero();    ///< m, the point the thrust acts at (propeller hub), datum
  Vec3 direction = Vec3::UnitX();  ///< unit, the thrust line's direction, datum axes
  double static_thrust = 0.0;      ///< N, T0: at full throttle, at rest, at sea level
  double zero_thrust_speed = 0.0;  ///< m/s, V0: the axial speed at which the thrust is zero
  SourceLocation where;            ///< the item in its file
  SourceLocation name_where;       ///< its name's value (empty: use `where`)
};

/// A parasite drag item ([[drag]]): the drag of a part the surfaces do not model (landing gear,
/// struts, antennas), a drag area f = D/q (m^2; or C_D times its reference area) at a point,
/// along the local air velocity there (aero/profile_drag.hpp; docs/equations.md, "Parasite drag
/// items"):  F = -(rho / 2) f |v_p| v_p,  v_p = v_b + omega x r_p.
struct DragSpec {
  std::string name;
  Vec3 position = Vec3::Zero();  ///< m, the point the drag acts at, datum
  double area = 0.0;             ///< m^2, f = D/q >= 0
  SourceLocation where;          ///< the item in its file
  SourceLocation name_where;     ///< its name's value (empty: use `where`)
};

/// A slender body (a fuselage, a nacelle): its nose point and, at stations along body x aft
/// of it, the width (along y) and height (along z) of an elliptic cross-section and the height
/// of the section's centre (docs/model-format.md, "Bodies"). Its axis is parallel to body x.
/// Its aerodynamics (aero/body.hpp): slender-body potential loads, viscous crossflow, skin
/// friction and form drag; its mass is not its own (the [[mass]] items carry it).
struct BodySpec {
  std::string name;
  Vec3 nose = Vec3::Zero();  ///< m, the nose point on the body's axis, datum axes
  double length = 0.0;       ///< m, nose to tail along -x
  /// m, aft of the nose, increasing from 0 to `length` (at least two).
  std::vector<double> stations;
  std::vector<double> width, height;  ///< m, full width and height at each station (>= 0)
  /// m, the section centre below the nose point at each station (datum z, down; empty: 0).
  std::vector<double> center_z;
  SourceLocation where;       ///< the item in its file
  SourceLocation name_where;  ///< its name's value (empty: use `where`)
};

/// A named airfoil table of the spec.
struct AirfoilSpec {
  std::string name;
  std::shared_ptr<const AirfoilTable> table;
  SourceLocation where;       ///< the item in its file
  SourceLocation name_where;  ///< its name's value (empty: use `where`)
};

/// The conditions a model flies in unless a flight says otherwise (the model file's
/// [environment]; an AVL mass file's g and rho): MuJoCo's model options, not the state.
struct EnvironmentSpec {
  std::optional<double> gravity;  ///< m/s^2; none: standard gravity
  std::optional<double> density;  ///< kg/m^3, constant; none: the standard atmosphere
  SourceLocation where;
};

/// The reference quantities of the model's coefficients ([model] reference_area,
/// reference_chord, reference_span; an AVL file's Sref, Cref, Bref). Each one not given is the
/// wing's (Airframe::reference_area, reference_chord, reference_span).
struct ReferenceSpec {
  std::optional<double> area;   ///< m^2
  std::optional<double> chord;  ///< m
  std::optional<double> span;   ///< m
  SourceLocation where;
};

/// The airframe as written in a model file, converted to SI.
struct AirframeSpec {
  std::string name;
  std::string description;
  SourceLocation where;  ///< the model file
  /// [model] aerodynamics; a model that names none flies the vortex lattice (the note's
  /// bundled models name strip theory in their files).
  AeroModel aerodynamics = AeroModel::vortex_lattice;
  /// [model] apparent_mass: whether the equations of motion add the apparent mass and inertia
  /// of the air around the strips (aero/apparent_mass.hpp); nullopt: on with the vortex
  /// lattice, off with strip theory (the note's equations).
  std::optional<bool> apparent_mass;
  std::vector<AirfoilSpec> airfoils;
  std::vector<PointMassSpec> masses;
  std::vector<SurfaceSpec> surfaces;
  std::vector<PanelSpec> panels;
  /// The thrust items ([[thrust]]); none: a glider, power off.
  std::vector<ThrustSpec> thrusts;
  /// The parasite drag items ([[drag]]); none: the surfaces' drag (and profile_drag_area) only.
  std::vector<DragSpec> drags;
  /// The bodies ([[body]]): fuselages, nacelles (none: the surfaces alone).
  std::vector<BodySpec> bodies;
  EnvironmentSpec environment;
  /// m^2: a drag D = q f along the flight path at the CG, f = CDp Sref, for what the surfaces
  /// leave out (AVL's CDp; [model] profile_drag_area_m2). 0: none.
  double profile_drag_area = 0.0;
  /// Where the masses come from when not from the model file (an AVL mass file): their
  /// faults (no mass, a singular inertia) are reported there. Empty: `where`.
  SourceLocation masses_where;
  ReferenceSpec reference;  ///< [model] reference_*
  /// Why the model has no masses, when it may lack them (an AVL geometry without its mass
  /// file, io/avl/avl_model.hpp): compile() then gives it a nominal mass of 1 kg with a unit
  /// inertia at the datum, so that its geometry can be shown, and Airframe::no_mass keeps the
  /// reason, which every flight (trim, simulate) reports. Empty: the model must have masses.
  std::string no_mass;
};

/// Whether a flight of `spec` adds the air's apparent mass: its own choice, else on with the
/// vortex lattice and off with strip theory.
inline bool apparent_mass_on(const AirframeSpec& spec) {
  return spec.apparent_mass.value_or(spec.aerodynamics == AeroModel::vortex_lattice);
}

/// Chordwise elements of a lattice surface unless it says otherwise.
inline constexpr int default_lattice_chordwise = 4;
/// Spanwise lattice strips per side of `surface` unless it says otherwise: three per chord of
/// the side's span (rounded up), at least 6 and at most 16; of a sectioned surface, the strip
/// theory's strips (sections.hpp, segment_strips()).
int default_lattice_strips(const SurfaceSpec& surface);

/// Unit vectors of a panel from its incidence and dihedral: the panel starts with its chord
/// along +x and its normal along -z (up), is turned leading edge up by `incidence` about y,
/// then rolled by -`dihedral` about x (right-hand tip up for dihedral > 0).
void panel_axes(double incidence, double dihedral, Vec3& chord_axis, Vec3& normal_axis);

}  // namespace airplane
