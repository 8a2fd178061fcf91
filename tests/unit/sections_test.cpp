#include "airplane/model/sections.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>

#include <cmath>
#include <numbers>
#include <string>

#include "airplane/io/overrides.hpp"
#include "support/test_support.hpp"

namespace airplane::test {
using ::testing::HasSubstr;

namespace {

constexpr double pi = std::numbers::pi;

// The two-section form of a generator: leading edges a quarter chord ahead of its quarter-
// chord line's ends, the planform's root and tip chords, equal spacing, the same strips.
SurfaceSpec two_section_form(const SurfaceSpec& g) {
  SurfaceSpec s = g;
  const double half_span = g.mirror ? 0.5 * g.span : g.span;
  const double half_area = g.mirror ? 0.5 * g.area : g.area;
  double c0 = half_area / half_span, c1 = c0;
  if (g.planform == Planform::triangular) c0 = 2.0 * half_area / half_span, c1 = 0.0;
  Vec3 e_c, n;
  panel_axes(g.incidence, g.dihedral, e_c, n);
  const Vec3 e_s(0.0, std::cos(g.dihedral), -std::sin(g.dihedral));
  SectionSpec root, tip;
  root.leading_edge = g.root + 0.25 * c0 * e_c;
  root.chord = c0;
  tip.leading_edge = g.root + half_span * e_s + 0.25 * c1 * e_c;
  tip.chord = c1;
  root.incidence = tip.incidence = g.incidence;
  s.sections = {root, tip};
  s.spacing = 0.0;
  s.strip_mass.clear();
  return s;
}

// Every panel of two airframes alike to `tol` (m, m^2, unit vectors).
void expect_same_panels(const Airframe& a, const Airframe& b, double tol) {
  ASSERT_EQ(a.panels.size(), b.panels.size());
  for (std::size_t i = 0; i < a.panels.size(); ++i) {
    const Panel& p = a.panels[i];
    const Panel& q = b.panels[i];
    EXPECT_TRUE(near_all(p.r_cg_b, q.r_cg_b, 0.0, tol)) << "panel " << i;
    EXPECT_TRUE(near_all(p.e_chord_b, q.e_chord_b, 0.0, tol)) << "panel " << i;
    EXPECT_TRUE(near_all(p.e_normal_b, q.e_normal_b, 0.0, tol)) << "panel " << i;
    EXPECT_TRUE(near(p.area, q.area, 0.0, tol)) << "panel " << i;
    EXPECT_TRUE(near(p.chord, q.chord, 0.0, tol)) << "panel " << i;
    EXPECT_TRUE(near(p.span_station, q.span_station, 0.0, tol)) << "panel " << i;
    EXPECT_EQ(p.airfoil, q.airfoil);
  }
}

// A tapered, swept wing with a polyhedral break, washout and an aileron on the outer panel,
// and a mass by station; `strips` per side.
std::string sectioned_wing(int strips, const std::string& extra = "") {
  return fmt::format(R"(
[[airfoil]]
name = "cambered"
file = "airfoils/cambered-note.csv"
[[mass]]
name = "a"
mass_kg = 100
position_m = [1, 0, 0.5]
[[mass]]
name = "b"
mass_kg = 100
position_m = [-1, 0.2, 0.5]
[[mass]]
name = "c"
mass_kg = 100
position_m = [0, -0.2, -0.5]
[[surface]]
name = "wing"
role = "wing"
airfoil = "cambered"
strips = {}
spacing = "equal"
{}
[[surface.section]]
leading_edge_m = [0, 0, 0]
chord_m = 1.2
incidence_deg = 3
[[surface.section]]
leading_edge_m = [-0.2, 3, -0.1]
chord_m = 1.0
incidence_deg = 2
[[surface.section.control]]
name = "aileron"
hinge_xc = 0.7
mirror_sign = -1
[[surface.section]]
leading_edge_m = [-0.5, 5, -0.4]
chord_m = 0.6
incidence_deg = 0
[[surface.section.control]]
name = "aileron"
hinge_xc = 0.8
gain = 2
mirror_sign = -1
[[surface.mass]]
name = "ballast"
mass_kg = 5
station_m = 4
chord_fraction = 0.5
)",
                     strips, extra);
}

}  // namespace

