#include "airplane/io/overrides.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "airplane/core/units.hpp"
#include "model_keys.hpp"
#include "spelling.hpp"

namespace airplane {
namespace {

using io::KeyShape;
using io::NumberKey;

// "surface.wing.position_ft[2]" in its parts.
struct OverrideKey {
  SpecSection section;
  std::string section_name, item, key;
  int index = -1;
};

OverrideKey split_key(const Override& o) {
  const auto bad = [&](const std::string& why) -> InputError {
    return InputError({o.origin}, fmt::format("'{}': {} (expected SECTION.NAME.KEY or "
                                              "SECTION.NAME.KEY[INDEX], e.g. "
                                              "surface.wing.dihedral_deg)",
                                              o.key, why));
  };
  OverrideKey k{};
  const auto d1 = o.key.find('.');
  if (d1 == std::string::npos) throw bad("too few parts");
  k.section_name = o.key.substr(0, d1);
  // The model's single tables: SECTION.KEY (model.reference_area_ft2, environment.density_kg_m3).
  if (k.section_name == "model" || k.section_name == "environment") {
    k.section = k.section_name == "model" ? SpecSection::model : SpecSection::environment;
    k.key = o.key.substr(d1 + 1);
    if (k.key.empty()) throw bad("empty part");
    if (k.key.find_first_of(".[") != std::string::npos)
      throw bad(fmt::format("expected {}.KEY (a number of the [{}] table), found more parts",
                            k.section_name, k.section_name));
    return k;
  }
  const auto d2 = o.key.find('.', d1 + 1);
  if (d2 == std::string::npos) throw bad("too few parts");
  k.item = o.key.substr(d1 + 1, d2 - d1 - 1);
  k.key = o.key.substr(d2 + 1);
  bool known = false;
  for (SpecSection s :
       {SpecSection::airfoil, SpecSection::mass, SpecSection::surface, SpecSection::panel,
        SpecSection::thrust, SpecSection::drag, SpecSection::body})
    if (k.section_name == to_string(s)) k.section = s, known = true;
  if (!known)
    throw bad(
        fmt::format("unknown section '{}' (expected airfoil, mass, surface, panel, thrust, "
                    "drag, body, model or environment)",
                    k.section_name));
  if (const auto lb = k.key.find('['); lb != std::string::npos) {
    const auto rb = k.key.find(']', lb);
    if (rb == std::string::npos || rb + 1 != k.key.size()) throw bad("unbalanced [index]");
    const std::string digits = k.key.substr(lb + 1, rb - lb - 1);
    if (digits.empty() || digits.size() > 6 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw bad(fmt::format("expected a whole-number index, found '{}'", digits));
    k.index = std::stoi(digits);
    k.key = k.key.substr(0, lb);
  }
  if (k.item.empty() || k.key.empty()) throw bad("empty part");
  return k;
}

// The names of the items of a section, in the spec's order.
std::vector<std::string> item_names(const AirframeSpec& spec, SpecSection section) {
  std::vector<std::string> out;
  const auto add = [&](const auto& items) {
    for (const auto& i : items) out.push_back(i.name);
  };
  switch (section) {
    case SpecSection::airfoil:
      add(spec.airfoils);
      break;
    case SpecSection::mass:
      add(spec.masses);
      break;
    case SpecSection::surface:
      add(spec.surfaces);
      break;
    case SpecSection::panel:
      add(spec.panels);
      break;
    case SpecSection::thrust:
      add(spec.thrusts);
      break;
    case SpecSection::drag:
      add(spec.drags);
      break;
    case SpecSection::body:
      add(spec.bodies);
      break;
    case SpecSection::model:
    case SpecSection::environment:
      out.push_back("");  // the one table, no name
      break;
    case SpecSection::section:
    case SpecSection::control:
    case SpecSection::surface_mass:
      break;
  }
  return out;
}

bool written_with_unit(KeyShape s) {
  return s == KeyShape::quantity || s == KeyShape::vector || s == KeyShape::list;
}

// Every key an item of the section may hold, as the reader knows them (a quantity in its
// first unit), for "did you mean".
std::set<std::string> known_keys(SpecSection section) {
  std::set<std::string> out;
  for (const NumberKey& k : io::number_keys()) {
    if (k.section != section) continue;
    if (!written_with_unit(k.shape)) {
      out.insert(k.name);
      continue;
    }
    const std::string units = io::unit_list(k.dim);
    out.insert(fmt::format("{}_{}", k.name, units.substr(0, units.find(','))));
  }
  for (const std::string& k : io::other_keys(section)) out.insert(k);
  return out;
}

}  // namespace

Override parse_override(std::string_view text, const std::string& origin) {
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return InputError({origin}, fmt::format("expected KEY=VALUE (e.g. surface.fin.area_ft2=18), "
                                            "found '{}': {}",
                                            text, why));
  };
  if (eq == std::string_view::npos) throw bad("no '='");
  // Blanks around the key and the value are allowed ("--set 'mass.crew.mass_lb = 170'").
  const auto trimmed = [](std::string_view v) {
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front()))) v.remove_prefix(1);
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
    return std::string(v);
  };
  const std::string key = trimmed(text.substr(0, eq));
  const std::string value = trimmed(text.substr(eq + 1));
  if (key.empty()) throw bad("the key is empty");
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (value.empty() || used != value.size())
    throw bad(fmt::format("the value '{}' is not a number", value));
  if (!std::isfinite(v)) throw bad(fmt::format("the value '{}' is not finite", value));
  return {key, v, origin};
}

