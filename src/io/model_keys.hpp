#pragma once
// Internal: the numbers an item of a model file may hold, each with its dimension and its
// check, in one table that the reader (model_file.cpp) and the overrides (overrides.cpp) both
// apply, so that a value given by --set is checked as the same value in the file would be.

#include <fmt/format.h>

#include <string>
#include <string_view>
#include <vector>

#include "airplane/io/limits.hpp"
#include "airplane/model/spec_edit.hpp"
#include "units_table.hpp"

namespace airplane::io {

/// How a number is written in a file.
enum class KeyShape {
  quantity,  ///< <name>_<unit> = number
  vector,    ///< <name>_<unit> = [x, y, z]
  list,      ///< <name>_<unit> = [a, b, ...]
  whole,     ///< <name> = whole number, within [range.lo, range.hi]
  number,    ///< <name> = dimensionless number
};

struct NumberKey {
  SpecSection section;
  const char* name;  ///< without its unit
  KeyShape shape;
  Dimension dim;  ///< for quantity, vector and list
  Range range;    ///< SI; for a list, of each value
  SpecField field;
};

/// Every number of every section.
inline const std::vector<NumberKey>& number_keys() {
  using enum SpecSection;
  using enum KeyShape;
  const Range any;
  // The bounds of io/limits.hpp.
  const Range coordinate{-limits::max_length_m, limits::max_length_m, false,
                         fmt::format("within +-{:g} m of the datum", limits::max_length_m)};
  const Range length{0.0, limits::max_length_m, true,
                     fmt::format("> 0 and at most {:g} m", limits::max_length_m)};
  const Range length0{0.0, limits::max_length_m, false,
                      fmt::format(">= 0 and at most {:g} m", limits::max_length_m)};
  const Range area_range{0.0, limits::max_area_m2, true,
                         fmt::format("> 0 and at most {:g} m^2", limits::max_area_m2)};
  const Range area0{0.0, limits::max_area_m2, false,
                    fmt::format(">= 0 and at most {:g} m^2", limits::max_area_m2)};
  const Range mass_range{0.0, limits::max_mass_kg, true,
                         fmt::format("> 0 and at most {:g} kg", limits::max_mass_kg)};
  const Range mass0{0.0, limits::max_mass_kg, false,
                    fmt::format(">= 0 and at most {:g} kg", limits::max_mass_kg)};
  const auto whole_range = [](int hi) {
    return Range{1.0, static_cast<double>(hi), false, fmt::format("from 1 to {}", hi)};
  };
  static const std::vector<NumberKey> keys = {
      {airfoil, "cd0", number, Dimension::length, {0.0, 1.0, false, "from 0 to 1"}, SpecField::cd0},
      {mass, "mass", quantity, Dimension::mass, mass_range, SpecField::mass},
      {mass, "position", vector, Dimension::length, coordinate, SpecField::position},
      // Each number of the tensor may have either sign; the tensor as a whole is checked
      // (inertia_fault(), mass.hpp) when it is read and again when it is compiled.
      {mass, "inertia", list, Dimension::inertia, any, SpecField::inertia},
      {surface, "root", vector, Dimension::length, coordinate, SpecField::root},
      {surface, "span", quantity, Dimension::length, length, SpecField::span},
      {surface, "area", quantity, Dimension::area, area_range, SpecField::area},
      {surface, "strips", whole, Dimension::length, whole_range(limits::max_strips),
       SpecField::strips},
      {surface, "lattice_strips", whole, Dimension::length,
       whole_range(limits::max_surface_lattice_strips), SpecField::lattice_strips},
      {surface, "lattice_chordwise", whole, Dimension::length,
       whole_range(limits::max_surface_lattice_chordwise), SpecField::lattice_chordwise},
      {surface, "incidence", quantity, Dimension::angle, within_deg(90), SpecField::incidence},
      {surface, "dihedral", quantity, Dimension::angle, within_deg(90), SpecField::dihedral},
      {surface, "strip_mass", list, Dimension::mass, mass0, SpecField::strip_mass},
      {panel, "position", vector, Dimension::length, coordinate, SpecField::position},
      {panel, "area", quantity, Dimension::area, area_range, SpecField::area},
      {panel, "chord", quantity, Dimension::length, length, SpecField::chord},
      {panel, "mass", quantity, Dimension::mass, mass0, SpecField::mass},
      {panel, "incidence", quantity, Dimension::angle, within_deg(90), SpecField::incidence},
      {panel, "dihedral", quantity, Dimension::angle, within_deg(90), SpecField::dihedral},
      {section, "leading_edge", vector, Dimension::length, coordinate, SpecField::leading_edge},
      {section, "chord", quantity, Dimension::length, length0, SpecField::chord},
      {section, "incidence", quantity, Dimension::angle, within_deg(90), SpecField::incidence},
      {section, "strips", whole, Dimension::length, whole_range(limits::max_strips),
       SpecField::strips},
      // AVL's Sspace (sections.hpp); the file may also name it ("cosine").
      {section,
       "spacing",
       number,
       Dimension::length,
       {-3.0, 3.0, false, "from -3 to 3"},
       SpecField::spacing},
      // Not in a file (the leading edges give it): the dihedral of the segment outboard.
      {section, "dihedral", quantity, Dimension::angle, within_deg(90), SpecField::dihedral},
      {surface,
       "spacing",
       number,
       Dimension::length,
       {-3.0, 3.0, false, "from -3 to 3"},
       SpecField::spacing},
      {control, "gain", number, Dimension::length, any, SpecField::gain},
      {control,
       "hinge_xc",
       number,
       Dimension::length,
       {-1.0, 1.0, false, "from -1 to 1"},
       SpecField::hinge_xc},
      {control, "mirror_sign", number, Dimension::length, any, SpecField::mirror_sign},
      // The control's travel (ControlSpec::min, max), within +-180 deg.
      {control, "min", quantity, Dimension::angle, within_deg(180), SpecField::control_min},
      {control, "max", quantity, Dimension::angle, within_deg(180), SpecField::control_max},
      {surface_mass, "mass", quantity, Dimension::mass, mass_range, SpecField::mass},
      {surface_mass, "station", quantity, Dimension::length, length0, SpecField::station},
      {surface_mass,
       "chord_fraction",
       number,
       Dimension::length,
       {0.0, 1.0, false, "from 0 to 1"},
       SpecField::chord_fraction},
      {thrust, "position", vector, Dimension::length, coordinate, SpecField::position},
      {thrust, "static_thrust", quantity, Dimension::force, positive(), SpecField::static_thrust},
      {thrust, "zero_thrust_speed", quantity, Dimension::velocity, positive(),
       SpecField::zero_thrust_speed},
      // A drag item's drag area f = D/q; the file may give C_D and its reference area instead
      // (model_file.cpp's read_drag()).
      {drag, "position", vector, Dimension::length, coordinate, SpecField::position},
      {drag, "area", quantity, Dimension::area, area0, SpecField::area},
      {body, "nose", vector, Dimension::length, coordinate, SpecField::nose},
      {body, "length", quantity, Dimension::length, length, SpecField::length},
      {model, "reference_area", quantity, Dimension::area, positive(), SpecField::reference_area},
      {model, "reference_chord", quantity, Dimension::length, positive(),
       SpecField::reference_chord},
      {model, "reference_span", quantity, Dimension::length, positive(), SpecField::reference_span},
      {model, "profile_drag_area", quantity, Dimension::area, area0, SpecField::profile_drag_area},
      {environment, "gravity", quantity, Dimension::acceleration, positive(), SpecField::gravity},
      {environment, "density", quantity, Dimension::density, positive(), SpecField::density},
  };
  return keys;
}

/// The entry of `name` in `section` (it must be there).
inline const NumberKey& number_key(SpecSection section, std::string_view name) {
  for (const NumberKey& k : number_keys())
    if (k.section == section && k.name == name) return k;
  throw std::logic_error("model_keys.hpp: no such key");
}

/// The keys of a section that are not numbers.
inline std::vector<std::string> other_keys(SpecSection section) {
  switch (section) {
    case SpecSection::airfoil:
      return {"name", "file", "polar", "naca"};
    case SpecSection::mass:
      return {"name"};
    case SpecSection::surface:
      return {"name",   "role",         "airfoil",         "planform",
              "mirror", "opposed_pair", "lattice_spacing", "section",
              "mass",   "component"};
    case SpecSection::panel:
      return {"name", "role", "airfoil", "axes"};
    case SpecSection::section:
      return {"airfoil", "control"};
    case SpecSection::control:
      return {"name", "hinge_axis"};
    case SpecSection::surface_mass:
      return {"name"};
    case SpecSection::thrust:
      return {"name", "direction"};
    case SpecSection::drag:
      return {"name", "cd", "reference_area"};
    case SpecSection::body:
      return {"name", "bfil", "station", "radius", "width", "height", "center_z"};
    case SpecSection::model:
      return {"name", "description", "aerodynamics"};
    case SpecSection::environment:
      return {};
  }
  return {};
}

}  // namespace airplane::io
