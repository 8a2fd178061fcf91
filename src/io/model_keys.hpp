#pragma once
// Internal: the numbers an item of a model file may hold, each with its dimension and its
// check, in one table that the reader (model_file.cpp) and the overrides (overrides.cpp) both
// apply, so that a value given by --set is checked as the same value in the file would be.

#include <string>
#include <string_view>
#include <vector>

#include "airplane/spec_edit.hpp"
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
  static const std::vector<NumberKey> keys = {
      {airfoil, "cd0", number, Dimension::length, {0.0, 1.0, false, "from 0 to 1"}, SpecField::cd0},
      {mass, "mass", quantity, Dimension::mass, positive(), SpecField::mass},
      {mass, "position", vector, Dimension::length, any, SpecField::position},
      // Each number of the tensor may have either sign; the tensor as a whole is checked
      // (inertia_fault(), mass.hpp) when it is read and again when it is compiled.
      {mass, "inertia", list, Dimension::inertia, any, SpecField::inertia},
      {surface, "root", vector, Dimension::length, any, SpecField::root},
      {surface, "span", quantity, Dimension::length, positive(), SpecField::span},
      {surface, "area", quantity, Dimension::area, positive(), SpecField::area},
      {surface,
       "strips",
       whole,
       Dimension::length,
       {1.0, 10000.0, false, "from 1 to 10000"},
       SpecField::strips},
      {surface,
       "lattice_strips",
       whole,
       Dimension::length,
       {1.0, 200.0, false, "from 1 to 200"},
       SpecField::lattice_strips},
      {surface,
       "lattice_chordwise",
       whole,
       Dimension::length,
       {1.0, 50.0, false, "from 1 to 50"},
       SpecField::lattice_chordwise},
      {surface, "incidence", quantity, Dimension::angle, within_deg(90), SpecField::incidence},
      {surface, "dihedral", quantity, Dimension::angle, within_deg(90), SpecField::dihedral},
      {surface, "strip_mass", list, Dimension::mass, non_negative(), SpecField::strip_mass},
      {panel, "position", vector, Dimension::length, any, SpecField::position},
      {panel, "area", quantity, Dimension::area, positive(), SpecField::area},
      {panel, "chord", quantity, Dimension::length, positive(), SpecField::chord},
      {panel, "mass", quantity, Dimension::mass, non_negative(), SpecField::mass},
      {panel, "incidence", quantity, Dimension::angle, within_deg(90), SpecField::incidence},
      {panel, "dihedral", quantity, Dimension::angle, within_deg(90), SpecField::dihedral},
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
      return {"name", "role", "airfoil", "planform", "mirror", "opposed_pair", "lattice_spacing"};
    case SpecSection::panel:
      return {"name", "role", "airfoil", "axes"};
  }
  return {};
}

}  // namespace airplane::io
