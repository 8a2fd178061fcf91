#include "airplane/io/model_file.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>

#include "airplane/core/units.hpp"
#include "airplane/io/airfoil_file.hpp"
#include "airplane/io/avl/avl_model.hpp"
#include "airplane/io/limits.hpp"
#include "airplane/io/overrides.hpp"
#include "airplane/io/text_file.hpp"
#include "airplane/model/airfoil_polar.hpp"
#include "airplane/model/mass.hpp"
#include "airplane/model/sections.hpp"
#include "model_keys.hpp"
#include "toml_fields.hpp"

namespace airplane {
namespace {

using io::Dimension;
using io::Fields;

// The check of a number of the model file (model_keys.hpp, shared with the overrides).
const io::Range& check(SpecSection section, std::string_view name) {
  return io::number_key(section, name).range;
}

// The file's text as a TOML tree, with the messages of a model file for one that is empty.
toml::table parse_toml(std::string_view text, const std::string& label) {
  check_text(text, label);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw InputError({label},
                     "the file is empty: expected a model ([model], [[mass]], "
                     "[[surface]], [[panel]], [[airfoil]], [[thrust]])");
  toml::table root = io::parse_toml(text, label);
  if (root.empty())
    throw InputError({label},
                     "the file holds nothing but comments: expected a model ([model], "
                     "[[mass]], [[surface]], [[panel]], [[airfoil]])");
  return root;
}

// The items of one [[section]] as tables.
std::vector<const toml::table*> items_of(Fields& top, const char* section) {
  std::vector<const toml::table*> out;
  const toml::node* n = top.node(section);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    top.fail(
        *n, section,
        fmt::format("expected one or more [[{}]] tables, found {}", section, io::describe(*n)));
  for (const toml::node& e : *a) out.push_back(e.as_table());
  return out;
}

// How messages name an item: by its name when it has one, else by its number.
std::string item_context(const toml::table& t, const char* kind, std::size_t index) {
  const auto name = t.get_as<std::string>("name");
  if (name) return fmt::format("{} '{}'", kind, name->get());
  return fmt::format("{} #{}", kind, index + 1);
}

// The item's name, checked; `where` receives the position of its value.
std::string item_name(Fields& f, SourceLocation& where) {
  const std::string name = f.text("name");
  where = f.where(*f.node("name"));
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  if (!ok)
    throw InputError(where, fmt::format("{}: name: expected letters, digits, '_' or '-' (so that "
                                        "--set can name it), found \"{}\"",
                                        f.context(), name));
  return name;
}

// The item's airfoil name ("" when it names none); `where` receives its value's position.
std::string airfoil_name(Fields& f, SourceLocation& where) {
  const auto name = f.optional_text("airfoil");
  if (!name) return "";
  where = f.where(*f.node("airfoil"));
  return *name;
}

SurfaceRole role_of(Fields& f) {
  const std::string r = f.choice("role", {"wing", "htail", "fin", "other"}, "other");
  if (r == "wing") return SurfaceRole::wing;
  if (r == "htail") return SurfaceRole::htail;
  if (r == "fin") return SurfaceRole::fin;
  return SurfaceRole::other;
}

PointMassSpec read_mass(const toml::table& t, const std::string& file, std::size_t index) {
  Fields f(t, file, item_context(t, "mass", index));
  PointMassSpec m;
  m.where = f.where();
  m.name = item_name(f, m.name_where);
  m.mass = f.quantity("mass", Dimension::mass, check(SpecSection::mass, "mass"));
  m.position = f.vector("position", Dimension::length);
  // The item's own inertia about its own CG, as AVL's mass file gives it: [Ixx, Iyy, Izz] or
  // [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], products of inertia Ixy = int x y dm (mass.hpp).
  // inertia_as_given: an AVL mass file's tensor, not held to the triangle inequality. Read
  // first: a key already read is no inertia_<unit> key.
  m.inertia_as_given = f.flag("inertia_as_given", false);
  const io::NumberKey& inertia = io::number_key(SpecSection::mass, "inertia");
  if (const auto list = f.optional_list(inertia.name, inertia.dim, inertia.range)) {
    const toml::node* node = nullptr;
    std::string key;
    for (const auto& [k, n] : t)
      if (k.str().rfind("inertia_", 0) == 0 && k.str() != "inertia_as_given")
        node = &n, key = std::string(k.str());
    if (list->size() != 3 && list->size() != 6)
      f.fail(*node, key,
             fmt::format("expected 3 numbers [Ixx, Iyy, Izz] or 6 [Ixx, Iyy, Izz, Ixy, Ixz, "
                         "Iyz], found {}",
                         list->size()));
    InertiaComponents c{};
    std::copy(list->begin(), list->end(), c.begin());
    m.inertia = inertia_tensor(c);
    m.inertia_where = f.where(*node);
    if (const std::string fault = inertia_fault(m.inertia, !m.inertia_as_given); !fault.empty())
      f.fail(*node, key, fault);
  }
  f.finish();
  return m;
}

// A whole number of a surface with the key table's range, or `fallback` when it is absent.
long long whole(Fields& f, SpecSection section, std::string_view key, long long fallback) {
  const io::Range& r = check(section, key);
  return f.integer(key, static_cast<long long>(r.lo), static_cast<long long>(r.hi), fallback);
}

// The tables of an array of tables `key` inside an item ([[surface.section]]), or none.
std::vector<const toml::table*> sub_items(Fields& f, const char* key, const char* shown) {
  std::vector<const toml::table*> out;
  const toml::node* n = f.node(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    f.fail(*n, key,
           fmt::format("expected one or more [[{}]] tables, found {}", shown, io::describe(*n)));
  for (const toml::node& e : *a) out.push_back(e.as_table());
  return out;
}

// AVL's spacing parameter, as a name or a number from -3 to 3 (sections.hpp).
std::optional<double> spacing_of(Fields& f, SpecSection section) {
  const toml::node* n = f.node("spacing");
  if (!n) return std::nullopt;
  if (const auto name = n->value<std::string>()) {
    static const std::map<std::string, double> names = {
        {"equal", 0.0}, {"cosine", 1.0}, {"sine", 2.0}, {"-sine", -2.0}};
    const auto it = names.find(*name);
    if (it != names.end()) return it->second;
  } else if (n->is_number()) {
    return f.optional_number("spacing", check(section, "spacing"));
  }
  f.fail(*n, "spacing",
         fmt::format("expected \"equal\", \"cosine\", \"sine\", \"-sine\" or AVL's Sspace, a "
                     "number from -3 to 3, found {}",
                     io::describe(*n)));
}

ControlSpec read_control(const toml::table& t, const std::string& file, const std::string& owner,
                         std::size_t index) {
  constexpr SpecSection control = SpecSection::control;
  Fields f(t, file, fmt::format("{} {}", owner, item_context(t, "control", index)));
  ControlSpec c;
  c.where = f.where();
  SourceLocation name_where;
  c.name = item_name(f, name_where);
  c.gain = f.optional_number("gain", check(control, "gain")).value_or(1.0);
  c.hinge_xc = f.optional_number("hinge_xc", check(control, "hinge_xc")).value_or(0.75);
  c.mirror_sign = f.optional_number("mirror_sign", check(control, "mirror_sign")).value_or(1.0);
  c.hinge_axis = f.optional_plain_vector("hinge_axis").value_or(Vec3::Zero());
  c.min = f.optional_quantity("min", Dimension::angle, check(control, "min"));
  c.max = f.optional_quantity("max", Dimension::angle, check(control, "max"));
  if (c.min && c.max && *c.min > *c.max)
    f.fail(fmt::format("min_deg, max_deg: expected min_deg <= max_deg, found {:g} > {:g}",
                       *c.min / units::deg, *c.max / units::deg));
  f.finish();
  return c;
}

SectionSpec read_section(const toml::table& t, const std::string& file, const std::string& owner,
                         std::size_t index, bool last) {
  constexpr SpecSection section = SpecSection::section;
  // Sections are counted from 0 in messages, as in --set surface.NAME.section.K.
  Fields f(t, file, fmt::format("{} section {}", owner, index));
  SectionSpec c;
  c.where = f.where();
  c.leading_edge = f.vector("leading_edge", Dimension::length);
  c.chord = f.quantity("chord", Dimension::length, check(section, "chord"));
  c.incidence =
      f.optional_quantity("incidence", Dimension::angle, check(section, "incidence")).value_or(0.0);
  c.airfoil = airfoil_name(f, c.airfoil_where);
  c.strips = static_cast<int>(whole(f, section, "strips", 0));
  c.spacing = spacing_of(f, section);
  // AVL ignores the last section's Nspan and Sspace; here they are an error, not ignored.
  if (last)
    for (const char* key : {"strips", "spacing"})
      if (const toml::node* n = t.get(key))
        f.fail(*n, key,
               "expected no strips or spacing on the last section: they belong to the segment "
               "that starts at a section, and the last one ends the surface");
  const std::vector<const toml::table*> controls =
      sub_items(f, "control", "surface.section.control");
  for (std::size_t k = 0; k < controls.size(); ++k)
    c.controls.push_back(read_control(*controls[k], file, f.context(), k));
  f.finish();
  return c;
}

SurfaceMassSpec read_station_mass(const toml::table& t, const std::string& file,
                                  const std::string& owner, std::size_t index) {
  constexpr SpecSection mass = SpecSection::surface_mass;
  Fields f(t, file, fmt::format("{} {}", owner, item_context(t, "mass", index)));
  SurfaceMassSpec m;
  m.where = f.where();
  SourceLocation name_where;
  m.name = item_name(f, name_where);
  m.mass = f.quantity("mass", Dimension::mass, check(mass, "mass"));
  m.station = f.quantity("station", Dimension::length, check(mass, "station"));
  m.chord_fraction =
      f.optional_number("chord_fraction", check(mass, "chord_fraction")).value_or(0.25);
  f.finish();
  return m;
}

// A sectioned surface's own keys (after its name, role and airfoil): its sections, the
// spacing, the total strips, and dihedral and incidence as edits of the sections.
void read_sectioned(Fields& f, const toml::table& t, SurfaceSpec& s) {
  constexpr SpecSection surface = SpecSection::surface;
  // The generator's geometry has no meaning here: the sections give it.
  for (const auto& [k, n] : t) {
    const std::string_view key = k.str();
    for (const char* g : {"root_", "span_", "area_", "strip_mass_", "planform"})
      if (key.rfind(g, 0) == 0)
        f.fail(n, std::string(key),
               "expected no root, span, area, planform or strip_mass on a surface made of "
               "[[surface.section]]: its sections give its geometry (and [[surface.mass]] its "
               "masses by station)");
  }
  const std::vector<const toml::table*> sections = sub_items(f, "section", "surface.section");
  for (std::size_t k = 0; k < sections.size(); ++k)
    s.sections.push_back(
        read_section(*sections[k], f.file(), f.context(), k, k + 1 == sections.size()));
  if (s.sections.size() < 2)
    f.fail(*f.node("section"), "section",
           fmt::format("expected at least two [[surface.section]] (root and tip), found {}",
                       s.sections.size()));
  s.strips = static_cast<int>(whole(f, surface, "strips", 0));
  s.spacing = spacing_of(f, surface).value_or(1.0);
  s.spacing_over_span = f.choice("spacing_over", {"segments", "span"}, "segments") == "span";
  if (s.spacing_over_span && s.strips <= 0)
    f.fail(*f.node("spacing_over"), "spacing_over",
           "expected strips (the surface's total) with spacing_over = \"span\", found none");
  // The one-number edits, as --set makes them (spec_edit.hpp).
  const auto incidence =
      f.optional_quantity("incidence", Dimension::angle, check(surface, "incidence"));
  const auto dihedral =
      f.optional_quantity("dihedral", Dimension::angle, check(surface, "dihedral"));
  // The sections' geometry is checked here, where its errors point into the file.
  check_sections(s);
  if (incidence) {
    const double shift = *incidence - s.sections.front().incidence;
    for (SectionSpec& c : s.sections) c.incidence += shift;
  }
  s.incidence = s.sections.front().incidence;
  if (dihedral) set_segment_dihedral(s, 0, *dihedral);
  s.dihedral = segment_dihedral(s, 0);
  segment_strips(s);
}

SurfaceSpec read_surface(const toml::table& t, const std::string& file, std::size_t index) {
  constexpr SpecSection surface = SpecSection::surface;
  SurfaceSpec s;
  Fields f(t, file, item_context(t, "surface", index));
  s.name = item_name(f, s.name_where);
  s.where = f.where();
  s.role = role_of(f);
  s.airfoil = airfoil_name(f, s.airfoil_where);
  const auto common = [&] {
    s.mirror = f.flag("mirror", true);
    s.opposed_pair = f.flag("opposed_pair", false);
    // AVL's COMPONENT (SurfaceSpec::component).
    s.component = static_cast<int>(f.integer("component", 1, 1000000, 0));
    s.lattice_strips = static_cast<int>(whole(f, surface, "lattice_strips", 0));
    s.lattice_chordwise = static_cast<int>(whole(f, surface, "lattice_chordwise", 0));
    s.lattice_spacing = f.choice("lattice_spacing", {"cosine", "equal"}, "cosine") == "equal"
                            ? LatticeSpacing::equal
                            : LatticeSpacing::cosine;
    const std::vector<const toml::table*> masses = sub_items(f, "mass", "surface.mass");
    for (std::size_t k = 0; k < masses.size(); ++k) {
      s.station_masses.push_back(read_station_mass(*masses[k], file, f.context(), k));
      for (std::size_t j = 0; j < k; ++j)
        if (s.station_masses[j].name == s.station_masses[k].name)
          throw InputError(
              s.station_masses[k].where,
              fmt::format("{}: mass '{}': name: expected a name not used before on "
                          "this surface, found it again (first at {})",
                          f.context(), s.station_masses[k].name, s.station_masses[j].where.str()));
    }
  };
  if (t.contains("section")) {
    read_sectioned(f, t, s);
    common();
    f.finish();
    return s;
  }
  for (const char* key : {"spacing", "spacing_over"})
    if (const toml::node* n = t.get(key))
      f.fail(*n, key,
             "expected no spacing on a surface generator (its strips are equal): spacing belongs "
             "to a surface made of [[surface.section]]");
  s.root = f.vector("root", Dimension::length);
  s.span = f.quantity("span", Dimension::length, check(surface, "span"));
  s.area = f.quantity("area", Dimension::area, check(surface, "area"));
  s.strips = static_cast<int>(whole(f, surface, "strips", 1));
  const std::string planform =
      f.choice("planform", {"rectangular", "elliptic", "triangular"}, "rectangular");
  s.planform = planform == "elliptic"     ? Planform::elliptic
               : planform == "triangular" ? Planform::triangular
                                          : Planform::rectangular;
  s.incidence =
      f.optional_quantity("incidence", Dimension::angle, check(surface, "incidence")).value_or(0.0);
  s.dihedral =
      f.optional_quantity("dihedral", Dimension::angle, check(surface, "dihedral")).value_or(0.0);
  common();
  s.strip_mass = f.optional_list("strip_mass", Dimension::mass, check(surface, "strip_mass"))
                     .value_or(std::vector<double>{});
  if (!s.strip_mass.empty() && s.strip_mass.size() != static_cast<std::size_t>(s.strips)) {
    const toml::node* list = nullptr;
    std::string key;
    for (const auto& [k, n] : t)
      if (k.str().rfind("strip_mass_", 0) == 0) list = &n, key = std::string(k.str());
    f.fail(*list, key,
           fmt::format("expected {} masses (one per strip of a side, strips = {}), found {}",
                       s.strips, s.strips, s.strip_mass.size()));
  }
  f.finish();
  return s;
}

PanelSpec read_panel(const toml::table& t, const std::string& file, std::size_t index) {
  constexpr SpecSection panel = SpecSection::panel;
  PanelSpec p;
  Fields f(t, file, item_context(t, "panel", index));
  p.name = item_name(f, p.name_where);
  p.where = f.where();
  p.role = role_of(f);
  p.airfoil = airfoil_name(f, p.airfoil_where);
  p.position = f.vector("position", Dimension::length);
  p.area = f.quantity("area", Dimension::area, check(panel, "area"));
  p.chord = f.quantity("chord", Dimension::length, check(panel, "chord"));
  p.mass = f.optional_quantity("mass", Dimension::mass, check(panel, "mass")).value_or(0.0);
  const auto incidence =
      f.optional_quantity("incidence", Dimension::angle, check(panel, "incidence"));
  const auto dihedral = f.optional_quantity("dihedral", Dimension::angle, check(panel, "dihedral"));
  if (const toml::table* axes = f.optional_table("axes")) {
    if (incidence || dihedral)
      f.fail("give the orientation either as incidence/dihedral angles or as axes, not both");
    Fields a(*axes, file, fmt::format("panel '{}' axes", p.name));
    p.explicit_axes = true;
    const auto chord = a.optional_plain_vector("chord");
    const auto normal = a.optional_plain_vector("normal");
    if (!chord || !normal) a.fail("expected both chord = [x, y, z] and normal = [x, y, z]");
    a.finish();
    const toml::node& chord_node = *axes->get("chord");
    const toml::node& normal_node = *axes->get("normal");
    // Stable norms: a direction written as [1e200, 0, 0] is still a direction.
    if (!(chord->stableNorm() > 1e-9))
      a.fail(chord_node, "chord", "expected a direction, found a zero-length vector");
    if (!(normal->stableNorm() > 1e-9))
      a.fail(normal_node, "normal", "expected a direction, found a zero-length vector");
    p.chord_axis = chord->stableNormalized();
    p.normal_axis = normal->stableNormalized();
    if (std::abs(p.chord_axis.dot(p.normal_axis)) > 1e-6)
      a.fail(normal_node, "normal",
             fmt::format("expected a direction perpendicular to the chord, found an angle of "
                         "{:.6g} deg between them",
                         std::acos(std::clamp(p.chord_axis.dot(p.normal_axis), -1.0, 1.0)) * 180.0 /
                             std::acos(-1.0)));
    // Remove the rounding-level remainder so that the axes are exactly orthonormal.
    p.normal_axis = (p.normal_axis - p.normal_axis.dot(p.chord_axis) * p.chord_axis).normalized();
  } else {
    p.incidence = incidence.value_or(0.0);
    p.dihedral = dihedral.value_or(0.0);
    panel_axes(p.incidence, p.dihedral, p.chord_axis, p.normal_axis);
  }
  f.finish();
  return p;
}

// A thrust item: its point, its direction (datum axes, +x unless given) and its thrust law's
// T0 and V0 (propulsion.hpp).
ThrustSpec read_thrust(const toml::table& t, const std::string& file, std::size_t index) {
  constexpr SpecSection thrust = SpecSection::thrust;
  Fields f(t, file, item_context(t, "thrust", index));
  ThrustSpec p;
  p.where = f.where();
  p.name = item_name(f, p.name_where);
  p.position = f.vector("position", Dimension::length);
  if (const auto d = f.optional_plain_vector("direction")) {
    // A stable norm: a direction written as [1e200, 0, 0] is still a direction.
    if (!(d->stableNorm() > 1e-9) || !d->allFinite())
      f.fail(*f.node("direction"), "direction",
             "expected a direction [x, y, z] (datum axes), found a zero-length vector");
    p.direction = d->stableNormalized();
  }
  p.static_thrust = f.quantity("static_thrust", Dimension::force, check(thrust, "static_thrust"));
  p.zero_thrust_speed =
      f.quantity("zero_thrust_speed", Dimension::velocity, check(thrust, "zero_thrust_speed"));
  f.finish();
  return p;
}

// A parasite drag item: its point and its drag area f = D/q, given as area_<unit>, or as cd
// with reference_area_<unit> (f = C_D S), not both.
DragSpec read_drag(const toml::table& t, const std::string& file, std::size_t index) {
  Fields f(t, file, item_context(t, "drag", index));
  DragSpec d;
  d.where = f.where();
  d.name = item_name(f, d.name_where);
  d.position = f.vector("position", Dimension::length);
  const std::optional<double> area =
      f.optional_quantity("area", Dimension::area, check(SpecSection::drag, "area"));
  const std::optional<double> cd =
      f.optional_number("cd", io::Range{0.0, 100.0, false, "from 0 to 100"});
  const std::optional<double> s_ref =
      f.optional_quantity("reference_area", Dimension::area, io::positive());
  // Either form, whole.
  if (area && (cd || s_ref))
    f.fail(
        "expected either area_<unit> (the drag area D/q) or cd with reference_area_<unit>, "
        "found both");
  if (!area && !(cd && s_ref))
    f.fail(
        fmt::format("expected area_<unit> (the drag area D/q, e.g. area_ft2 = 0.8) or cd "
                    "with reference_area_<unit>, found {}",
                    cd      ? "cd without reference_area"
                    : s_ref ? "reference_area without cd"
                            : "neither"));
  d.area = area ? *area : *cd * *s_ref;
  f.finish();
  return d;
}

// A body: its nose point and length, and its cross-sections along x, as stations (m aft of
// the nose) with a radius table or width and height tables (and an optional centre height
// table), or as an AVL body file scaled to its length (docs/model-format.md, "Bodies").
BodySpec read_body(const toml::table& t, const std::string& file,
                   const std::filesystem::path& base_dir, std::size_t index) {
  Fields f(t, file, item_context(t, "body", index));
  BodySpec b;
  b.where = f.where();
  b.name = item_name(f, b.name_where);
  b.nose = f.vector("nose", Dimension::length);
  b.length = f.quantity("length", Dimension::length, io::positive());
  const io::Range size = io::non_negative(), any;
  const auto bfil = f.optional_text("bfil");
  auto stations = f.optional_list("station", Dimension::length, size);
  const auto radius = f.optional_list("radius", Dimension::length, size);
  const auto width = f.optional_list("width", Dimension::length, size);
  const auto height = f.optional_list("height", Dimension::length, size);
  const auto center = f.optional_list("center_z", Dimension::length, any);
  f.finish();
  const int shapes = (bfil ? 1 : 0) + (radius ? 1 : 0) + (width || height ? 1 : 0);
  if (shapes != 1 || (bfil && (stations || center)) || (!bfil && !stations) ||
      (width.has_value() != height.has_value()))
    f.fail(
        "expected the cross-sections as exactly one of station_m with radius_m, station_m "
        "with width_m and height_m (and center_z_m), or bfil = \"BODY.dat\" (an AVL body file)");
  if (bfil) {
    // The file's outline scaled so that its length is the body's (the same factor on its
    // diameters and centre line, so its shape is kept); its y up is our z down.
    const BodyProfile p = read_body_file(base_dir / *bfil, f.where(*f.node("bfil")));
    const double scale = b.length / p.x.back();
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      b.stations.push_back(scale * p.x[i]);
      b.width.push_back(scale * p.diameter[i]);
      b.height.push_back(scale * p.diameter[i]);
      b.center_z.push_back(-scale * (p.center[i] - p.center.front()));
    }
    b.stations.back() = b.length;
    return b;
  }
  b.stations = *stations;
  b.width = radius ? *radius : *width;
  b.height = radius ? *radius : *height;
  if (radius)
    for (std::size_t i = 0; i < b.width.size(); ++i) b.width[i] = b.height[i] = 2.0 * (*radius)[i];
  b.center_z = center.value_or(std::vector<double>{});
  return b;
}

}  // namespace

AirframeSpec parse_model(std::string_view text, const std::string& file_label,
                         const std::filesystem::path& base_dir) {
  const toml::table root = parse_toml(text, file_label);
  // Each airfoil table or polar file is read once, before the items are (a missing file is
  // reported first); items that name the same file share its table. Keyed by the key and the
  // file's name: "file:x.csv", "polar:x.txt".
  std::map<std::string, std::shared_ptr<const AirfoilTable>> tables;
  if (const toml::array* airfoils = root.get_as<toml::array>("airfoil")) {
    for (std::size_t index = 0; index < airfoils->size(); ++index) {
      const toml::table* t = airfoils->get(index)->as_table();
      if (!t) continue;  // reported below
      for (const char* key : {"file", "polar"}) {
        const toml::node* file = t->get(key);
        if (!file || !file->is_string()) continue;  // reported below
        const std::string rel = *file->value<std::string>();
        const std::string id = fmt::format("{}:{}", key, rel);
        if (tables.count(id)) continue;
        const std::filesystem::path path = base_dir / rel;
        std::error_code ec;
        const auto name = t->get_as<std::string>("name");
        const bool polar = std::string_view(key) == "polar";
        if (!std::filesystem::is_regular_file(path, ec))
          throw InputError(
              io::location_of(file->source(), file_label),
              fmt::format(
                  "{}: {}: expected {}, found {} at '{}'", item_context(*t, "airfoil", index), key,
                  polar ? "an XFOIL polar file" : "an airfoil table file",
                  std::filesystem::is_directory(path, ec) ? "a folder" : "no file", path.string()));
        const std::string table_name = name ? name->get() : rel;
        if (!polar) {
          tables[id] = std::make_shared<const AirfoilTable>(read_airfoil_file(path, table_name));
          continue;
        }
        // One polar, at one Reynolds and Mach number, extended to the whole circle
        // (airfoil_polar.hpp); the section data do not vary with a strip's own Re.
        const XfoilPolar x = read_xfoil_polar(path);
        try {
          tables[id] = std::make_shared<const AirfoilTable>(extended_polar(table_name, x.polar));
        } catch (const InputError& e) {
          throw InputError({path.string()}, e.what());
        }
      }
    }
  }

  AirframeSpec spec;
  spec.where = {file_label};
  Fields top(root, file_label, "model file");
  if (const toml::table* model = top.optional_table("model")) {
    Fields m(*model, file_label, "[model]");
    spec.name = m.optional_text("name").value_or("");
    spec.description = m.optional_text("description").value_or("");
    spec.aerodynamics = *aero_model_named(
        m.choice("aerodynamics", {"strip", "vortex-lattice", "lifting-line"}, "vortex-lattice"));
    // A drag area along the flight path at the CG (AVL's CDp Sref).
    spec.profile_drag_area =
        m.optional_quantity("profile_drag_area", Dimension::area, io::non_negative()).value_or(0.0);
    // geometry_only: a model that may lack masses (an AVL geometry imported without its mass
    // file): shown with a nominal mass, refused by every flight (AirframeSpec::no_mass).
    if (m.flag("geometry_only", false))
      spec.no_mass = fmt::format(
          "{} is geometry only ([model] geometry_only = true): expected [[mass]] items to fly "
          "it (info, draw and view work without them)",
          file_label);
    // The coefficients' reference quantities (AVL's Sref, Cref, Bref); unset: the wing's.
    spec.reference.where = m.where();
    spec.reference.area = m.optional_quantity("reference_area", Dimension::area, io::positive());
    spec.reference.chord =
        m.optional_quantity("reference_chord", Dimension::length, io::positive());
    spec.reference.span = m.optional_quantity("reference_span", Dimension::length, io::positive());
    // Absent: the aerodynamics model's default (spec.hpp, apparent_mass_on()).
    if (model->contains("apparent_mass")) spec.apparent_mass = m.flag("apparent_mass", false);
    m.finish();
  }
  if (spec.name.empty()) spec.name = std::filesystem::path(file_label).stem().string();
  if (const toml::table* env = top.optional_table("environment")) {
    Fields e(*env, file_label, "[environment]");
    spec.environment.where = e.where();
    spec.environment.gravity =
        e.optional_quantity("gravity", Dimension::acceleration, io::positive());
    spec.environment.density = e.optional_quantity("density", Dimension::density, io::positive());
    e.finish();
  }

  for (const toml::table* t : items_of(top, "airfoil")) {
    Fields f(*t, file_label, item_context(*t, "airfoil", spec.airfoils.size()));
    AirfoilSpec a;
    a.where = f.where();
    a.name = item_name(f, a.name_where);
    // The section's data: a table file, an XFOIL polar, or a NACA 4-digit designation.
    const std::optional<std::string> file = f.optional_text("file");
    const std::optional<std::string> polar = f.optional_text("polar");
    const std::optional<std::string> naca = f.optional_text("naca");
    // cd0: the table's drag with its minimum moved to this value (the profile drag, e.g. of
    // a rougher or cleaner wing), the same shift at every angle; absent: the table as it is.
    const std::optional<double> cd0 = f.optional_number("cd0", check(SpecSection::airfoil, "cd0"));
    const int given = (file ? 1 : 0) + (polar ? 1 : 0) + (naca ? 1 : 0);
    if (given != 1) f.finish();  // a misspelt key first: "nacca" is not "no section data"
    if (given != 1)
      f.fail(
          fmt::format("expected exactly one of file = \"TABLE.csv\", polar = \"XFOIL.txt\" "
                      "or naca = \"2412\", found {}",
                      given == 0 ? std::string("none") : fmt::format("{} of them", given)));
    if (naca) {
      try {
        const NacaSection section = naca_four_digit(*naca);
        a.table = std::make_shared<const AirfoilTable>(naca_table(a.name, section));
      } catch (const InputError& e) {
        f.fail(*f.node("naca"), "naca", e.what());
      }
    } else {
      const std::string id = file ? "file:" + *file : "polar:" + *polar;
      a.table = tables.at(id);
    }
    f.finish();
    if (cd0) a.table = std::make_shared<const AirfoilTable>(with_minimum_drag(*a.table, *cd0));
    spec.airfoils.push_back(std::move(a));
  }
  for (const toml::table* t : items_of(top, "mass"))
    spec.masses.push_back(read_mass(*t, file_label, spec.masses.size()));
  for (const toml::table* t : items_of(top, "surface"))
    spec.surfaces.push_back(read_surface(*t, file_label, spec.surfaces.size()));
  for (const toml::table* t : items_of(top, "panel"))
    spec.panels.push_back(read_panel(*t, file_label, spec.panels.size()));
  for (const toml::table* t : items_of(top, "thrust"))
    spec.thrusts.push_back(read_thrust(*t, file_label, spec.thrusts.size()));
  for (const toml::table* t : items_of(top, "drag"))
    spec.drags.push_back(read_drag(*t, file_label, spec.drags.size()));
  for (const toml::table* t : items_of(top, "body"))
    spec.bodies.push_back(read_body(*t, file_label, base_dir, spec.bodies.size()));
  top.finish();
  return spec;
}

AirframeSpec read_model(const std::filesystem::path& path) {
  // An AVL geometry file, with the mass file beside it (io/avl/avl_model.hpp).
  // Every reader's spec within the model format's limits (io/limits.hpp).
  AirframeSpec spec = is_avl_file(path)
                          ? read_avl_model(path).spec
                          : parse_model(read_text_file(path), path.string(), path.parent_path());
  check_model_limits(spec);
  return spec;
}

Airframe load_airframe(const std::filesystem::path& path, const std::vector<Override>& overrides) {
  const AirframeSpec spec = read_model(path);
  return compile(edited(spec, resolve_overrides(spec, overrides)));
}

}  // namespace airplane