TEST(Spacing, AvlsDistributions) {
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    EXPECT_DOUBLE_EQ(spacing_at(u, 0.0), u);
    EXPECT_DOUBLE_EQ(spacing_at(u, 3.0), u);
    EXPECT_DOUBLE_EQ(spacing_at(u, -3.0), u);
    EXPECT_NEAR(spacing_at(u, 1.0), 0.5 * (1.0 - std::cos(pi * u)), 1e-15);
    EXPECT_NEAR(spacing_at(u, -1.0), 0.5 * (1.0 - std::cos(pi * u)), 1e-15);
    EXPECT_NEAR(spacing_at(u, 2.0), 1.0 - std::cos(0.5 * pi * u), 1e-15);
    EXPECT_NEAR(spacing_at(u, -2.0), std::sin(0.5 * pi * u), 1e-15);
    // A value between two integers blends their distributions.
    EXPECT_NEAR(spacing_at(u, 0.5), 0.5 * u + 0.25 * (1.0 - std::cos(pi * u)), 1e-15);
    EXPECT_NEAR(spacing_at(u, -2.5), 0.5 * u + 0.5 * std::sin(0.5 * pi * u), 1e-15);
  }
  // Sine is fine at the start of a segment, -sine at its end.
  const std::vector<double> sine = spacing_fractions(8, 2.0), minus = spacing_fractions(8, -2.0);
  EXPECT_LT(sine[1] - sine[0], sine[8] - sine[7]);
  EXPECT_GT(minus[1] - minus[0], minus[8] - minus[7]);
  for (double p : {-3.0, -2.5, -1.0, 0.0, 0.7, 1.5, 2.0, 3.0}) {
    const std::vector<double> x = spacing_fractions(7, p);
    EXPECT_EQ(x.front(), 0.0);
    EXPECT_EQ(x.back(), 1.0);
    for (std::size_t j = 1; j < x.size(); ++j) EXPECT_GT(x[j], x[j - 1]) << p;
  }
}

