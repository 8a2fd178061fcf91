#include "airplane/model/spec_edit.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "airplane/core/units.hpp"
#include "airplane/model/mass.hpp"
#include "airplane/model/sections.hpp"

namespace airplane {

const char* to_string(SpecSection s) {
  switch (s) {
    case SpecSection::airfoil:
      return "airfoil";
    case SpecSection::mass:
      return "mass";
    case SpecSection::surface:
      return "surface";
    case SpecSection::panel:
      return "panel";
    case SpecSection::section:
      return "section";
    case SpecSection::control:
      return "control";
    case SpecSection::surface_mass:
      return "surface mass";
    case SpecSection::thrust:
      return "thrust";
    case SpecSection::drag:
      return "drag";
    case SpecSection::body:
      return "body";
    case SpecSection::model:
      return "model";
    case SpecSection::environment:
      return "environment";
  }
  return "?";
}

const char* to_string(SpecField f) {
  switch (f) {
    case SpecField::cd0:
      return "cd0";
    case SpecField::mass:
      return "mass";
    case SpecField::position:
      return "position";
    case SpecField::root:
      return "root";
    case SpecField::span:
      return "span";
    case SpecField::area:
      return "area";
    case SpecField::strips:
      return "strips";
    case SpecField::lattice_strips:
      return "lattice_strips";
    case SpecField::lattice_chordwise:
      return "lattice_chordwise";
    case SpecField::incidence:
      return "incidence";
    case SpecField::dihedral:
      return "dihedral";
    case SpecField::strip_mass:
      return "strip_mass";
    case SpecField::chord:
      return "chord";
    case SpecField::inertia:
      return "inertia";
    case SpecField::leading_edge:
      return "leading_edge";
    case SpecField::spacing:
      return "spacing";
    case SpecField::gain:
      return "gain";
    case SpecField::hinge_xc:
      return "hinge_xc";
    case SpecField::mirror_sign:
      return "mirror_sign";
    case SpecField::control_min:
      return "min";
    case SpecField::control_max:
      return "max";
    case SpecField::station:
      return "station";
    case SpecField::chord_fraction:
      return "chord_fraction";
    case SpecField::static_thrust:
      return "static_thrust";
    case SpecField::zero_thrust_speed:
      return "zero_thrust_speed";
    case SpecField::reference_area:
      return "reference_area";
    case SpecField::reference_chord:
      return "reference_chord";
    case SpecField::reference_span:
      return "reference_span";
    case SpecField::profile_drag_area:
      return "profile_drag_area";
    case SpecField::nose:
      return "nose";
    case SpecField::length:
      return "length";
    case SpecField::gravity:
      return "gravity";
    case SpecField::density:
      return "density";
  }
  return "?";
}

namespace {

[[noreturn]] void not_a_number(const SpecEdit& e, const std::string& why) {
  throw InputError(e.origin, fmt::format("{} #{} {}: {}", to_string(e.section), e.item + 1,
                                         to_string(e.field), why));
}

template <class T>
T& item_of(std::vector<T>& items, const SpecEdit& e) {
  if (e.item >= items.size())
    not_a_number(e, fmt::format("the model has {} {} items", items.size(), to_string(e.section)));
  return items[e.item];
}

// A scalar field: the edit must not name a component.
double& scalar(double& field, const SpecEdit& e) {
  if (e.component != -1) not_a_number(e, "not a vector or list");
  return field;
}

double& element(Vec3& v, const SpecEdit& e) {
  if (e.component < 0 || e.component > 2) not_a_number(e, "expected a component 0, 1 or 2");
  return v(e.component);
}

void apply_airfoil(AirfoilSpec& a, const SpecEdit& e) {
  if (e.field != SpecField::cd0) not_a_number(e, "not a field of an airfoil");
  if (e.component != -1) not_a_number(e, "not a vector or list");
  // The drag with its minimum moved to cd0, the same shift at every angle (airfoil.hpp): a
  // shift of the table at hand is the shift of the file's table, to rounding.
  a.table = std::make_shared<const AirfoilTable>(with_minimum_drag(*a.table, e.value));
}

void apply_mass(PointMassSpec& m, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::mass:
      scalar(m.mass, e) = e.value;
      return;
    case SpecField::position:
      element(m.position, e) = e.value;
      return;
    case SpecField::inertia: {
      // One of the six numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (mass.hpp); the tensor is made
      // again from all six, and remembers the edit as where it was last given, so that
      // compile() names the --set when the edited tensor is not physical.
      if (e.component < 0 || e.component > 5)
        not_a_number(e, "expected a component 0 ... 5 (Ixx, Iyy, Izz, Ixy, Ixz, Iyz)");
      InertiaComponents c = inertia_components(m.inertia);
      c[static_cast<std::size_t>(e.component)] = e.value;
      m.inertia = inertia_tensor(c);
      m.inertia_where = e.origin;
      return;
    }
    default:
      not_a_number(e, "not a field of a mass");
  }
}

// A sectioned surface's area (m^2: both sides when mirrored, one copy of an opposed pair, as
// compile() reports it) and span (m: tip to tip when mirrored, else root to tip).
double sectioned_area(const SurfaceSpec& s) {
  double side = 0.0;
  for (const SectionStrip& st : section_strips(s)) side += st.area;
  return s.mirror ? 2.0 * side : side;
}
double sectioned_span(const SurfaceSpec& s) {
  double side = 0.0;
  for (double d : segment_spans(s)) side += d;
  return s.mirror ? 2.0 * side : side;
}

// Scales a sectioned surface by k about its root section's leading edge: every section's
// offset from it and every chord (so aspect ratio, taper, sweep, dihedral breaks and twist
// stay), and the stations of its masses with them (the masses themselves stay).
void scale_sections(SurfaceSpec& s, double k) {
  const Vec3 root = s.sections.front().leading_edge;
  for (SectionSpec& c : s.sections) {
    c.leading_edge = root + k * (c.leading_edge - root);
    c.chord *= k;
  }
  for (SurfaceMassSpec& m : s.station_masses) m.station *= k;
}

// An edit of a sectioned surface as a whole: its dihedral turns the sections outboard of the
// root (sections.hpp), its incidence moves every section's by the same amount; its area and
// span scale the sections about the root keeping the shape (by sqrt(A'/A) and b'/b), and its
// root (the root section's quarter-chord point, as a generator's) moves every section alike.
void apply_sectioned(SurfaceSpec& s, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::dihedral:
      scalar(s.dihedral, e) = e.value;
      set_segment_dihedral(s, 0, e.value);
      return;
    case SpecField::incidence: {
      scalar(s.incidence, e) = e.value;
      const double shift = e.value - s.sections.front().incidence;
      for (SectionSpec& c : s.sections) c.incidence += shift;
      return;
    }
    case SpecField::area:
    case SpecField::span: {
      const bool area = e.field == SpecField::area;
      const double now = area ? sectioned_area(s) : sectioned_span(s);
      scalar(area ? s.area : s.span, e) = e.value;
      if (!(now > 0.0) || !(e.value > 0.0))
        not_a_number(e, fmt::format("expected a surface with an {0} and a new {0} > 0 to scale "
                                    "'{1}' to",
                                    area ? "area" : "span", s.name));
      scale_sections(s, area ? std::sqrt(e.value / now) : e.value / now);
      return;
    }
    case SpecField::root: {
      double& target = element(s.root, e);
      target = e.value;
      const double shift = e.value - section_point(s, 0, 0.0).quarter_chord(e.component);
      for (SectionSpec& c : s.sections) c.leading_edge(e.component) += shift;
      return;
    }
    case SpecField::strip_mass:
      not_a_number(e, fmt::format("surface '{}' is made of sections: its masses are "
                                  "[[surface.mass]] by station, not strip masses",
                                  s.name));
    default:
      return;
  }
}

