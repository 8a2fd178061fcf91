#pragma once
/// @file model/spec_edit.hpp
/// Typed edits of an AirframeSpec: one number of one item replaced by an SI value. Studies
/// make their configurations by applying edits to a copy of a spec, never by re-reading a
/// model file. Edits are made by io/overrides.hpp from `--set KEY=VALUE` (resolved once,
/// against the spec, with the model file's checks) or by the studies themselves
/// (dihedral_edits).

#include <cstddef>
#include <vector>

#include "airplane/core/error.hpp"
#include "airplane/model/spec.hpp"

namespace airplane {

/// The list of items of a spec an edit addresses. `section` is a section of a sectioned
/// surface (SpecEdit::item the surface, SpecEdit::section_index the section); `control` and
/// `surface_mass` are the keys of a section's controls and a surface's station masses, which
/// the model file's reader checks and no edit addresses.
/// `model` and `environment` are the model file's [model] and [environment] tables (one item,
/// 0).
enum class SpecSection {
  airfoil,
  mass,
  surface,
  panel,
  section,
  control,
  surface_mass,
  thrust,
  drag,
  body,
  model,
  environment
};

/// The number an edit replaces. Which fields each section has:
///   airfoil: cd0 (the table's minimum drag, dimensionless);
///   mass:    mass (kg), position (m, component 0 ... 2), inertia (kg m^2, component 0 ... 5:
///            Ixx, Iyy, Izz, Ixy, Ixz, Iyz of the item's own tensor, mass.hpp);
///   surface: root (m, component 0 ... 2), span (m), area (m^2), strips (a whole number),
///            lattice_strips, lattice_chordwise (whole numbers), incidence (rad), dihedral (rad),
///            strip_mass (kg, component 0 ... strips - 1);
///   panel:   position (m, component 0 ... 2), area (m^2), chord (m), mass (kg),
///            incidence (rad), dihedral (rad) (the axes are made again from both angles);
///   section: leading_edge (m, component 0 ... 2), chord (m), incidence (rad), strips (a whole
///            number), spacing (AVL's Sspace), dihedral (rad: of the segment from this section
///            outwards, by rotating the sections outboard of it, sections.hpp);
///   thrust:  position (m, component 0 ... 2), static_thrust (N), zero_thrust_speed (m/s);
///   drag:    position (m, component 0 ... 2), area (m^2, the drag area D/q);
///   body:    nose (m, component 0 ... 2), length (m: every station scaled with it, keeping
///            the cross-sections and their centre line);
///   model:   reference_area (m^2), reference_chord (m), reference_span (m),
///            profile_drag_area (m^2);
///   environment: gravity (m/s^2), density (kg/m^3).
/// Of a sectioned surface, `dihedral` is the inboard segment's (set_segment_dihedral() of
/// segment 0) and `incidence` the root section's (every section's incidence moved by the same
/// amount, keeping the twist); `area` and `span` scale its sections about the root section's
/// leading edge, keeping the shape (every offset from that leading edge and every chord by
/// sqrt(A'/A), or by b'/b; its masses' stations with them, their masses unchanged), `root`
/// (the root section's quarter-chord point) moves every section alike; strip_mass is not its
/// field.
enum class SpecField {
  cd0,
  mass,
  position,
  root,
  span,
  area,
  strips,
  lattice_strips,
  lattice_chordwise,
  incidence,
  dihedral,
  strip_mass,
  chord,
  inertia,
  leading_edge,
  spacing,
  gain,
  hinge_xc,
  mirror_sign,
  control_min,
  control_max,
  station,
  chord_fraction,
  static_thrust,
  zero_thrust_speed,
  reference_area,
  reference_chord,
  reference_span,
  profile_drag_area,
  nose,
  length,
  gravity,
  density
};

const char* to_string(SpecSection section);
const char* to_string(SpecField field);

/// One number of one item of a spec, set to `value` (SI). Made for one spec: `item` is the
/// index of the item in its section of that spec.
struct SpecEdit {
  SpecSection section = SpecSection::surface;
  std::size_t item = 0;
  SpecField field = SpecField::dihedral;
  int component = -1;      ///< element of a vector or list field; -1 for a scalar field
  double value = 0.0;      ///< SI
  SourceLocation origin;   ///< where it came from, for messages ("--set surface.fin.area_ft2=18")
  int section_index = -1;  ///< the section of a sectioned surface (SpecSection::section)
};

/// Applies one edit to `spec`. The value is taken as it is (io/overrides.hpp checks values as
/// the model file's reader does); throws InputError, at the edit's origin, only when the edit
/// does not address a number of the spec (no such item, field or component).
void apply(AirframeSpec& spec, const SpecEdit& edit);

/// The SI value the number `edit` addresses has in `spec` (what apply() would replace; of a
/// sectioned surface its area, span, root and dihedral as the sections make them), NaN for a
/// number this does not read (a strip mass, an airfoil's cd0, a section's spacing, ...).
double spec_value(const AirframeSpec& spec, const SpecEdit& edit);

/// A copy of `spec` with the edits applied in order (a later edit of the same number wins).
AirframeSpec edited(AirframeSpec spec, const std::vector<SpecEdit>& edits);

/// Indices of the surfaces with role wing, in the spec's order.
std::vector<std::size_t> wing_surfaces(const AirframeSpec& spec);

/// Edits that set the dihedral (rad) of every role-wing surface of the spec. Throws
/// InputError at `origin` when the spec has no wing surface or |dihedral| > 90 deg.
std::vector<SpecEdit> dihedral_edits(const AirframeSpec& spec, double dihedral,
                                     const SourceLocation& origin);

/// `spec` with the dihedral (rad) of every role-wing surface set (dihedral_edits applied).
AirframeSpec with_dihedral(AirframeSpec spec, double dihedral, const SourceLocation& origin);

/// One configuration of a design chart (study/design.hpp; the grid io/overrides.hpp's
/// design_configs() builds): the base spec with `edits` (the parameter's, then the
/// dihedral's), at grid position (param, dihedral).
struct DesignConfig {
  std::size_t param = 0;        ///< index of the parameter value
  std::size_t dihedral = 0;     ///< index of the dihedral
  double param_value = 0.0;     ///< in the caller's units (as labelled), NaN without a parameter
  double dihedral_value = 0.0;  ///< rad
  std::vector<SpecEdit> edits;
};

}  // namespace airplane