// Today's generators are special cases of a sectioned surface: their two-section form gives the
// same panels, with and without incidence and dihedral, in strip theory and in the lattice.
TEST(Sections, GeneratorsEqualTheirTwoSectionForm) {
  for (const char* model : {"cessna150", "cessna150-triangular"}) {
    for (double dihedral_deg : {0.0, 5.0}) {
      AirframeSpec g = with_dihedral(bundled(model), dihedral_deg * units::deg, {"test"});
      for (SurfaceSpec& s : g.surfaces) s.strip_mass.clear();
      // Strip masses would be at the strips' c.p.: the same mass in both forms instead.
      AirframeSpec s = g;
      for (SurfaceSpec& surface : s.surfaces) {
        if (surface.planform == Planform::elliptic) continue;
        surface = two_section_form(surface);
        ASSERT_TRUE(surface.sectioned());
        EXPECT_NEAR(segment_dihedral(surface, 0), surface.dihedral, 1e-14);
      }
      const Airframe a = compile(g), b = compile(s);
      expect_same_panels(a, b, 1e-12);
      for (std::size_t k = 0; k < a.surfaces.size(); ++k) {
        EXPECT_NEAR(a.surfaces[k].area, b.surfaces[k].area, 1e-12);
        EXPECT_NEAR(a.surfaces[k].span, b.surfaces[k].span, 1e-12);
        EXPECT_NEAR(a.surfaces[k].dihedral, b.surfaces[k].dihedral, 1e-14);
      }
      EXPECT_NEAR(a.reference_span, b.reference_span, 1e-12);
      // The lattice: the generator's with equal spanwise spacing and the same strips. A
      // sectioned surface's lattice lies on its sections laid flat (their incidence in the
      // normals), a generator's in its chord plane (docs/equations.md, "Vortex lattice"):
      // the two are the same lattice where the incidence is zero, and where the chord is
      // constant (a tapered generator's strips are parallelograms, a tapered section's
      // trapezoids).
      if (std::string(model) != "cessna150") continue;
      for (SurfaceSpec& surface : g.surfaces) surface.incidence = 0.0;
      s = g;
      for (SurfaceSpec& surface : s.surfaces)
        if (surface.planform != Planform::elliptic) surface = two_section_form(surface);
      for (AirframeSpec* spec : {&g, &s}) {
        spec->aerodynamics = AeroModel::vortex_lattice;
        for (SurfaceSpec& surface : spec->surfaces) {
          surface.lattice_spacing = LatticeSpacing::equal;
          surface.lattice_strips = 5;
        }
      }
      const Airframe la = compile(g), lb = compile(s);
      const Vec3 v(60.0, 3.0, 4.0), w(0.1, -0.05, 0.2);
      const Wrench wa = aero_wrench(la, v, w, 1.2), wb = aero_wrench(lb, v, w, 1.2);
      EXPECT_TRUE(near_all(wb.F_b, wa.F_b, 1e-9, 1e-9)) << model << " " << dihedral_deg;
      EXPECT_TRUE(near_all(wb.M_b, wa.M_b, 1e-9, 1e-9)) << model << " " << dihedral_deg;
    }
  }
}

TEST(Sections, TaperSweepPolyhedralAndWashout) {
  const Airframe af = inline_airframe(sectioned_wing(10));
  ASSERT_EQ(af.panels.size(), 20u);
  const SurfaceInfo& wing = af.surfaces[0];
  EXPECT_TRUE(wing.sectioned);
  // The area: both trapezoids of each side, exactly (chords along the strips' widths).
  double area = 0.0;
  for (const Panel& p : af.panels) area += p.area;
  EXPECT_NEAR(area, wing.area, 1e-12);
  // Span in the y-z plane along the quarter-chord line; the inboard segment's dihedral.
  const AirframeSpec spec = inline_model(sectioned_wing(10));
  const SurfaceSpec& s = spec.surfaces[0];
  const std::vector<double> spans = segment_spans(s);
  EXPECT_NEAR(wing.span, 2.0 * (spans[0] + spans[1]), 1e-12);
  EXPECT_NEAR(wing.dihedral, segment_dihedral(s, 0), 0.0);
  EXPECT_GT(segment_dihedral(s, 1), segment_dihedral(s, 0));  // polyhedral
  EXPECT_NEAR(wing.incidence, 3.0 * units::deg, 1e-15);
  // Strips by span: 3 m and about 2.02 m of quarter-chord line take 6 and 4 of 10.
  EXPECT_EQ(segment_strips(s), (std::vector<int>{6, 4}));
  // Washout: the outboard panels' chord axes are turned leading edge down.
  const auto pitch = [](const Panel& p) { return std::asin(-p.e_chord_b.z()); };
  EXPECT_GT(pitch(af.panels[0]), pitch(af.panels[9]));
  // Both halves mirror each other.
  for (std::size_t j = 0; j < 10; ++j) {
    const Panel& r = af.panels[j];
    const Panel& l = af.panels[10 + j];
    EXPECT_NEAR(r.r_cg_b.y() + af.cg_datum.y(), -(l.r_cg_b.y() + af.cg_datum.y()), 1e-12);
    EXPECT_NEAR(r.area, l.area, 0.0);
  }
}