void apply_section(SurfaceSpec& s, const SpecEdit& e) {
  if (e.section_index < 0 || static_cast<std::size_t>(e.section_index) >= s.sections.size())
    not_a_number(e, fmt::format("expected a section from 0 to {} of surface '{}'",
                                static_cast<long>(s.sections.size()) - 1, s.name));
  const std::size_t k = static_cast<std::size_t>(e.section_index);
  SectionSpec& c = s.sections[k];
  switch (e.field) {
    case SpecField::leading_edge:
      element(c.leading_edge, e) = e.value;
      return;
    case SpecField::chord:
      scalar(c.chord, e) = e.value;
      return;
    case SpecField::incidence:
      scalar(c.incidence, e) = e.value;
      return;
    case SpecField::spacing:
      if (e.component != -1) not_a_number(e, "not a vector or list");
      c.spacing = e.value;
      return;
    case SpecField::strips:
      if (e.component != -1) not_a_number(e, "not a vector or list");
      if (!(e.value >= 1.0 && e.value <= 10000.0 && e.value == std::floor(e.value)))
        not_a_number(e, fmt::format("expected a whole number from 1 to 10000, found {}", e.value));
      c.strips = static_cast<int>(e.value);
      return;
    case SpecField::dihedral:
      if (e.component != -1) not_a_number(e, "not a vector or list");
      if (k + 1 >= s.sections.size())
        not_a_number(e, fmt::format("expected a section that starts a segment (0 to {}): the "
                                    "last section has no dihedral outboard of it",
                                    s.sections.size() - 2));
      set_segment_dihedral(s, k, e.value);
      if (k == 0) s.dihedral = e.value;
      return;
    default:
      not_a_number(e, "not a field of a section");
  }
}