SpecEdit resolve_override(const AirframeSpec& spec, const Override& o) {
  if (!std::isfinite(o.value))
    throw InputError({o.origin},
                     fmt::format("'{}': expected a finite number, found {}", o.key, o.value));
  OverrideKey k = split_key(o);
  const std::vector<std::string> names = item_names(spec, k.section);
  const auto found = std::find(names.begin(), names.end(), k.item);
  if (found == names.end()) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError({o.origin}, fmt::format("'{}': the model has no {} named '{}' ({}: {})", o.key,
                                             k.section_name, k.item, k.section_name,
                                             list.empty() ? "none" : list));
  }
  const std::size_t item = static_cast<std::size_t>(found - names.begin());

  // Messages about the value itself read as the reader's would for the same value in the
  // file, at the override: "--set surface.fin.area_ft2=-3: surface 'fin': area_ft2: ...".
  const SourceLocation at{fmt::format("{} {}={}", o.origin, o.key, o.value)};
  const bool table = k.section == SpecSection::model || k.section == SpecSection::environment;
  const std::string context =
      table ? fmt::format("[{}]", k.section_name) : fmt::format("{} '{}'", k.section_name, k.item);
  const auto fail = [&](const std::string& message) {
    throw InputError(at, fmt::format("{}: {}: {}", context, k.key, message));
  };
  const auto fail_here = [&](const std::string& message) {
    throw InputError({o.origin}, fmt::format("'{}': {}", o.key, message));
  };

  // A section of a sectioned surface: surface.NAME.section.K.KEY, K from 0.
  SpecSection keys = k.section;
  int part = -1;
  if (k.section == SpecSection::surface && k.key.rfind("section.", 0) == 0) {
    const SurfaceSpec& s = spec.surfaces[item];
    const std::string rest = k.key.substr(8);
    const auto dot = rest.find('.');
    const std::string digits = rest.substr(0, dot);
    if (dot == std::string::npos || digits.empty() || digits.size() > 6 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      fail_here(
          fmt::format("expected surface.{}.section.K.KEY with a section number K from 0, "
                      "found '{}'",
                      k.item, k.key));
    part = std::stoi(digits);
    if (!s.sectioned())
      fail_here(fmt::format("surface '{}' is a generator, not made of sections", k.item));
    if (static_cast<std::size_t>(part) >= s.sections.size())
      fail_here(fmt::format("expected a section from 0 to {} of surface '{}', found {}",
                            s.sections.size() - 1, k.item, part));
    keys = SpecSection::section;
    k.key = rest.substr(dot + 1);
  }

  // The field, and the factor of the key's unit to SI.
  const NumberKey* field = nullptr;
  double factor = 1.0;
  for (const NumberKey& n : io::number_keys()) {
    if (n.section != keys) continue;
    if (!written_with_unit(n.shape)) {
      if (k.key == n.name) field = &n;
      continue;
    }
    if (k.key == n.name)
      fail(fmt::format("the key has no unit: expected {} (write e.g. {})",
                       io::dimension_name(n.dim), io::names_of(n.dim, n.name)));
    const std::string prefix = std::string(n.name) + "_";
    if (k.key.size() <= prefix.size() || k.key.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string unit = k.key.substr(prefix.size());
    const std::optional<double> f = io::unit_factor(n.dim, unit);
    if (!f)
      fail(fmt::format("unknown unit '{}' for {}: expected {}", unit, io::dimension_name(n.dim),
                       io::names_of(n.dim, n.name)));
    field = &n;
    factor = *f;
    break;
  }
  if (!field) {
    const std::vector<std::string> others = io::other_keys(keys);
    if (std::find(others.begin(), others.end(), k.key) != others.end())
      fail_here("the field is not a number");
    const std::string best = io::nearest_key(k.key, known_keys(keys));
    throw InputError(at,
                     fmt::format("{}: unknown key '{}'{}", context, k.key,
                                 best.empty() ? "" : fmt::format(" (did you mean '{}'?)", best)));
  }

  // Arrays are set one element at a time.
  std::size_t entries = 0;
  if (field->shape == KeyShape::vector) entries = 3;
  // A list: a surface's strip masses (one per strip), or the six numbers of a mass's own
  // inertia (present whether the file gave them or not: a point mass's are zero).
  if (field->shape == KeyShape::list)
    entries = field->field == SpecField::inertia ? 6 : spec.surfaces[item].strip_mass.size();
  // A sectioned surface has no strip masses (its area, span and root scale or move its
  // sections: spec_edit.hpp).
  if (keys == SpecSection::surface && spec.surfaces[item].sectioned() &&
      field->field == SpecField::strip_mass)
    fail_here(
        fmt::format("surface '{}' is made of sections: its masses are [[surface.mass]] "
                    "by station, not strip masses (surface.{}.section.K.KEY sets a "
                    "section's number)",
                    k.item, k.item));
  const bool array = field->shape == KeyShape::vector || field->shape == KeyShape::list;
  if (k.index >= 0) {
    if (!array || entries == 0)
      fail_here(fmt::format("{} '{}' has no array '{}'", k.section_name, k.item, k.key));
    if (static_cast<std::size_t>(k.index) >= entries)
      fail_here(
          fmt::format("index {} is past the end of '{}' ({} entries)", k.index, k.key, entries));
  } else if (array) {
    fail_here(
        fmt::format("the field is not a number (it is an array: set one element, e.g. "
                    "{}[0])",
                    o.key));
  }

  SpecEdit e{keys, item, field->field, k.index, 0.0, at, part};
  if (keys == SpecSection::section && field->field == SpecField::dihedral &&
      static_cast<std::size_t>(part) + 1 >= spec.surfaces[item].sections.size())
    fail_here(
        fmt::format("section {} is the last: a dihedral belongs to a section that starts a "
                    "segment (0 to {})",
                    part, spec.surfaces[item].sections.size() - 2));
  switch (field->shape) {
    case KeyShape::whole: {
      if (o.value != std::floor(o.value) || std::abs(o.value) > 9.0e15)
        fail_here(fmt::format("expected a whole number, found {}", o.value));
      const auto v = static_cast<long long>(o.value);
      if (!field->range.contains(o.value))
        fail(fmt::format("expected a whole number {}, found {}", field->range.phrase, v));
      // The strip masses of a surface are one per strip (the reader's check).
      const std::size_t masses =
          keys == SpecSection::surface ? spec.surfaces[item].strip_mass.size() : 0;
      if (field->field == SpecField::strips && masses != 0 && masses != static_cast<std::size_t>(v))
        fail(
            fmt::format("expected {} (one strip per strip mass of the file), found {}", masses, v));
      e.value = o.value;
      break;
    }
    case KeyShape::number:
      if (!field->range.contains(o.value))
        fail(fmt::format("expected a value {}, found {}", field->range.phrase, o.value));
      e.value = o.value;
      break;
    default: {
      const double si = o.value * factor;
      // 1.7e308 slug is finite; in kilograms it is not.
      if (!std::isfinite(si))
        fail(fmt::format("expected a number that stays finite in SI units, found {}", o.value));
      if (!field->range.contains(si))
        fail(fmt::format("expected {} {}, found {}",
                         field->shape == KeyShape::list ? "values" : "a value", field->range.phrase,
                         o.value));
      e.value = si;
    }
  }
  if (k.section == SpecSection::panel && spec.panels[item].explicit_axes &&
      (e.field == SpecField::incidence || e.field == SpecField::dihedral))
    throw InputError(at, fmt::format("{}: give the orientation either as incidence/dihedral "
                                     "angles or as axes, not both",
                                     context));
  return e;
}

std::vector<SpecEdit> resolve_overrides(const AirframeSpec& spec,
                                        const std::vector<Override>& overrides) {
  std::vector<SpecEdit> out;
  out.reserve(overrides.size());
  for (const Override& o : overrides) out.push_back(resolve_override(spec, o));
  return out;
}

std::vector<Override> dihedral_overrides(const AirframeSpec& spec, double dihedral_deg,
                                         const std::string& origin) {
  const std::vector<std::size_t> wings = wing_surfaces(spec);
  if (wings.empty())
    throw InputError({origin}, fmt::format("the model {} has no [[surface]] with role = \"wing\" "
                                           "whose dihedral could be set",
                                           spec.where.file));
  std::vector<Override> out;
  for (std::size_t w : wings)
    out.push_back(
        {fmt::format("surface.{}.dihedral_deg", spec.surfaces[w].name), dihedral_deg, origin});
  return out;
}

std::vector<DesignConfig> design_configs(const AirframeSpec& spec,
                                         const std::vector<Override>& base, const std::string& key,
                                         const std::vector<double>& params,
                                         const std::vector<double>& dihedrals) {
  std::vector<DesignConfig> out;
  const std::vector<double> none{std::numeric_limits<double>::quiet_NaN()};
  const std::vector<double>& values = key.empty() ? none : params;
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < dihedrals.size(); ++j) {
      std::vector<Override> c = base;
      if (!key.empty()) c.push_back({key, values[i], "--param"});
      for (const Override& d : dihedral_overrides(spec, dihedrals[j] / units::deg)) c.push_back(d);
      out.push_back({i, j, values[i], dihedrals[j], resolve_overrides(spec, c)});
    }
  return out;
}

std::pair<double, double> design_own_point(const AirframeSpec& spec, const std::string& key) {
  const double dihedral = spec_value(spec, dihedral_edits(spec, 0.0, {"--dihedral-deg"}).front());
  if (key.empty()) return {std::numeric_limits<double>::quiet_NaN(), dihedral};
  // The key's unit: the resolved edit of the value 1 holds its factor to SI.
  const SpecEdit e = resolve_override(spec, {key, 1.0, "--param"});
  return {spec_value(spec, e) / e.value, dihedral};
}

}  // namespace airplane