// The aileron is carried to the panels of the outer segment, with the gain and hinge
// interpolated along the span and the mirror's sign on the left half.
TEST(Sections, ControlsReachThePanelsTheyCover) {
  const AirframeSpec spec = inline_model(sectioned_wing(10));
  const Airframe af = compile(spec);
  ASSERT_EQ(af.controls, (std::vector<std::string>{"aileron"}));
  ASSERT_EQ(af.control_panels.size(), 8u);  // 4 strips a side on the outer segment
  const std::vector<SectionStrip> strips = section_strips(spec.surfaces[0]);
  for (const ControlPanel& c : af.control_panels) {
    EXPECT_EQ(c.control, 0);
    const bool left = c.index >= 10;
    const SectionStrip& st = strips[static_cast<std::size_t>(c.index % 10)];
    EXPECT_EQ(st.segment, 1);
    EXPECT_EQ(c.sign, left ? -1.0 : 1.0);
    EXPECT_NEAR(c.gain, 1.0 + st.t_cp, 1e-12);
    EXPECT_NEAR(c.hinge_xc, 0.7 + 0.1 * st.t_cp, 1e-12);
    // The hinge line runs outboard (right) and is mirrored as an axial vector (left).
    EXPECT_NEAR(c.hinge_axis_b.norm(), 1.0, 1e-15);
    EXPECT_GT(c.hinge_axis_b.y(), 0.9);
  }
  // The vortex lattice's strips carry it too.
  AirframeSpec lattice = spec;
  lattice.aerodynamics = AeroModel::vortex_lattice;
  const Airframe la = compile(lattice);
  EXPECT_EQ(la.control_strips.size(), 8u);
  for (const ControlPanel& c : la.control_strips)
    EXPECT_EQ(la.lattice->strip_r_b[static_cast<std::size_t>(c.index)].y() > 0.0, c.sign > 0.0);
}

// A mass placed by station stays where it is when the strips are refined.
TEST(Sections, StationMassesDoNotMoveWithTheStrips) {
  const Airframe coarse = inline_airframe(sectioned_wing(4));
  const Airframe fine = inline_airframe(sectioned_wing(40));
  EXPECT_EQ(coarse.mass, fine.mass);
  EXPECT_TRUE(near_all(coarse.cg_datum, fine.cg_datum, 0.0, 1e-15));
  EXPECT_TRUE(near_all(coarse.inertia_b, fine.inertia_b, 1e-15, 1e-15));
  // At station 4 m of the outer segment (spans 3 and ~2.02 m), half a chord behind the edge.
  const AirframeSpec spec = inline_model(sectioned_wing(4));
  const SurfaceSpec& s = spec.surfaces[0];
  const auto [k, t] = segment_at_station(s, 4.0);
  EXPECT_EQ(k, 1u);
  const SectionPoint p = section_point(s, k, t);
  const Vec3 expected = p.leading_edge - 0.5 * p.chord * p.e_chord;
  std::size_t found = 0;
  for (std::size_t i = 0; i < coarse.masses.size(); ++i) {
    if (coarse.mass_names[i] == "wing.ballast.R") {
      EXPECT_TRUE(near_all(coarse.masses[i].r + coarse.cg_datum, expected, 0.0, 1e-12));
      ++found;
    }
    if (coarse.mass_names[i] == "wing.ballast.L") ++found;
  }
  EXPECT_EQ(found, 2u);
}