void apply_surface(SurfaceSpec& s, const SpecEdit& e) {
  if (s.sectioned() && (e.field == SpecField::dihedral || e.field == SpecField::incidence ||
                        e.field == SpecField::root || e.field == SpecField::span ||
                        e.field == SpecField::area || e.field == SpecField::strip_mass)) {
    apply_sectioned(s, e);
    return;
  }
  switch (e.field) {
    case SpecField::root:
      element(s.root, e) = e.value;
      return;
    case SpecField::span:
      scalar(s.span, e) = e.value;
      return;
    case SpecField::area:
      scalar(s.area, e) = e.value;
      return;
    case SpecField::incidence:
      scalar(s.incidence, e) = e.value;
      return;
    case SpecField::dihedral:
      scalar(s.dihedral, e) = e.value;
      return;
    case SpecField::strips:
      if (e.component != -1) not_a_number(e, "not a vector or list");
      if (!(e.value >= 1.0 && e.value <= 10000.0 && e.value == std::floor(e.value)))
        not_a_number(e, fmt::format("expected a whole number from 1 to 10000, found {}", e.value));
      s.strips = static_cast<int>(e.value);
      return;
    case SpecField::lattice_strips:
    case SpecField::lattice_chordwise: {
      if (e.component != -1) not_a_number(e, "not a vector or list");
      const double most = e.field == SpecField::lattice_strips ? 200.0 : 50.0;
      if (!(e.value >= 1.0 && e.value <= most && e.value == std::floor(e.value)))
        not_a_number(e,
                     fmt::format("expected a whole number from 1 to {}, found {}", most, e.value));
      (e.field == SpecField::lattice_strips ? s.lattice_strips : s.lattice_chordwise) =
          static_cast<int>(e.value);
      return;
    }
    case SpecField::spacing:
      scalar(s.spacing, e) = e.value;
      return;
    case SpecField::strip_mass:
      if (e.component < 0 || static_cast<std::size_t>(e.component) >= s.strip_mass.size())
        not_a_number(e, fmt::format("expected a strip from 0 to {}", s.strip_mass.size()));
      s.strip_mass[static_cast<std::size_t>(e.component)] = e.value;
      return;
    default:
      not_a_number(e, "not a field of a surface");
  }
}

void apply_panel(PanelSpec& p, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::position:
      element(p.position, e) = e.value;
      return;
    case SpecField::area:
      scalar(p.area, e) = e.value;
      return;
    case SpecField::chord:
      scalar(p.chord, e) = e.value;
      return;
    case SpecField::mass:
      scalar(p.mass, e) = e.value;
      return;
    case SpecField::incidence:
    case SpecField::dihedral:
      if (p.explicit_axes) not_a_number(e, "the panel's axes are given as vectors, not as angles");
      scalar(e.field == SpecField::incidence ? p.incidence : p.dihedral, e) = e.value;
      panel_axes(p.incidence, p.dihedral, p.chord_axis, p.normal_axis);
      return;
    default:
      not_a_number(e, "not a field of a panel");
  }
}

