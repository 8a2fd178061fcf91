#include "airplane/aero/airframe.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "airplane/aero/aero.hpp"
#include "airplane/aero/body.hpp"
#include "airplane/aero/profile_drag.hpp"
#include "airplane/core/units.hpp"
#include "airplane/model/sections.hpp"
#include "panel_arrays.hpp"

namespace airplane {

namespace {

// One strip of a generator, before mirroring: area and spanwise c.p. as a fraction eta of
// the half span.
struct Strip {
  double area;
  double eta_cp;
};

// Integrals of the chord shape g(eta) (c = c0 g) over [0, eta]: F = int g, G = int g eta.
struct ShapeIntegrals {
  double F;
  double G;
};

ShapeIntegrals shape_integrals(Planform p, double eta) {
  switch (p) {
    case Planform::rectangular:
      return {eta, 0.5 * eta * eta};
    case Planform::elliptic: {
      // g = sqrt(1 - eta^2): F = (eta sqrt(1-eta^2) + asin eta)/2, G = -(1-eta^2)^(3/2)/3.
      const double s = std::sqrt(std::max(0.0, 1.0 - eta * eta));
      return {0.5 * (eta * s + std::asin(std::min(eta, 1.0))), -s * s * s / 3.0};
    }
    case Planform::triangular:
      // g = 1 - eta: F = eta - eta^2/2, G = eta^2/2 - eta^3/3.
      return {eta - 0.5 * eta * eta, 0.5 * eta * eta - eta * eta * eta / 3.0};
  }
  return {eta, 0.5 * eta * eta};
}

// The mean aerodynamic chord int c^2 dy / int c dy of a generator's planform (c = c0 g(eta),
// eta = y / half span): rectangular c0; elliptic (8 / 3 pi) c0 with c0 = 4 S / (pi b);
// triangular (2/3) c0 with c0 = 2 S / b (int g^2 = 1, 2/3, 1/3 over int g = 1, pi/4, 1/2).
double generator_mean_chord(Planform p, double half_area, double half_span) {
  switch (p) {
    case Planform::rectangular:
      return half_area / half_span;
    case Planform::elliptic:
      return 8.0 / (3.0 * std::numbers::pi) * (4.0 * half_area / (std::numbers::pi * half_span));
    case Planform::triangular:
      return 2.0 / 3.0 * (2.0 * half_area / half_span);
  }
  return half_area / half_span;
}

// The same of a sectioned surface, whose chord is linear along each segment's span w from c_a
// to c_b: int c^2 dy = w (c_a^2 + c_a c_b + c_b^2) / 3, over its area of one side. Of one chord
// throughout, S / b itself (the same number to the last bit as the reference chord had before
// it was the MAC).
double sectioned_mean_chord(const SurfaceSpec& s, const std::vector<double>& spans,
                            double side_area, double side_span) {
  const bool constant =
      std::all_of(s.sections.begin(), s.sections.end(),
                  [&](const SectionSpec& c) { return c.chord == s.sections.front().chord; });
  if (constant && side_span > 0.0) return side_area / side_span;
  double moment = 0.0;
  for (std::size_t k = 0; k + 1 < s.sections.size() && k < spans.size(); ++k) {
    const double a = s.sections[k].chord, b = s.sections[k + 1].chord;
    moment += spans[k] * (a * a + a * b + b * b) / 3.0;
  }
  return side_area > 0.0 ? moment / side_area : 0.0;
}

// Cuts one half of a surface into n strips of equal width: strip j spans
// eta in [j/n, (j+1)/n]; its area is the exact integral of the chord over it and its c.p.
// sits at the strip's area centroid.
std::vector<Strip> strips_of(Planform p, double half_area, int n) {
  const ShapeIntegrals whole0 = shape_integrals(p, 0.0), whole1 = shape_integrals(p, 1.0);
  const double total = whole1.F - whole0.F;
  std::vector<Strip> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const ShapeIntegrals a = shape_integrals(p, static_cast<double>(j) / n);
    const ShapeIntegrals b = shape_integrals(p, static_cast<double>(j + 1) / n);
    const double dF = b.F - a.F;
    out.push_back({half_area * dF / total, (b.G - a.G) / dF});
  }
  return out;
}

Vec3 mirrored(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

// The more precise of two positions: `exact` when it is known, else `fallback`.
const SourceLocation& best(const SourceLocation& exact, const SourceLocation& fallback) {
  return exact.file.empty() ? fallback : exact;
}

// A name and where it was written, for the uniqueness check.
struct NameAt {
  std::string name;
  SourceLocation where;
};

template <class Item>
std::vector<NameAt> names_of(const std::vector<Item>& items) {
  std::vector<NameAt> out;
  for (const Item& it : items) out.push_back({it.name, best(it.name_where, it.where)});
  return out;
}

void check_unique(const std::vector<NameAt>& items, const char* kind) {
  std::map<std::string, const NameAt*> seen;
  for (const NameAt& it : items) {
    auto [pos, inserted] = seen.emplace(it.name, &it);
    if (!inserted)
      throw InputError(it.where, fmt::format("{} '{}': name: expected a name not used before, "
                                             "found '{}' again (first at {})",
                                             kind, it.name, it.name, pos->second->where.str()));
  }
}

// The spec's names checked: each kind unique; surfaces and explicit panels share one
// namespace, since both become surfaces.
void check_names(const AirframeSpec& spec) {
  check_unique(names_of(spec.airfoils), "airfoil");
  check_unique(names_of(spec.masses), "mass");
  std::vector<NameAt> names = names_of(spec.surfaces);
  for (NameAt& p : names_of(spec.panels)) names.push_back(std::move(p));
  check_unique(names, "surface or panel");
  check_unique(names_of(spec.thrusts), "thrust");
}

// The spec's airfoils by name, resolved to indices into Airframe::airfoils.
class AirfoilIndex {
 public:
  explicit AirfoilIndex(const AirframeSpec& spec) : spec_(spec) {
    for (std::size_t i = 0; i < spec.airfoils.size(); ++i)
      index_[spec.airfoils[i].name] = static_cast<int>(i);
  }

  // The index of airfoil `name` of item `owner`, written at `where`; an empty name means the
  // model's only airfoil.
  int resolve(const std::string& name, const SourceLocation& where,
              const std::string& owner) const {
    if (name.empty()) {
      if (spec_.airfoils.size() == 1) return 0;
      throw InputError(where, fmt::format("{}: missing key 'airfoil': expected the name of one "
                                          "of the model's {} airfoils",
                                          owner, spec_.airfoils.size()));
    }
    const auto it = index_.find(name);
    if (it == index_.end()) {
      std::string known;
      for (const auto& a : spec_.airfoils) known += (known.empty() ? "" : ", ") + a.name;
      throw InputError(where, fmt::format("{}: airfoil: expected the name of an [[airfoil]] "
                                          "(defined: {}), found '{}'",
                                          owner, known.empty() ? "none" : known, name));
    }
    return it->second;
  }

 private:
  const AirframeSpec& spec_;
  std::map<std::string, int> index_;
};

// What compile() builds in the spec's datum axes before the CG is known: the airframe's
// panels and surfaces, its point masses, and per surface where it was written and what it
// is called (for messages).
struct Geometry {
  Airframe& af;
  std::vector<PointMass> masses;
  std::vector<std::pair<SourceLocation, std::string>> surface_where;
  // Per surface, its share of a wing's span tip to tip: a mirrored generator's span as
  // written; a generator that is not mirrored is the right half of a wing, so twice its
  // root-to-tip span (eta = 2 y / b of eq. 24 then runs from 0 at its root to 1 at its tip);
  // an explicit panel its area over its chord (a wing of explicit panels lists both sides).
  std::vector<double> span_shares;
  // Per surface, its mean aerodynamic chord int c^2 dy / int c dy, m (of the planform as
  // specified: a generator's chord law, a sectioned surface's linear segments, an explicit
  // panel's chord).
  std::vector<double> mean_chords;
  // Control names to indices (Airframe::controls).
  std::map<std::string, int> control_index;

  int control(const std::string& name) {
    const auto [it, inserted] = control_index.emplace(name, static_cast<int>(af.controls.size()));
    if (inserted) af.controls.push_back(name);
    return it->second;
  }

  void add_panel(const Vec3& r, const Vec3& e_c, const Vec3& n, double area, double chord,
                 int airfoil, int surface, double station) {
    af.panels.push_back({r, e_c, n, e_c.cross(n), area, chord, airfoil, surface, station});
  }
  void add_mass(double mass, const Vec3& r, std::string name, const Mat3& inertia = Mat3::Zero()) {
    masses.push_back({mass, r, inertia});
    af.mass_names.push_back(std::move(name));
  }
};

// A surface generator as strips of equal width, each one panel (two for an opposed pair),
// on both sides when mirrored, with the strip masses at the strips' c.p.
void expand_surface(const SurfaceSpec& s, const AirfoilIndex& airfoils, Geometry& g) {
  const std::string owner = fmt::format("surface '{}'", s.name);
  const int airfoil = airfoils.resolve(s.airfoil, best(s.airfoil_where, s.where), owner);
  if (!s.strip_mass.empty() && s.strip_mass.size() != static_cast<std::size_t>(s.strips))
    throw InputError(s.where, fmt::format("{}: strip_mass lists {} masses for {} strips", owner,
                                          s.strip_mass.size(), s.strips));
  Airframe& af = g.af;
  const int surface = static_cast<int>(af.surfaces.size());
  const int first = static_cast<int>(af.panels.size());
  const double half_span = s.mirror ? 0.5 * s.span : s.span;
  const double half_area = s.mirror ? 0.5 * s.area : s.area;
  Vec3 e_c, n;
  panel_axes(s.incidence, s.dihedral, e_c, n);
  // Span direction of the right half: +y rolled tip-up by the dihedral.
  const Vec3 e_s(0.0, std::cos(s.dihedral), -std::sin(s.dihedral));
  const std::vector<Strip> strips = strips_of(s.planform, half_area, s.strips);
  const double width = half_span / s.strips;
  for (int side = 0; side < (s.mirror ? 2 : 1); ++side) {
    for (int j = 0; j < s.strips; ++j) {
      const Strip& st = strips[static_cast<std::size_t>(j)];
      Vec3 r = s.root + st.eta_cp * half_span * e_s;
      Vec3 ec = e_c, nn = n;
      if (side == 1) {
        r = mirrored(r);
        ec = mirrored(ec);
        nn = mirrored(nn);
      }
      const double chord = st.area / width;
      const double station = st.eta_cp * half_span;
      g.add_panel(r, ec, nn, st.area, chord, airfoil, surface, station);
      if (s.opposed_pair) g.add_panel(r, ec, -nn, st.area, chord, airfoil, surface, station);
      if (!s.strip_mass.empty() && s.strip_mass[static_cast<std::size_t>(j)] > 0.0)
        g.add_mass(s.strip_mass[static_cast<std::size_t>(j)], r,
                   fmt::format("{}.{}{}", s.name, side == 0 ? 'R' : 'L', j + 1));
    }
  }
  g.surface_where.emplace_back(s.where, owner);
  g.span_shares.push_back(s.mirror ? s.span : 2.0 * s.span);
  g.mean_chords.push_back(generator_mean_chord(s.planform, half_area, half_span));
  af.surfaces.push_back({s.name, s.role, s.area, s.span, s.dihedral, s.incidence, s.mirror,
                         s.opposed_pair, s.planform, first,
                         static_cast<int>(af.panels.size()) - first, Vec3::Zero()});
}

// A control's declarations on a sectioned surface, paired: each one to the next section that
// declares the same name (AVL's rule), which ends it (and may start the next stretch).
struct ControlStretch {
  std::string name;
  std::size_t from, to;      // sections
  const ControlSpec *a, *b;  // the declarations at both ends
};

std::vector<ControlStretch> control_stretches(const SurfaceSpec& s) {
  std::vector<ControlStretch> out;
  std::map<std::string, std::pair<std::size_t, const ControlSpec*>> open;
  for (std::size_t k = 0; k < s.sections.size(); ++k) {
    std::map<std::string, int> here;
    for (const ControlSpec& c : s.sections[k].controls) {
      if (++here[c.name] > 1)
        throw InputError(best(c.where, s.where),
                         fmt::format("surface '{}' section {}: control '{}': name: expected a "
                                     "control declared once on a section, found it again",
                                     s.name, k, c.name));
      const auto it = open.find(c.name);
      if (it != open.end()) out.push_back({c.name, it->second.first, k, it->second.second, &c});
      open[c.name] = {k, &c};
    }
  }
  // A declaration that no later section repeats has no stretch to cover.
  for (const auto& [name, start] : open) {
    // Named by init-captures: clang 14 (the fuzz build) cannot capture a structured binding.
    const bool ends_one = std::any_of(out.begin(), out.end(),
                                      [&control = name, at = start.first](const ControlStretch& c) {
                                        return c.name == control && c.to == at;
                                      });
    if (!ends_one)
      throw InputError(best(start.second->where, s.where),
                       fmt::format("surface '{}' section {}: control '{}': expected the same "
                                   "name on a later section, where the control ends (a control "
                                   "covers the segments from one declaring section to the next)",
                                   s.name, start.first, name));
  }
  return out;
}

// The flaps of strip `st` of a sectioned surface: every control stretch over its segment, with
// gain and hinge x/c interpolated in the span between the stretch's two declarations.
struct StripFlap {
  std::string name;
  double gain, hinge_xc, mirror_sign;
  Vec3 hinge_axis;  // datum axes, the surface as written
};

std::vector<StripFlap> strip_flaps(const SurfaceSpec& s, const std::vector<ControlStretch>& cs,
                                   const SectionStrip& st, const std::vector<double>& spans) {
  std::vector<StripFlap> out;
  const std::size_t k = static_cast<std::size_t>(st.segment);
  for (const ControlStretch& c : cs) {
    if (k < c.from || k >= c.to) continue;
    // Span fraction of the strip's c.p. within the stretch.
    double s0 = 0.0, length = 0.0;
    for (std::size_t j = c.from; j < c.to; ++j) {
      if (j < k) s0 += spans[j];
      length += spans[j];
    }
    const double f = length > 0.0 ? (s0 + st.t_cp * spans[k]) / length : 0.0;
    StripFlap flap{c.name, c.a->gain + f * (c.b->gain - c.a->gain),
                   c.a->hinge_xc + f * (c.b->hinge_xc - c.a->hinge_xc), c.a->mirror_sign,
                   c.a->hinge_axis};
    if (flap.hinge_axis.isZero(0.0)) {
      // Along the hinge line of the segment: the points at |x/c| behind the leading edges.
      const double x = std::abs(flap.hinge_xc);
      const SectionPoint p0 = section_point(s, k, 0.0), p1 = section_point(s, k, 1.0);
      flap.hinge_axis = (p1.leading_edge - x * p1.chord * p1.e_chord) -
                        (p0.leading_edge - x * p0.chord * p0.e_chord);
    }
    if (!(flap.hinge_axis.stableNorm() > 0.0) || !flap.hinge_axis.allFinite())
      throw InputError(best(c.a->where, s.where),
                       fmt::format("surface '{}': control '{}': hinge_axis: expected a direction, "
                                   "found a zero-length vector",
                                   s.name, c.name));
    flap.hinge_axis = flap.hinge_axis.stableNormalized();
    out.push_back(flap);
  }
  return out;
}

// The travel of each control (indexed like `names`), from its declarations: every declaration
// may give min_deg and max_deg; those that do must agree, and min <= max.
std::vector<ControlLimits> control_limits(const AirframeSpec& spec,
                                          const std::vector<std::string>& names) {
  std::vector<ControlLimits> out(names.size());
  std::vector<const ControlSpec*> first(names.size(), nullptr);
  for (const SurfaceSpec& s : spec.surfaces)
    for (const SectionSpec& sec : s.sections)
      for (const ControlSpec& c : sec.controls) {
        const auto it = std::find(names.begin(), names.end(), c.name);
        if (it == names.end() || (!c.min && !c.max)) continue;
        const auto k = static_cast<std::size_t>(it - names.begin());
        if (c.min && c.max && *c.min > *c.max)
          throw InputError(best(c.where, s.where),
                           fmt::format("surface '{}': control '{}': min_deg, max_deg: expected "
                                       "min_deg <= max_deg, found {:g} > {:g}",
                                       s.name, c.name, *c.min / units::deg, *c.max / units::deg));
        if (!first[k]) {
          first[k] = &c;
          out[k] = {c.min, c.max};
          continue;
        }
        if (c.min != first[k]->min || c.max != first[k]->max) {
          const auto show = [](const std::optional<double>& v) {
            return v ? fmt::format("{:g}", *v / units::deg) : std::string("none");
          };
          throw InputError(
              best(c.where, s.where),
              fmt::format("surface '{}': control '{}': min_deg, max_deg: expected the limits "
                          "of its other declaration ({} and {} at {}), found {} and {}",
                          s.name, c.name, show(first[k]->min), show(first[k]->max),
                          first[k]->where.str(), show(c.min), show(c.max)));
        }
      }
  return out;
}

// The axial vector `v` of the surface as written on its mirror image: (-x, y, -z).
Vec3 mirrored_axial(const Vec3& v) { return {-v.x(), v.y(), -v.z()}; }

// A sectioned surface: each segment's strips (sections.hpp) one panel each (two for an opposed
// pair) at the strip's area centroid on the quarter-chord line, on both sides when mirrored;
// the control surfaces carried to the panels they cover.
void expand_sectioned(const SurfaceSpec& s, const AirfoilIndex& airfoils, Geometry& g) {
  const std::string owner = fmt::format("surface '{}'", s.name);
  if (!s.strip_mass.empty())
    throw InputError(s.where, fmt::format("{}: strip_mass: expected masses by station "
                                          "([[surface.mass]]) on a sectioned surface",
                                          owner));
  check_sections(s);
  // Each section's airfoil: its own, else the surface's.
  std::vector<int> section_airfoil;
  for (std::size_t k = 0; k < s.sections.size(); ++k) {
    const SectionSpec& c = s.sections[k];
    section_airfoil.push_back(
        c.airfoil.empty()
            ? airfoils.resolve(s.airfoil, best(s.airfoil_where, s.where), owner)
            : airfoils.resolve(c.airfoil, best(c.airfoil_where, best(c.where, s.where)),
                               fmt::format("{} section {}", owner, k)));
  }
  const std::vector<ControlStretch> stretches = control_stretches(s);
  const std::vector<SectionStrip> strips = section_strips(s);
  const std::vector<double> spans = segment_spans(s);
  Airframe& af = g.af;
  const int surface = static_cast<int>(af.surfaces.size());
  const int first = static_cast<int>(af.panels.size());
  double side_area = 0.0, side_span = 0.0;
  for (const SectionStrip& st : strips) side_area += st.area;
  for (double d : spans) side_span += d;
  for (int side = 0; side < (s.mirror ? 2 : 1); ++side) {
    for (const SectionStrip& st : strips) {
      Vec3 r = st.qc_cp, ec = st.e_chord, nn = st.e_normal;
      if (side == 1) {
        r = mirrored(r);
        ec = mirrored(ec);
        nn = mirrored(nn);
      }
      // A strip takes the airfoil of the nearer of its segment's sections.
      const std::size_t k = static_cast<std::size_t>(st.segment);
      const int airfoil = section_airfoil[st.t_cp < 0.5 ? k : k + 1];
      const std::vector<StripFlap> flaps = strip_flaps(s, stretches, st, spans);
      // The strip's trapezoid, for the drawings.
      const SectionPoint ea = section_point(s, k, st.t_a), eb = section_point(s, k, st.t_b);
      std::array<Vec3, 4> outline = {ea.leading_edge, eb.leading_edge,
                                     eb.leading_edge - eb.chord * eb.e_chord,
                                     ea.leading_edge - ea.chord * ea.e_chord};
      if (side == 1)
        for (Vec3& c : outline) c = mirrored(c);
      for (int copy = 0; copy < (s.opposed_pair ? 2 : 1); ++copy) {
        const int panel = static_cast<int>(af.panels.size());
        af.panel_outlines.push_back({panel, outline});
        g.add_panel(r, ec, copy == 0 ? nn : Vec3(-nn), st.area, st.chord, airfoil, surface,
                    st.station);
        for (const StripFlap& f : flaps)
          af.control_panels.push_back({g.control(f.name), panel, f.gain, f.hinge_xc,
                                       side == 1 ? f.mirror_sign : 1.0,
                                       side == 1 ? mirrored_axial(f.hinge_axis) : f.hinge_axis});
      }
    }
  }
  g.surface_where.emplace_back(s.where, owner);
  const double area = s.mirror ? 2.0 * side_area : side_area;
  const double span = s.mirror ? 2.0 * side_span : side_span;
  g.span_shares.push_back(s.mirror ? span : 2.0 * span);
  g.mean_chords.push_back(sectioned_mean_chord(s, spans, side_area, side_span));
  SurfaceInfo info{s.name,
                   s.role,
                   area,
                   span,
                   segment_dihedral(s, 0),
                   s.sections.front().incidence,
                   s.mirror,
                   s.opposed_pair,
                   Planform::rectangular,
                   first,
                   static_cast<int>(af.panels.size()) - first,
                   Vec3::Zero()};
  info.sectioned = true;
  af.surfaces.push_back(info);
}

// The masses of a surface placed by station: at the station's chord point `chord_fraction`
// behind the leading edge, on both sides when mirrored (named SURFACE.NAME, or .R and .L).
void add_station_masses(const SurfaceSpec& s, Geometry& g) {
  for (const SurfaceMassSpec& m : s.station_masses) {
    const std::string owner = fmt::format("surface '{}' mass '{}'", s.name, m.name);
    Vec3 r;
    double side_span = 0.0;
    if (s.sectioned()) {
      for (double d : segment_spans(s)) side_span += d;
    } else {
      side_span = s.mirror ? 0.5 * s.span : s.span;
    }
    if (!(m.station >= 0.0 && m.station <= side_span * (1.0 + 1e-12)))
      throw InputError(m.where, fmt::format("{}: station: expected a station from 0 to the span "
                                            "of one side, {:.6g} m, found {:.6g} m",
                                            owner, side_span, m.station));
    if (!(m.mass > 0.0) || !std::isfinite(m.mass))
      throw InputError(m.where,
                       fmt::format("{}: mass: expected a value > 0, found {} kg", owner, m.mass));
    if (s.sectioned()) {
      const auto [k, t] = segment_at_station(s, m.station);
      const SectionPoint p = section_point(s, k, t);
      r = p.leading_edge - m.chord_fraction * p.chord * p.e_chord;
    } else {
      // A generator: its straight quarter-chord line, the planform's chord at eta.
      const double half_span = side_span;
      const double half_area = s.mirror ? 0.5 * s.area : s.area;
      const double eta = m.station / half_span;
      double chord = half_area / half_span;
      if (s.planform == Planform::elliptic)
        chord = 4.0 * half_area / (std::numbers::pi * half_span) *
                std::sqrt(std::max(0.0, 1.0 - eta * eta));
      if (s.planform == Planform::triangular) chord = 2.0 * half_area / half_span * (1.0 - eta);
      Vec3 e_c, n;
      panel_axes(s.incidence, s.dihedral, e_c, n);
      const Vec3 e_s(0.0, std::cos(s.dihedral), -std::sin(s.dihedral));
      r = s.root + m.station * e_s + (0.25 - m.chord_fraction) * chord * e_c;
    }
    if (!s.mirror) {
      g.add_mass(m.mass, r, fmt::format("{}.{}", s.name, m.name));
      continue;
    }
    g.add_mass(m.mass, r, fmt::format("{}.{}.R", s.name, m.name));
    g.add_mass(m.mass, mirrored(r), fmt::format("{}.{}.L", s.name, m.name));
  }
}

// An explicitly placed panel: a surface of its own, of one panel.
void add_explicit_panel(const PanelSpec& p, const AirfoilIndex& airfoils, Geometry& g) {
  const std::string owner = fmt::format("panel '{}'", p.name);
  const int airfoil = airfoils.resolve(p.airfoil, best(p.airfoil_where, p.where), owner);
  Airframe& af = g.af;
  const int surface = static_cast<int>(af.surfaces.size());
  const int first = static_cast<int>(af.panels.size());
  // An explicit panel's station is its distance from the plane of symmetry.
  g.add_panel(p.position, p.chord_axis, p.normal_axis, p.area, p.chord, airfoil, surface,
              std::abs(p.position.y()));
  if (p.mass > 0.0) g.add_mass(p.mass, p.position, p.name);
  g.surface_where.emplace_back(p.where, owner);
  g.span_shares.push_back(p.area / p.chord);
  g.mean_chords.push_back(p.chord);
  af.surfaces.push_back({p.name, p.role, p.area, p.area / p.chord, 0.0, 0.0, false, false,
                         Planform::rectangular, first, 1, Vec3::Zero()});
}

// The mass properties of the point masses, checked: some mass, nothing that overflows, and
// an inertia tensor that can be inverted.
MassProperties checked_mass_properties(const std::vector<PointMass>& masses,
                                       const SourceLocation& where) {
  const MassProperties mp = mass_properties(masses);
  if (masses.empty() || !(mp.mass > 0.0))
    throw InputError(where,
                     "the model has no mass: expected at least one [[mass]] or a "
                     "panel or strip with a mass");
  // Finite inputs can still overflow: a sum of masses near 1e308 kg, a distance squared.
  if (!std::isfinite(mp.mass) || !mp.cg.allFinite() || !mp.inertia.allFinite())
    throw InputError(where,
                     fmt::format("the mass properties overflow (total mass {:.6g} kg, CG "
                                 "[{:.6g}, {:.6g}, {:.6g}] m): expected masses and distances that "
                                 "double precision can square and sum",
                                 mp.mass, mp.cg.x(), mp.cg.y(), mp.cg.z()));
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
  const Vec3 principal = eig.eigenvalues();
  if (!(principal.minCoeff() > 1e-9 * principal.maxCoeff()))
    throw InputError(where,
                     fmt::format("the inertia tensor is singular (principal moments {:.6g}, "
                                 "{:.6g}, {:.6g} kg m^2): all masses lie on one line (to 1e-9 "
                                 "of the largest moment), so the body cannot turn about that "
                                 "line; add a mass off it",
                                 principal(0), principal(1), principal(2)));
  return mp;
}

// The mass properties into the airframe, and every position moved to be relative to the CG;
// then each surface's area-weighted mean c.p.
void move_origin_to_cg(Airframe& af, std::vector<PointMass> masses, const MassProperties& mp) {
  af.mass = mp.mass;
  af.inverse_mass = 1.0 / mp.mass;
  af.cg_datum = mp.cg;
  af.inertia_b = mp.inertia;
  af.inertia_inv_b = mp.inertia.inverse();
  for (PointMass& m : masses) m.r -= mp.cg;
  af.masses = std::move(masses);
  for (Panel& p : af.panels) p.r_cg_b -= mp.cg;
  for (PanelOutline& o : af.panel_outlines)
    for (Vec3& c : o.corners_b) c -= mp.cg;
  for (SurfaceInfo& s : af.surfaces) {
    double a = 0.0;
    Vec3 m = Vec3::Zero();
    for (int i = s.first_panel; i < s.first_panel + s.panel_count; ++i) {
      const Panel& p = af.panels[static_cast<std::size_t>(i)];
      a += p.area;
      m += p.area * p.r_cg_b;
    }
    s.cp_cg_b = a > 0.0 ? Vec3(m / a) : Vec3::Zero();
  }
}

// Reference dimensions: the model's own where it gives them, else the wing's, when the model
// names one. Its span is tip to tip, each surface's share of it in Geometry::span_shares; its
// mean aerodynamic chord the area-weighted mean of its surfaces' (one surface: its own, so that
// a rectangular wing's is exactly S / b). Without a wing the chord is S / b.
void set_reference_dimensions(Airframe& af, const Geometry& g, const ReferenceSpec& given) {
  af.reference_area = 0.0;
  af.reference_span = 0.0;
  double panel_area = 0.0, chord_moment = 0.0;
  int wings = 0;
  for (const Panel& p : af.panels) panel_area += p.area;
  for (std::size_t k = 0; k < af.surfaces.size(); ++k) {
    if (af.surfaces[k].role != SurfaceRole::wing) continue;
    af.reference_area += af.surfaces[k].area;
    af.reference_span += g.span_shares[k];
    chord_moment += af.surfaces[k].area * g.mean_chords[k];
    af.mean_aerodynamic_chord = g.mean_chords[k];
    ++wings;
  }
  if (af.reference_area <= 0.0) {
    af.reference_area = panel_area > 0.0 ? panel_area : 1.0;
    af.reference_span = std::sqrt(af.reference_area);
    af.mean_aerodynamic_chord = af.reference_area / af.reference_span;
  } else if (wings > 1) {
    af.mean_aerodynamic_chord = chord_moment / af.reference_area;
  }
  af.reference_chord = af.mean_aerodynamic_chord;
  if (given.area) af.reference_area = *given.area;
  if (given.span) af.reference_span = *given.span;
  if (given.chord) af.reference_chord = *given.chord;
  for (const auto& [value, what] :
       {std::pair{given.area, "reference_area, m^2"}, std::pair{given.chord, "reference_chord, m"},
        std::pair{given.span, "reference_span, m"}})
    if (value && !(*value > 0.0 && std::isfinite(*value)))
      throw InputError(
          given.where,
          fmt::format("[model] {}: expected a finite number > 0, found {}", what, *value));
}

// Finite inputs can make an infinite geometry (a span near 1e308 m added to its root).
void check_finite_geometry(const Airframe& af, const Geometry& g, const SourceLocation& where) {
  for (std::size_t k = 0; k < af.surfaces.size(); ++k) {
    const SurfaceInfo& s = af.surfaces[k];
    bool finite = std::isfinite(s.area) && std::isfinite(s.span) && s.cp_cg_b.allFinite();
    for (int i = s.first_panel; i < s.first_panel + s.panel_count; ++i) {
      const Panel& p = af.panels[static_cast<std::size_t>(i)];
      finite = finite && p.r_cg_b.allFinite() && std::isfinite(p.area) && std::isfinite(p.chord) &&
               p.chord > 0.0 && p.area > 0.0;
    }
    if (!finite)
      throw InputError(g.surface_where[k].first,
                       fmt::format("{}: its panels' positions, areas or chords overflow or "
                                   "vanish: expected sizes that double precision can represent",
                                   g.surface_where[k].second));
  }
  if (!(std::isfinite(af.reference_area) && std::isfinite(af.reference_span) &&
        af.reference_chord > 0.0 && std::isfinite(af.reference_chord)))
    throw InputError(where, fmt::format("the reference area {:.6g} m^2 and span {:.6g} m overflow: "
                                        "expected sizes that double precision can represent",
                                        af.reference_area, af.reference_span));
}

// The thrust items relative to the CG, checked again (an edit may have changed a number): a
// direction, a finite position and positive T0 and V0.
void add_thrusts(const AirframeSpec& spec, Airframe& af) {
  for (const ThrustSpec& t : spec.thrusts) {
    const double n = t.direction.stableNorm();
    const bool ok = n > 0.0 && t.direction.allFinite() && t.position.allFinite() &&
                    t.static_thrust > 0.0 && std::isfinite(t.static_thrust) &&
                    t.zero_thrust_speed > 0.0 && std::isfinite(t.zero_thrust_speed);
    if (!ok)
      throw InputError(
          t.where,
          fmt::format("thrust '{}': expected a finite position, a direction and "
                      "static thrust and zero-thrust speed > 0, found position [{}, "
                      "{}, {}] m, direction [{}, {}, {}], {} N, {} m/s",
                      t.name, t.position.x(), t.position.y(), t.position.z(), t.direction.x(),
                      t.direction.y(), t.direction.z(), t.static_thrust, t.zero_thrust_speed));
    af.thrusts.push_back({t.name, t.position - af.cg_datum, t.direction.stableNormalized(),
                          t.static_thrust, t.zero_thrust_speed});
  }
}

}  // namespace

namespace {

// The lattice surfaces of a spec, relative to the CG: a generator's straight quarter-chord
// line from its root along its span axis, its chord law from the planform and area; an
// explicit panel becomes one rectangular strip of its area and chord, centred on its c.p.
// The bodies' field that the lattice feels, each body marked as felt; none without bodies (the
// lattice as before). Used only while the lattice is built.
OnsetField body_field(Airframe& af) {
  if (af.bodies.empty()) return {};
  for (Body& b : af.bodies) b.in_lattice = true;
  return [&bodies = af.bodies](const Vec3& r_b) { return bodies_onset(bodies, r_b); };
}

std::vector<LatticeSurface> lattice_surfaces(const AirframeSpec& spec, Airframe& af,
                                             const Vec3& cg) {
  std::vector<LatticeSurface> out;
  int first_strip = 0;  // the lattice's strip index of the surface's first strip
  for (std::size_t k = 0; k < spec.surfaces.size(); ++k) {
    const SurfaceSpec& s = spec.surfaces[k];
    LatticeSurface l;
    l.name = s.name;
    l.where = s.where;
    l.component = s.component > 0 ? s.component : -1;
    if (s.sectioned()) {
      // The sections' strips (the strip theory's, unless lattice_strips redistributes them),
      // each with its own chord, quarter-chord points, axes and airfoil.
      const std::vector<SectionStrip> strips = section_strips(s, s.lattice_strips);
      const std::vector<ControlStretch> stretches = control_stretches(s);
      const std::vector<double> spans = segment_spans(s);
      const AirfoilIndex airfoils(spec);
      const int n = static_cast<int>(strips.size());
      for (int j = 0; j < n; ++j) {
        const SectionStrip& st = strips[static_cast<std::size_t>(j)];
        const std::size_t seg = static_cast<std::size_t>(st.segment);
        const SectionSpec& near = s.sections[st.t_cp < 0.5 ? seg : seg + 1];
        // The sections' leading edges at the strip's edges: AVL's mean surface (the sections
        // laid flat, docs/equations.md, "Vortex lattice").
        LatticeStrip g;
        g.le_a_b = section_point(s, seg, st.t_a).leading_edge - cg;
        g.le_b_b = section_point(s, seg, st.t_b).leading_edge - cg;
        g.chord_a = st.chord_a;
        g.chord_b = st.chord_b;
        g.control = (st.t_control - st.t_a) / (st.t_b - st.t_a);
        g.qc_mid_b = st.qc_mid - cg;
        g.chord = st.chord;
        g.width = st.width;
        g.e_chord_b = st.e_chord;
        g.e_normal_b = st.e_normal;
        g.airfoil = airfoils.resolve(near.airfoil.empty() ? s.airfoil : near.airfoil,
                                     best(near.airfoil_where, s.where), s.name);
        l.given_strips.push_back(g);
        for (const StripFlap& f : strip_flaps(s, stretches, st, spans))
          for (int side = 0; side < (s.mirror ? 2 : 1); ++side)
            af.control_strips.push_back(
                {af.controls.empty()
                     ? 0
                     : static_cast<int>(std::distance(
                           af.controls.begin(),
                           std::find(af.controls.begin(), af.controls.end(), f.name))),
                 first_strip + side * n + j, f.gain, f.hinge_xc, side == 1 ? f.mirror_sign : 1.0,
                 side == 1 ? mirrored_axial(f.hinge_axis) : f.hinge_axis});
      }
      l.root_qc_b = strips.front().qc_a - cg;
      l.tip_qc_b = strips.back().qc_b - cg;
      l.root_chord = strips.front().chord;
      l.e_chord_b = strips.front().e_chord;
      l.e_normal_b = strips.front().e_normal;
      l.mirror = s.mirror;
      l.opposed_pair = s.opposed_pair;
      l.airfoil = l.given_strips.front().airfoil;
      l.strips = n;
      l.chordwise = s.lattice_chordwise > 0 ? s.lattice_chordwise : default_lattice_chordwise;
      l.spanwise_spacing = l.chordwise_spacing = s.lattice_spacing;
      first_strip += n * (s.mirror ? 2 : 1);
      out.push_back(l);
      continue;
    }
    const double half_span = s.mirror ? 0.5 * s.span : s.span;
    const double half_area = s.mirror ? 0.5 * s.area : s.area;
    const Vec3 e_s(0.0, std::cos(s.dihedral), -std::sin(s.dihedral));
    l.root_qc_b = s.root - cg;
    l.tip_qc_b = s.root + half_span * e_s - cg;
    // Half area = c_root half_span int_0^1 g: 1, pi/4, 1/2.
    switch (s.planform) {
      case Planform::rectangular:
        l.root_chord = half_area / half_span;
        break;
      case Planform::elliptic:
        l.chord_law = ChordLaw::elliptic;
        l.root_chord = 4.0 * half_area / (std::numbers::pi * half_span);
        break;
      case Planform::triangular:
        l.taper = 0.0;
        l.root_chord = 2.0 * half_area / half_span;
        break;
    }
    panel_axes(s.incidence, s.dihedral, l.e_chord_b, l.e_normal_b);
    // A generator has one incidence: its lattice lies in its own chord plane, one plane
    // (docs/equations.md, "Vortex lattice": where the vortices sit).
    l.e_mean_chord_b = l.e_chord_b;
    l.mirror = s.mirror;
    l.opposed_pair = s.opposed_pair;
    l.airfoil = af.panels[static_cast<std::size_t>(af.surfaces[k].first_panel)].airfoil;
    l.strips = s.lattice_strips > 0 ? s.lattice_strips : default_lattice_strips(s);
    l.chordwise = s.lattice_chordwise > 0 ? s.lattice_chordwise : default_lattice_chordwise;
    l.spanwise_spacing = l.chordwise_spacing = s.lattice_spacing;
    first_strip += l.strips * (s.mirror ? 2 : 1);
    out.push_back(l);
  }
  for (std::size_t k = 0; k < spec.panels.size(); ++k) {
    const SurfaceInfo& info = af.surfaces[spec.surfaces.size() + k];
    const Panel& p = af.panels[static_cast<std::size_t>(info.first_panel)];
    LatticeSurface l;
    const double span = p.area / p.chord;
    l.root_qc_b = p.r_cg_b - 0.5 * span * p.e_span_b;
    l.tip_qc_b = p.r_cg_b + 0.5 * span * p.e_span_b;
    l.root_chord = p.chord;
    l.e_chord_b = p.e_chord_b;
    l.e_normal_b = p.e_normal_b;
    l.e_mean_chord_b = p.e_chord_b;  // a panel has no incidence of its own: not laid flat
    l.mirror = false;
    l.airfoil = p.airfoil;
    l.strips = 1;
    l.chordwise = default_lattice_chordwise;
    l.spanwise_spacing = l.chordwise_spacing = LatticeSpacing::equal;
    out.push_back(l);
  }
  return out;
}

}  // namespace

Airframe compile(const AirframeSpec& spec) { return compile(spec, default_simd_variant()); }

Airframe compile(const AirframeSpec& spec, SimdVariant simd) {
  const std::vector<SimdVariant> supported = supported_simd_variants();
  if (std::find(supported.begin(), supported.end(), simd) == supported.end())
    throw InputError(
        fmt::format("compile: expected a SIMD variant this processor runs, found "
                    "'{}'",
                    to_string(simd)));
  Airframe af;
  af.name = spec.name;
  af.source = spec.where.file;
  check_names(spec);
  const AirfoilIndex airfoils(spec);
  for (const AirfoilSpec& a : spec.airfoils) af.airfoils.push_back(*a.table);

  // Panels and masses in datum axes first; the CG shift comes once the masses are known.
  Geometry g{af, {}, {}, {}, {}, {}};
  for (const PointMassSpec& m : spec.masses) {
    // The item's own tensor, checked again here: an edit may have changed one of its numbers.
    if (const std::string fault = inertia_fault(m.inertia, !m.inertia_as_given); !fault.empty())
      throw InputError(best(m.inertia_where, m.where),
                       fmt::format("mass '{}': inertia: {}", m.name, fault));
    g.add_mass(m.mass, m.position, m.name, m.inertia);
  }
  for (const SurfaceSpec& s : spec.surfaces) {
    if (s.sectioned())
      expand_sectioned(s, airfoils, g);
    else
      expand_surface(s, airfoils, g);
    add_station_masses(s, g);
  }
  for (const PanelSpec& p : spec.panels) add_explicit_panel(p, airfoils, g);
  // Controls are a fixed array (controls.hpp); the aerodynamics read the flaps in the order
  // of panels and strips.
  if (af.controls.size() > static_cast<std::size_t>(max_controls))
    throw InputError(spec.where, fmt::format("controls: expected at most {} named controls, "
                                             "found {}",
                                             max_controls, af.controls.size()));
  std::stable_sort(af.control_panels.begin(), af.control_panels.end(),
                   [](const ControlPanel& a, const ControlPanel& b) { return a.index < b.index; });
  af.control_limits = control_limits(spec, af.controls);

  // A model that may lack masses (an AVL geometry without its mass file) gets a nominal one,
  // so that its geometry can be shown; flights refuse it (Airframe::no_mass).
  if (g.masses.empty() && !spec.no_mass.empty()) {
    g.masses.push_back({1.0, Vec3::Zero(), Mat3::Identity()});
    af.mass_names.push_back("nominal (no masses given)");
    af.no_mass = spec.no_mass;
  }
  for (const auto& [value, what] : {std::pair{spec.environment.gravity, "gravity, m/s^2"},
                                    std::pair{spec.environment.density, "density, kg/m^3"}})
    if (value && !(*value > 0.0 && std::isfinite(*value)))
      throw InputError(
          spec.environment.where,
          fmt::format("environment: {}: expected a finite number > 0, found {}", what, *value));
  if (spec.environment.gravity) af.gravity = *spec.environment.gravity;
  af.density = spec.environment.density;
  const MassProperties mp = checked_mass_properties(g.masses, best(spec.masses_where, spec.where));
  move_origin_to_cg(af, std::move(g.masses), mp);
  set_reference_dimensions(af, g, spec.reference);
  check_finite_geometry(af, g, spec.where);
  add_thrusts(spec, af);
  prepare_aerodynamics(af, simd);
  // The bodies (aero/body.hpp), whose sources and doublets the lattice feels.
  compile_bodies(spec, af);
  // The vortex lattice replaces the strip theory's stage when the spec asks for it.
  af.aerodynamics = spec.aerodynamics;
  if (spec.aerodynamics == AeroModel::vortex_lattice) {
    af.lattice = std::make_shared<const VortexLattice>(
        build_lattice(lattice_surfaces(spec, af, mp.cg), af.airfoils, body_field(af)));
    af.aero = &vortex_lattice_wrench;
    std::stable_sort(
        af.control_strips.begin(), af.control_strips.end(),
        [](const ControlPanel& a, const ControlPanel& b) { return a.index < b.index; });
  }
  if (!(spec.profile_drag_area >= 0.0 && std::isfinite(spec.profile_drag_area)))
    throw InputError(spec.where, fmt::format("profile_drag_area: expected a finite number >= 0 "
                                             "m^2, found {}",
                                             spec.profile_drag_area));
  af.profile_drag_area = spec.profile_drag_area;
  for (const DragSpec& d : spec.drags)
    af.drags.push_back({d.name, d.position - af.cg_datum, d.area});
  add_profile_drag(af);
  // The bodies' loads on top (aero/body.hpp).
  add_bodies(af);
  // The air's apparent mass over the strips of the aerodynamics just chosen.
  af.apparent_mass = apparent_mass_on(spec);
  if (af.apparent_mass) af.apparent_mass_b = apparent_mass_per_density(strip_plates(af));
  return af;
}

}  // namespace airplane