// --dihedral-deg turns each half about its root so the inboard segment has the angle; the
// outer break keeps its angle relative to it. A per-break --set turns the outer sections.
TEST(Sections, DihedralEdits) {
  const AirframeSpec spec = inline_model(sectioned_wing(10));
  const SurfaceSpec& s0 = spec.surfaces[0];
  const double break0 = segment_dihedral(s0, 1) - segment_dihedral(s0, 0);
  for (double d : {-2.0, 0.0, 4.0, 8.0}) {
    const AirframeSpec e = with_dihedral(spec, d * units::deg, {"test"});
    const SurfaceSpec& s = e.surfaces[0];
    EXPECT_NEAR(segment_dihedral(s, 0), d * units::deg, 1e-14);
    EXPECT_NEAR(segment_dihedral(s, 1) - segment_dihedral(s, 0), break0, 1e-14);
    // The root section stays, the spans and chords stay.
    EXPECT_EQ(s.sections[0].leading_edge, s0.sections[0].leading_edge);
    EXPECT_NEAR(segment_spans(s)[1], segment_spans(s0)[1], 1e-12);
    EXPECT_NEAR(compile(e).surfaces[0].dihedral, d * units::deg, 1e-14);
  }
  const AirframeSpec e = edited(
      spec, resolve_overrides(spec, {{"surface.wing.section.1.dihedral_deg", 12.0, "--set"}}));
  EXPECT_NEAR(segment_dihedral(e.surfaces[0], 1), 12.0 * units::deg, 1e-14);
  EXPECT_NEAR(segment_dihedral(e.surfaces[0], 0), segment_dihedral(s0, 0), 1e-15);
  // A section's chord and incidence by --set.
  const AirframeSpec c = edited(
      spec, resolve_overrides(spec, {{"surface.wing.section.2.chord_ft", 2.0, "--set"},
                                     {"surface.wing.section.0.incidence_deg", 1.0, "--set"}}));
  EXPECT_NEAR(c.surfaces[0].sections[2].chord, 2.0 * units::ft, 1e-15);
  EXPECT_NEAR(c.surfaces[0].sections[0].incidence, 1.0 * units::deg, 1e-15);
  // The surface's incidence moves every section's alike, keeping the washout.
  const AirframeSpec i =
      edited(spec, resolve_overrides(spec, {{"surface.wing.incidence_deg", 5.0, "--set"}}));
  EXPECT_NEAR(i.surfaces[0].sections[2].incidence, 2.0 * units::deg, 1e-15);
  // Errors name the --set.
  try {
    resolve_overrides(spec, {{"surface.wing.section.2.dihedral_deg", 3.0, "--set"}});
    FAIL();
  } catch (const InputError& err) {
    EXPECT_THAT(err.what(), HasSubstr("section 2 is the last"));
  }
  // Span and area scale the sections about the root, keeping the shape: every offset from the
  // root leading edge and every chord by b'/b, or sqrt(A'/A).
  const SurfaceSpec& w0 = spec.surfaces[0];
  const SectionSpec& r0 = w0.sections.front();
  const double b0 =
      spec_value(spec, resolve_override(spec, {"surface.wing.span_ft", 1.0, "--set"}));
  const double a0 =
      spec_value(spec, resolve_override(spec, {"surface.wing.area_ft2", 1.0, "--set"}));
  const AirframeSpec sb = edited(
      spec, resolve_overrides(spec, {{"surface.wing.span_ft", 2.0 * b0 / units::ft, "--set"}}));
  const AirframeSpec sa = edited(
      spec, resolve_overrides(spec, {{"surface.wing.area_ft2", 4.0 * a0 / units::ft2, "--set"}}));
  for (const AirframeSpec* scaled : {&sb, &sa})
    for (std::size_t k = 0; k < w0.sections.size(); ++k) {
      const SectionSpec& sec = scaled->surfaces[0].sections[k];
      EXPECT_NEAR(sec.chord, 2.0 * w0.sections[k].chord, 1e-12);
      EXPECT_NEAR((sec.leading_edge - r0.leading_edge -
                   2.0 * (w0.sections[k].leading_edge - r0.leading_edge))
                      .norm(),
                  0.0, 1e-12);
    }
  EXPECT_NEAR(spec_value(sa, resolve_override(sa, {"surface.wing.area_ft2", 1.0, "--set"})),
              4.0 * a0, 1e-9 * a0);
  EXPECT_NEAR(compile(sa).surfaces[0].area, 4.0 * a0, 1e-9 * a0);
  EXPECT_NEAR(segment_dihedral(sa.surfaces[0], 0), segment_dihedral(w0, 0), 1e-12);
  // The root moves every section alike.
  const AirframeSpec sr =
      edited(spec, resolve_overrides(spec, {{"surface.wing.root_ft[0]", 1.0, "--set"}}));
  EXPECT_NEAR(section_point(sr.surfaces[0], 0, 0.0).quarter_chord.x(), 1.0 * units::ft, 1e-12);
  EXPECT_NEAR(sr.surfaces[0].sections[2].chord, w0.sections[2].chord, 1e-15);
  try {
    resolve_overrides(spec, {{"surface.wing.section.7.chord_ft", 3.0, "--set"}});
    FAIL();
  } catch (const InputError& err) {
    EXPECT_THAT(err.what(), HasSubstr("expected a section from 0 to 2"));
  }
}