void apply_thrust(ThrustSpec& t, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::position:
      element(t.position, e) = e.value;
      return;
    case SpecField::static_thrust:
      scalar(t.static_thrust, e) = e.value;
      return;
    case SpecField::zero_thrust_speed:
      scalar(t.zero_thrust_speed, e) = e.value;
      return;
    default:
      not_a_number(e, "not a field of a thrust item");
  }
}

void apply_drag(DragSpec& d, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::position:
      element(d.position, e) = e.value;
      return;
    case SpecField::area:
      scalar(d.area, e) = e.value;
      return;
    default:
      not_a_number(e, "not a field of a drag item");
  }
}

// A body's nose point moves the whole body; its length scales every station (the
// cross-sections and their centre line kept, so the body stretches along its axis).
void apply_body(BodySpec& b, const SpecEdit& e) {
  switch (e.field) {
    case SpecField::nose:
      element(b.nose, e) = e.value;
      return;
    case SpecField::length: {
      const double old = b.length;
      scalar(b.length, e) = e.value;
      for (double& x : b.stations) x *= e.value / old;
      return;
    }
    default:
      not_a_number(e, "not a field of a body");
  }
}

// The model's reference quantities and its environment: optional numbers, set by the edit.
void apply_model(AirframeSpec& spec, const SpecEdit& e) {
  if (e.component != -1) not_a_number(e, "not a vector or list");
  switch (e.field) {
    case SpecField::reference_area:
      spec.reference.area = e.value;
      return;
    case SpecField::reference_chord:
      spec.reference.chord = e.value;
      return;
    case SpecField::reference_span:
      spec.reference.span = e.value;
      return;
    case SpecField::profile_drag_area:
      spec.profile_drag_area = e.value;
      return;
    default:
      not_a_number(e, "not a field of [model]");
  }
}

void apply_environment(EnvironmentSpec& env, const SpecEdit& e) {
  if (e.component != -1) not_a_number(e, "not a vector or list");
  switch (e.field) {
    case SpecField::gravity:
      env.gravity = e.value;
      return;
    case SpecField::density:
      env.density = e.value;
      return;
    default:
      not_a_number(e, "not a field of [environment]");
  }
}

}  // namespace

void apply(AirframeSpec& spec, const SpecEdit& e) {
  switch (e.section) {
    case SpecSection::airfoil:
      apply_airfoil(item_of(spec.airfoils, e), e);
      return;
    case SpecSection::mass:
      apply_mass(item_of(spec.masses, e), e);
      return;
    case SpecSection::surface:
      apply_surface(item_of(spec.surfaces, e), e);
      return;
    case SpecSection::panel:
      apply_panel(item_of(spec.panels, e), e);
      return;
    case SpecSection::section:
      apply_section(item_of(spec.surfaces, e), e);
      return;
    case SpecSection::thrust:
      apply_thrust(item_of(spec.thrusts, e), e);
      return;
    case SpecSection::drag:
      apply_drag(item_of(spec.drags, e), e);
      return;
    case SpecSection::body:
      apply_body(item_of(spec.bodies, e), e);
      return;
    case SpecSection::model:
      apply_model(spec, e);
      return;
    case SpecSection::environment:
      apply_environment(spec.environment, e);
      return;
    case SpecSection::control:
    case SpecSection::surface_mass:
      not_a_number(e, "not a section an edit addresses");
  }
}

namespace {

double component_of(const Vec3& v, int k) { return k >= 0 && k <= 2 ? v(k) : NAN; }

double surface_value(const SurfaceSpec& s, const SpecEdit& e) {
  const bool sec = s.sectioned();
  switch (e.field) {
    case SpecField::root:
      return component_of(sec ? section_point(s, 0, 0.0).quarter_chord : s.root, e.component);
    case SpecField::span:
      return sec ? sectioned_span(s) : s.span;
    case SpecField::area:
      return sec ? sectioned_area(s) : s.area;
    case SpecField::incidence:
      return sec ? s.sections.front().incidence : s.incidence;
    case SpecField::dihedral:
      return sec ? segment_dihedral(s, 0) : s.dihedral;
    default:
      return NAN;
  }
}

}  // namespace