// The file's dihedral_deg and incidence_deg of a sectioned surface are the same edits.
TEST(Sections, FileDihedralIsTheEdit) {
  const AirframeSpec spec = inline_model(sectioned_wing(10, "dihedral_deg = 6"));
  EXPECT_NEAR(segment_dihedral(spec.surfaces[0], 0), 6.0 * units::deg, 1e-14);
  const AirframeSpec plain = inline_model(sectioned_wing(10));
  const AirframeSpec edited_spec = with_dihedral(plain, 6.0 * units::deg, {"test"});
  expect_same_panels(compile(spec), compile(edited_spec), 0.0);
}

TEST(Sections, StripsFromSectionsAndSurface) {
  AirframeSpec spec = inline_model(sectioned_wing(10));
  SurfaceSpec& s = spec.surfaces[0];
  s.sections[1].strips = 7;  // the outer segment's own; the rest to the inner one
  EXPECT_EQ(segment_strips(s), (std::vector<int>{3, 7}));
  s.sections[0].strips = 2;  // every segment its own: the surface's count is not used
  EXPECT_EQ(segment_strips(s), (std::vector<int>{2, 7}));
  EXPECT_EQ(segment_strips(s, 5), (std::vector<int>{3, 2}));  // a total replaces them
  s.sections[0].strips = 0;
  s.strips = 7;  // nothing left for the inner segment
  try {
    segment_strips(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected at least one strip for each of the 1 segments"));
  }
}

// AVL's surface-wide Nspan Sspace: one -sine spacing over the whole span (fine at the tip),
// the break on the strip edge nearest to it; per segment, each segment is fine at its own end
// and the first strip beyond the break is as wide as the root's.
TEST(Sections, OneSpacingOverTheSpan) {
  AirframeSpec spec = inline_model(sectioned_wing(20, "spacing_over = \"span\""));
  SurfaceSpec s = spec.surfaces[0];
  ASSERT_TRUE(s.spacing_over_span);
  s.spacing = -2.0;
  const std::vector<double> spans = segment_spans(s);
  const double length = spans[0] + spans[1];
  const std::vector<SectionStrip> over = section_strips(s);
  ASSERT_EQ(over.size(), 20u);
  // The break on the edge nearest to it; each side's edges the span's spacing stretched
  // linearly onto its segment.
  int first_outer = 0;
  while (over[static_cast<std::size_t>(first_outer)].segment == 0) ++first_outer;
  const auto x = [&](int i) { return length * spacing_at(i / 20.0, -2.0); };
  EXPECT_LE(std::abs(x(first_outer) - spans[0]), std::abs(x(first_outer - 1) - spans[0]));
  EXPECT_LE(std::abs(x(first_outer) - spans[0]), std::abs(x(first_outer + 1) - spans[0]));
  const double xb = x(first_outer);
  for (int i = 0; i <= 20; ++i) {
    const SectionStrip& st = over[static_cast<std::size_t>(std::min(i, 19))];
    const double t = i == 20 ? st.t_b : st.t_a;
    const double station =
        (st.segment == 0 ? 0.0 : spans[0]) + t * spans[static_cast<std::size_t>(st.segment)];
    const double expected =
        i <= first_outer ? x(i) / xb * spans[0] : spans[0] + (x(i) - xb) / (length - xb) * spans[1];
    EXPECT_NEAR(station, expected, 1e-12 * length) << "edge " << i;
  }
  // Widths fall towards the tip across the break as well; per segment they jump at it.
  const auto jump = [&](const std::vector<SectionStrip>& st) {
    for (std::size_t j = 1; j < st.size(); ++j)
      if (st[j].segment != st[j - 1].segment) return st[j].width / st[j - 1].width;
    return 0.0;
  };
  EXPECT_LT(jump(over), 1.3);
  s.spacing_over_span = false;
  const std::vector<SectionStrip> per_segment = section_strips(s);
  EXPECT_GT(jump(per_segment), 3.0);
  // The same area either way (to the strips' own chord axes, which turn with the washout).
  double a = 0.0, b = 0.0;
  for (const SectionStrip& st : over) a += st.area;
  for (const SectionStrip& st : per_segment) b += st.area;
  EXPECT_NEAR(a, b, 1e-6 * b);
}

TEST(Sections, OneSpacingOverTheSpanNeedsTheSurfacesStrips) {
  const auto message = [](const std::string& text) {
    try {
      inline_model(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string text = sectioned_wing(0, "spacing_over = \"span\"");
  text.erase(text.find("strips = 0\n"), 11);
  EXPECT_THAT(message(text), HasSubstr("expected strips (the surface's total) with "
                                       "spacing_over = \"span\""));
  text = sectioned_wing(10, "spacing_over = \"span\"");
  text.replace(text.find("incidence_deg = 2"), 17, "incidence_deg = 2\nstrips = 3");
  EXPECT_THAT(message(text), HasSubstr("expected no strips or spacing of its own"));
  EXPECT_THAT(message(sectioned_wing(10, "spacing_over = \"every\"")), HasSubstr("spacing_over"));
}

// docs/model-format.md's worked example, as printed there: 9.6 m^2, 6 + 4 strips, the aileron
// on the four outer strips of each half, and what the dihedral edits make of its break.
TEST(Sections, TheDocumentedExample) {
  const std::string wing = R"(
[[surface]]
name = "wing"
role = "wing"
airfoil = "cambered"
strips = 10
spacing = "cosine"
[[surface.section]]
leading_edge_m = [0.0, 0.0, 0.0]
chord_m = 1.2
incidence_deg = 3.0
[[surface.section]]
leading_edge_m = [-0.24, 3.0, 0.0]
chord_m = 0.96
incidence_deg = 2.2
[[surface.section.control]]
name = "aileron"
hinge_xc = 0.75
mirror_sign = -1
[[surface.section]]
leading_edge_m = [-0.4, 4.9924, -0.1743]
chord_m = 0.6
incidence_deg = 1.0
[[surface.section.control]]
name = "aileron"
hinge_xc = 0.75
mirror_sign = -1
)";
  const std::string model = std::string(three_point_masses) +
                            "[[airfoil]]\nname = \"cambered\"\nfile = "
                            "\"airfoils/cambered-note.csv\"\n" +
                            wing;
  const AirframeSpec spec = inline_model(model);
  const Airframe af = compile(spec);
  EXPECT_NEAR(af.surfaces[0].area, 9.6, 0.01);
  EXPECT_EQ(segment_strips(spec.surfaces[0]), (std::vector<int>{6, 4}));
  EXPECT_EQ(af.control_panels.size(), 8u);
  // The leading edges are level inboard and 5 deg up outboard; the segments' dihedral is their
  // quarter-chord lines', which taper at incidence tilts by 0.12 and 0.19 deg.
  EXPECT_NEAR(segment_dihedral(spec.surfaces[0], 0) / units::deg, 0.12, 0.005);
  EXPECT_NEAR(segment_dihedral(spec.surfaces[0], 1) / units::deg, 5.19, 0.005);
  const AirframeSpec three = with_dihedral(spec, 3.0 * units::deg, {"test"});
  EXPECT_NEAR(segment_dihedral(three.surfaces[0], 0) / units::deg, 3.0, 1e-12);
  EXPECT_NEAR(segment_dihedral(three.surfaces[0], 1) / units::deg, 8.06, 0.005);
  const AirframeSpec seven = edited(
      spec, resolve_overrides(spec, {{"surface.wing.section.1.dihedral_deg", 7.0, "--set"}}));
  EXPECT_NEAR(segment_dihedral(seven.surfaces[0], 1) / units::deg, 7.0, 1e-12);
}

// The lattice flies the sections' own strips: each with the twist of the strip theory's panel
// and the airfoil of the nearer section.
TEST(Sections, TheLatticeHasTheTwistAndAirfoilsOfTheStrips) {
  std::string text = sectioned_wing(10);
  // A second airfoil at the tip section.
  text.replace(text.find("[[mass]]"), 0, "[[airfoil]]\nname = \"tip\"\nnaca = \"0012\"\n");
  const std::string tip = "leading_edge_m = [-0.5, 5, -0.4]";
  text.replace(text.find(tip) + tip.size(), 0, "\nairfoil = \"tip\"");
  AirframeSpec spec = inline_model(text);
  spec.aerodynamics = AeroModel::vortex_lattice;
  const Airframe af = compile(spec);
  const VortexLattice& L = *af.lattice;
  ASSERT_EQ(L.strips(), 20u);
  const std::vector<SectionStrip> strips = section_strips(spec.surfaces[0]);
  for (std::size_t j = 0; j < 10; ++j) {
    EXPECT_TRUE(near_all(L.strip_chord_b[j], af.panels[j].e_chord_b, 0.0, 1e-15)) << j;
    EXPECT_TRUE(near_all(L.strip_normal_b[j], af.panels[j].e_normal_b, 0.0, 1e-15)) << j;
    EXPECT_EQ(L.strip_airfoil[j], af.panels[j].airfoil) << j;
    // The outer segment's strips nearer the tip take the tip's airfoil.
    const bool near_tip = strips[j].segment == 1 && strips[j].t_cp >= 0.5;
    EXPECT_EQ(af.panels[j].airfoil, near_tip ? 1 : 0) << j;
    EXPECT_NEAR(L.strip_area[j], af.panels[j].area, 1e-12) << j;
  }
  // Washout: the lattice's tip strips have a smaller angle of attack than its root strips.
  EXPECT_GT(std::asin(-L.strip_chord_b[0].z()), std::asin(-L.strip_chord_b[9].z()));
}

// The drawings' outlines of the panels are their strips' trapezoids: the quadrilateral's area
// (half the cross product of its diagonals) is the panel's, its two edge chords average to the
// panel's chord.
TEST(Sections, PanelOutlinesAreTheStripsTrapezoids) {
  const Airframe af = inline_airframe(sectioned_wing(10));
  ASSERT_EQ(af.panel_outlines.size(), af.panels.size());
  for (const PanelOutline& o : af.panel_outlines) {
    const Panel& p = af.panels[static_cast<std::size_t>(o.panel)];
    const std::array<Vec3, 4>& c = o.corners_b;
    const double area = 0.5 * (c[2] - c[0]).cross(c[3] - c[1]).norm();
    // Twist makes the edge chords not quite parallel: the area to 1e-4 relative.
    EXPECT_TRUE(near(area, p.area, 1e-4)) << o.panel;
    EXPECT_TRUE(near((c[0] - c[3]).norm() + (c[1] - c[2]).norm(), 2.0 * p.chord, 1e-12)) << o.panel;
  }
  // Generators keep their rectangles (no outline).
  EXPECT_TRUE(bundled_airframe().panel_outlines.empty());
}

}  // namespace airplane::test