double spec_value(const AirframeSpec& spec, const SpecEdit& e) {
  const auto in = [&](const auto& items) { return e.item < items.size(); };
  switch (e.section) {
    case SpecSection::surface:
      return in(spec.surfaces) ? surface_value(spec.surfaces[e.item], e) : NAN;
    case SpecSection::section: {
      if (!in(spec.surfaces) || e.section_index < 0) return NAN;
      const SurfaceSpec& s = spec.surfaces[e.item];
      const auto k = static_cast<std::size_t>(e.section_index);
      if (k >= s.sections.size()) return NAN;
      if (e.field == SpecField::leading_edge)
        return component_of(s.sections[k].leading_edge, e.component);
      if (e.field == SpecField::chord) return s.sections[k].chord;
      if (e.field == SpecField::incidence) return s.sections[k].incidence;
      return NAN;
    }
    case SpecSection::mass:
      if (!in(spec.masses)) return NAN;
      if (e.field == SpecField::mass) return spec.masses[e.item].mass;
      if (e.field == SpecField::position)
        return component_of(spec.masses[e.item].position, e.component);
      return NAN;
    case SpecSection::panel:
      if (!in(spec.panels)) return NAN;
      if (e.field == SpecField::area) return spec.panels[e.item].area;
      if (e.field == SpecField::chord) return spec.panels[e.item].chord;
      if (e.field == SpecField::mass) return spec.panels[e.item].mass;
      if (e.field == SpecField::position)
        return component_of(spec.panels[e.item].position, e.component);
      return NAN;
    case SpecSection::thrust:
      if (!in(spec.thrusts)) return NAN;
      if (e.field == SpecField::static_thrust) return spec.thrusts[e.item].static_thrust;
      if (e.field == SpecField::zero_thrust_speed) return spec.thrusts[e.item].zero_thrust_speed;
      if (e.field == SpecField::position)
        return component_of(spec.thrusts[e.item].position, e.component);
      return NAN;
    case SpecSection::drag:
      if (!in(spec.drags)) return NAN;
      if (e.field == SpecField::area) return spec.drags[e.item].area;
      if (e.field == SpecField::position)
        return component_of(spec.drags[e.item].position, e.component);
      return NAN;
    case SpecSection::body:
      if (!in(spec.bodies)) return NAN;
      if (e.field == SpecField::length) return spec.bodies[e.item].length;
      if (e.field == SpecField::nose) return component_of(spec.bodies[e.item].nose, e.component);
      return NAN;
    default:
      return NAN;
  }
}

AirframeSpec edited(AirframeSpec spec, const std::vector<SpecEdit>& edits) {
  for (const SpecEdit& e : edits) apply(spec, e);
  return spec;
}

std::vector<std::size_t> wing_surfaces(const AirframeSpec& spec) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < spec.surfaces.size(); ++i)
    if (spec.surfaces[i].role == SurfaceRole::wing) out.push_back(i);
  return out;
}

std::vector<SpecEdit> dihedral_edits(const AirframeSpec& spec, double dihedral,
                                     const SourceLocation& origin) {
  const std::vector<std::size_t> wings = wing_surfaces(spec);
  if (wings.empty())
    throw InputError(origin, fmt::format("the model {} has no [[surface]] with role = \"wing\" "
                                         "whose dihedral could be set",
                                         spec.where.file.empty() ? spec.name : spec.where.file));
  // The model file's check of a dihedral (io/overrides.hpp): within +-90 deg.
  if (!(std::abs(dihedral) <= 90.0 * units::deg))
    throw InputError(origin, fmt::format("expected a dihedral within +-90 deg, found {} deg",
                                         dihedral / units::deg));
  std::vector<SpecEdit> out;
  for (std::size_t w : wings)
    out.push_back({SpecSection::surface, w, SpecField::dihedral, -1, dihedral, origin});
  return out;
}

AirframeSpec with_dihedral(AirframeSpec spec, double dihedral, const SourceLocation& origin) {
  for (const SpecEdit& e : dihedral_edits(spec, dihedral, origin)) apply(spec, e);
  return spec;
}

}  // namespace airplane
