// AVL models as airframes: the axes, units, transformations and masses of an import checked
// against independent arithmetic in AVL's own axes; our models exported and imported back
// give the same airframe; AVL's keywords survive an import and an export.

#include "airplane/io/avl_model.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numbers>

#include "airplane/airframe.hpp"
#include "airplane/bundled_models.hpp"
#include "airplane/dynamics.hpp"
#include "airplane/io/model_file.hpp"
#include "airplane/mass.hpp"
#include "airplane/trim.hpp"
#include "airplane/units.hpp"

namespace airplane {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path models = std::filesystem::path(AIRPLANE_TEST_DATA_DIR) / "avl-models";

const SurfaceSpec& surface(const AirframeSpec& s, const std::string& name) {
  for (const SurfaceSpec& x : s.surfaces)
    if (x.name == name) return x;
  throw std::runtime_error("no surface " + name);
}

TEST(AvlImport, AxesUnitsAndRolesOfTheRectangularWing) {
  const AvlImport im = read_avl_model(models / "rect-tail.avl");
  ASSERT_TRUE(im.has_mass);
  const AirframeSpec& s = im.spec;
  ASSERT_EQ(s.surfaces.size(), 3u);
  const SurfaceSpec& wing = surface(s, "Wing");
  EXPECT_EQ(wing.role, SurfaceRole::wing);
  EXPECT_TRUE(wing.mirror);
  EXPECT_EQ(wing.strips, 12);
  EXPECT_EQ(wing.lattice_chordwise, 6);
  ASSERT_EQ(wing.sections.size(), 2u);
  // ANGLE 2 deg on every section; the tip's Y = 5 is our y = 5.
  EXPECT_DOUBLE_EQ(wing.sections[1].incidence, 2.0 * units::deg);
  EXPECT_EQ(wing.sections[1].leading_edge, Vec3(0.0, 5.0, 0.0));
  const SurfaceSpec& stab = surface(s, "Stab");
  EXPECT_EQ(stab.role, SurfaceRole::htail);
  // X = 4.5 downstream, Z = 0.1 up: x = -4.5, z = -0.1.
  EXPECT_EQ(stab.sections[0].leading_edge, Vec3(-4.5, 0.0, -0.1));
  EXPECT_DOUBLE_EQ(stab.sections[0].incidence, -1.0 * units::deg);
  ASSERT_EQ(stab.sections[0].controls.size(), 1u);
  EXPECT_EQ(stab.sections[0].controls[0].name, "elevator");
  EXPECT_DOUBLE_EQ(stab.sections[0].controls[0].hinge_xc, 0.6);
  EXPECT_EQ(stab.sections[0].controls[0].hinge_axis, Vec3(0.0, 1.0, 0.0));
  const SurfaceSpec& fin = surface(s, "Fin");
  EXPECT_EQ(fin.role, SurfaceRole::fin);
  EXPECT_FALSE(fin.mirror);
  // The rudder's hinge vector (0 0 1) points up: our -z.
  EXPECT_EQ(fin.sections[0].controls[0].hinge_axis, Vec3(0.0, 0.0, -1.0));

  const Airframe af = compile(s);
  EXPECT_NEAR(af.mass, 295.0, 1e-12);
  EXPECT_EQ(std::count(af.controls.begin(), af.controls.end(), "elevator"), 1);
  EXPECT_EQ(std::count(af.controls.begin(), af.controls.end(), "rudder"), 1);
  // The mass properties in AVL's axes by hand, then turned into ours: r -> R r and
  // I -> R I R^T with R = diag(-1, 1, -1).
  const AvlMass m = read_avl_mass(models / "rect-tail.mass");
  double total = 0.0;
  Vec3 moment = Vec3::Zero();
  for (const AvlMassItem& it : m.items) {
    total += it.mass;
    moment += it.mass * it.position;
  }
  const Vec3 cg_avl = moment / total;
  Mat3 I = Mat3::Zero();
  for (const AvlMassItem& it : m.items) {
    const auto& c = it.inertia;
    Mat3 own;
    own << c[0], -c[3], -c[4], -c[3], c[1], -c[5], -c[4], -c[5], c[2];
    const Vec3 d = it.position - cg_avl;
    I += own + it.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  }
  const Mat3 R = Vec3(-1.0, 1.0, -1.0).asDiagonal();
  EXPECT_LT((af.cg_datum - R * cg_avl).norm(), 1e-12);
  EXPECT_LT((af.inertia_b - R * I * R.transpose()).norm(), 1e-9 * I.norm());
  // It flies: a glide trim exists.
  const TrimResult t = trim(af, 1000.0, Environment{});
  EXPECT_TRUE(std::isfinite(t.alpha));
  EXPECT_GT(t.tas, 10.0);
}

TEST(AvlImport, UnitsOfTheMassFileScaleTheGeometry) {
  const AvlImport im = read_avl_model(models / "polyhedral-sailplane.avl");
  const Airframe af = compile(im.spec);
  // Lunit 0.0254 m: every length of the geometry scales by it against the same file read
  // without a mass file (lengths then in metres); the masses are in grams.
  const AvlImport plain =
      import_avl(read_avl(models / "polyhedral-sailplane.avl"), std::nullopt, models);
  EXPECT_NEAR(af.reference_span, 0.0254 * compile(plain.spec).reference_span,
              1e-12 * af.reference_span);
  EXPECT_NEAR(af.reference_area, 0.0254 * 0.0254 * compile(plain.spec).reference_area,
              1e-12 * af.reference_area);
  EXPECT_NEAR(af.mass, 0.657, 1e-12);
  const SurfaceSpec& wing = surface(im.spec, "Wing");
  ASSERT_EQ(wing.sections.size(), 3u);
  // The outer panel's 2.78 in rise over 20 in: a dihedral break of 7.9 deg.
  const Vec3 d = wing.sections[2].leading_edge - wing.sections[1].leading_edge;
  EXPECT_NEAR(std::atan2(-d.z(), d.y()) / units::deg, std::atan2(2.78, 20.0) / units::deg, 1e-9);
  // AFILE's camber line: a NACA 3410 mean line, so the zero-lift angle of NACA 3410's
  // thin-airfoil section (the file's thickness is laid normal to the camber line, so the
  // mid-points of its surfaces lie a little off it).
  const NacaSection naca = naca_four_digit("3410");
  ASSERT_FALSE(im.sections.empty());
  EXPECT_NEAR(im.sections[0].alpha_zero_lift, naca.alpha_zero_lift,
              0.03 * std::abs(naca.alpha_zero_lift));
  // The ailerons are declared with SgnDup -1.
  ASSERT_EQ(wing.sections[1].controls.size(), 1u);
  EXPECT_DOUBLE_EQ(wing.sections[1].controls[0].mirror_sign, -1.0);
  EXPECT_TRUE(std::isfinite(trim(af, 0.0, Environment{}).alpha));
}

TEST(AvlImport, ScaleTranslateAndAngle) {
  const AvlImport im = read_avl_model(models / "transformed.avl");
  const SurfaceSpec& wing = surface(im.spec, "Wing");
  // Xle 0.25 scaled by 2, translated by -0.5: X = 0; chord 0.5 x 2.
  EXPECT_NEAR(wing.sections[0].leading_edge.x(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(wing.sections[0].chord, 1.0);
  const SurfaceSpec& fin = surface(im.spec, "Boom-fin");
  EXPECT_TRUE(fin.mirror);
  EXPECT_DOUBLE_EQ(fin.sections[0].leading_edge.y(), 1.2);
  EXPECT_DOUBLE_EQ(fin.sections[1].leading_edge.x(), -4.6);
  const SurfaceSpec& stab = surface(im.spec, "Stab");
  EXPECT_DOUBLE_EQ(stab.sections[0].incidence, -1.0 * units::deg);
  // CLAF 1.05 on the inline coordinates.
  EXPECT_NEAR(im.sections[0].lift_slope, 1.05 * 2.0 * std::numbers::pi, 1e-12);
  EXPECT_TRUE(im.sections[0].cdcl.has_value());
  EXPECT_TRUE(std::isfinite(trim(compile(im.spec), 1000.0, Environment{}).alpha));
}

TEST(AvlImport, YDuplicateAboutAnotherPlaneMakesAnImageSurface) {
  const std::string text = R"(t
0
0 0 0
1 1 1
0 0 0
SURFACE
Pod fin
4 1 4 1
YDUPLICATE
2.0
SECTION
0 1.0 0 1 0
CONTROL
tab 1.0 0.7 0 0 1 -1
SECTION
0 1.5 1 1 0
CONTROL
tab 1.0 0.7 0 0 1 -1
)";
  const AvlImport im = import_avl(parse_avl(text, "dup.avl"), std::nullopt, ".");
  ASSERT_EQ(im.spec.surfaces.size(), 2u);
  const SurfaceSpec& image = im.spec.surfaces[1];
  EXPECT_EQ(image.name, "Pod-fin-image");
  EXPECT_FALSE(image.mirror);
  // Mirrored about Y = 2 and listed the other way: y = 2.5 (was 1.5) first, then 3.0.
  EXPECT_DOUBLE_EQ(image.sections[0].leading_edge.y(), 2.5);
  EXPECT_DOUBLE_EQ(image.sections[1].leading_edge.y(), 3.0);
  EXPECT_DOUBLE_EQ(image.sections[0].leading_edge.z(), -1.0);
  EXPECT_DOUBLE_EQ(image.sections[0].controls[0].gain, -1.0);
}

TEST(AvlImport, WithoutAMassFileTheGeometryShowsButCannotFly) {
  const AvlGeometry g = read_avl(models / "with-body.avl");
  const AvlImport im = import_avl(g, std::nullopt, models);
  EXPECT_FALSE(im.has_mass);
  EXPECT_THAT(im.spec.no_mass, HasSubstr("with-body.mass beside it or --mass"));
  bool body_noted = false;
  for (const std::string& n : im.notes)
    body_noted |= n.find("BODY 'Fuselage'") != std::string::npos;
  EXPECT_TRUE(body_noted);
  const Airframe af = compile(im.spec);
  EXPECT_FALSE(af.panels.empty());
  try {
    trim(af, 0.0, Environment{});
    FAIL() << "trimmed a model without masses";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot trim: "));
    EXPECT_THAT(e.what(), HasSubstr("has no mass file"));
  }
}

// The mass file's units by name (avl_doc.txt: Lunit is a multiple of the named unit) and its
// g and rho, in the named units, as the model's defaults: rect-tail's masses and lengths
// written in feet and slugs give the same airframe as its metre file, flying in the file's
// gravity and a constant density.
TEST(AvlImport, MassFileUnitNamesGravityAndDensity) {
  const AvlGeometry metres = read_avl(models / "rect-tail.avl");
  const AvlImport si = import_avl(metres, read_avl_mass(models / "rect-tail.mass"), models);
  // The same files in feet: each length / 0.3048 (the geometry scaled by SCALE-free rewriting
  // would change the file; instead Lunit = 1/0.3048 ft is one metre), masses in slugs.
  const double m_per_ft = units::ft, kg_per_slug = units::slug;
  const std::string text = fmt::format(
      "Lunit = {} ft\nMunit = {} slug\nTunit = 1.0 s\ng = 32.0\nrho = 0.002\n"
      "80.0 -1.2 0.0 0.0 2 3 3\n90.0 0.3 0.0 -0.3 10 10 5\n40.0 1.0 0.0 -0.1\n"
      "15.0 3.0 0.0 0.0\n10.0 4.6 0.0 0.2 1 0.5 0.6 0 0.1 0\n30.0 0.4 2.5 0.0 60 2 62\n"
      "30.0 0.4 -2.5 0.0 60 2 62\n",
      1.0 / m_per_ft, 1.0 / kg_per_slug);
  const AvlImport ft = import_avl(metres, parse_avl_mass(text, "rect-tail-ft.mass"), models);
  const Airframe a = compile(si.spec), b = compile(ft.spec);
  EXPECT_NEAR(b.mass, a.mass, 1e-12 * a.mass);
  EXPECT_NEAR(b.reference_area, a.reference_area, 1e-12 * a.reference_area);
  EXPECT_LT((b.inertia_b - a.inertia_b).norm(), 1e-12 * a.inertia_b.norm());
  // g = 9.81 m/s^2 and rho = 1.225 kg/m^3 in the metre file; 32 ft/s^2 and 0.002 slug/ft^3.
  EXPECT_DOUBLE_EQ(a.gravity, 9.81);
  ASSERT_TRUE(a.density.has_value());
  EXPECT_DOUBLE_EQ(*a.density, 1.225);
  EXPECT_NEAR(b.gravity, 32.0 * m_per_ft, 1e-12);
  ASSERT_TRUE(b.density.has_value());
  EXPECT_NEAR(*b.density, 0.002 * kg_per_slug / (m_per_ft * m_per_ft * m_per_ft), 1e-12);
  // The density is the same at every altitude: the trims at sea level and at 3 km agree.
  const TrimResult low = trim(a, 0.0), high = trim(a, 3000.0);
  EXPECT_DOUBLE_EQ(high.tas, low.tas);
  EXPECT_DOUBLE_EQ(low.q, 0.5 * 1.225 * low.tas * low.tas);
  // The flight's own environment overrides the model's: weight 2x -> q 2x at the same alpha.
  Environment heavier;
  heavier.g = 2.0 * 9.81;
  EXPECT_NEAR(trim(a, 0.0, heavier).q, 2.0 * low.q, 1e-9 * low.q);
  // The model file written by `airplane import` keeps both.
  const std::string model = imported_model_files(si, "rect-tail.avl", "rect-tail-airfoils").model;
  EXPECT_THAT(model, HasSubstr("\n[environment]  # "));
  EXPECT_THAT(model, HasSubstr("\ngravity_m_s2 = 9.81"));
  EXPECT_THAT(model, HasSubstr("\ndensity_kg_m3 = 1.225"));
}

// AVL takes an item's own tensor as given (runs/bd.mass has items with Ixx = 0 and
// Iyy < Izz, which no body has): so does the import, saying so, and the model file it writes
// reads back; a tensor with a negative principal moment is still refused.
TEST(AvlImport, AnItemsInertiaIsTakenAsAvlTakesIt) {
  const AvlGeometry g = read_avl(models / "rect-tail.avl");
  const AvlImport im = import_avl(
      g,
      parse_avl_mass("Lunit = 1 m\n100 0 0 0 0 0.00397 0.00405 ! servo\n200 0 1 0\n200 0 -1 0\n"
                     "10 1 0 0\n",
                     "thin.mass"),
      models);
  ASSERT_EQ(im.spec.masses.size(), 4u);
  EXPECT_TRUE(im.spec.masses[0].inertia_as_given);
  EXPECT_FALSE(im.spec.masses[1].inertia_as_given);
  bool noted = false;
  for (const std::string& n : im.notes)
    noted |= n.find("item 'servo' (thin.mass:2): its own inertia is taken as given") !=
             std::string::npos;
  EXPECT_TRUE(noted);
  const Airframe af = compile(im.spec);
  EXPECT_NEAR(af.masses[0].inertia(2, 2), 0.00405, 1e-15);
  const std::string model = imported_model_files(im, "rect-tail.avl", "airfoils").model;
  EXPECT_THAT(model, HasSubstr("inertia_as_given = true"));
  AirframeSpec strict = im.spec;
  strict.masses[0].inertia_as_given = false;
  EXPECT_THROW(compile(strict), InputError);
}

// An export of a model flying in the standard atmosphere says so in the geometry, so that its
// import flies in it again; a model with a constant density exports it as rho.
TEST(AvlExport, TheEnvironmentComesBack) {
  const AirframeSpec spec = read_model(resolve_model("cessna150"));
  const AvlExport e = export_avl(spec);
  EXPECT_THAT(avl_text(e.geometry), HasSubstr("#@airplane density=standard\n"));
  const AvlImport back = import_avl(parse_avl(avl_text(e.geometry), "c.avl"),
                                    parse_avl_mass(avl_mass_text(e.mass), "c.mass"), ".");
  EXPECT_FALSE(back.spec.environment.density.has_value());
  EXPECT_EQ(compile(back.spec).gravity, units::g0);

  AirframeSpec dense = spec;
  dense.environment.density = 1.1;
  dense.environment.gravity = 9.7;
  const AvlExport d = export_avl(dense);
  EXPECT_THAT(avl_text(d.geometry), ::testing::Not(HasSubstr("density=standard")));
  const AvlImport back2 = import_avl(parse_avl(avl_text(d.geometry), "d.avl"),
                                     parse_avl_mass(avl_mass_text(d.mass), "d.mass"), ".");
  EXPECT_DOUBLE_EQ(*back2.spec.environment.density, 1.1);
  EXPECT_DOUBLE_EQ(*back2.spec.environment.gravity, 9.7);
}

// An export of ours read back: the panels (positions, areas, chords, axes) and the mass
// properties equal to 1e-9 relative.
void expect_same_airframe(const Airframe& a, const Airframe& b) {
  ASSERT_EQ(a.panels.size(), b.panels.size());
  const double scale = a.reference_span;
  for (std::size_t k = 0; k < a.panels.size(); ++k) {
    const Panel &p = a.panels[k], &q = b.panels[k];
    EXPECT_LT((p.r_cg_b - q.r_cg_b).norm(), 1e-9 * scale) << k;
    EXPECT_NEAR(p.area, q.area, 1e-9 * p.area) << k;
    EXPECT_NEAR(p.chord, q.chord, 1e-9 * p.chord) << k;
    EXPECT_LT((p.e_chord_b - q.e_chord_b).norm(), 1e-9) << k;
    EXPECT_LT((p.e_normal_b - q.e_normal_b).norm(), 1e-9) << k;
  }
  EXPECT_NEAR(a.mass, b.mass, 1e-9 * a.mass);
  EXPECT_LT((a.cg_datum - b.cg_datum).norm(), 1e-9 * scale);
  EXPECT_LT((a.inertia_b - b.inertia_b).norm(), 1e-9 * a.inertia_b.norm());
  // By name: an item's name comes back as its '!' comment, made a name of ours (a strip mass
  // 'wing.R1' as 'wing-R1').
  std::map<std::string, Vec3> ma, mb;
  for (std::size_t k = 0; k < a.masses.size(); ++k) {
    std::string n = a.mass_names[k];
    std::replace(n.begin(), n.end(), '.', '-');
    ma[n] = a.masses[k].r;
  }
  for (std::size_t k = 0; k < b.masses.size(); ++k) mb[b.mass_names[k]] = b.masses[k].r;
  ASSERT_EQ(ma.size(), mb.size());
  for (const auto& [name, r] : ma) {
    ASSERT_TRUE(mb.count(name)) << name;
    EXPECT_LT((r - mb[name]).norm(), 1e-9 * scale) << name;
  }
}

TEST(AvlExport, EveryBundledModelComesBackTheSame) {
  for (const std::string& name : bundled_model_names()) {
    SCOPED_TRACE(name);
    const AirframeSpec spec = read_model(resolve_model(name));
    const AvlExport e = export_avl(spec);
    const AvlGeometry g = parse_avl(avl_text(e.geometry), name + ".avl");
    const AvlMass m = parse_avl_mass(avl_mass_text(e.mass), name + ".mass");
    const AvlImport back = import_avl(g, m, ".");
    expect_same_airframe(compile(spec), compile(back.spec));
    for (std::size_t k = 0; k < spec.surfaces.size(); ++k) {
      EXPECT_EQ(back.spec.surfaces[k].role, spec.surfaces[k].role);
      EXPECT_EQ(back.spec.surfaces[k].opposed_pair, spec.surfaces[k].opposed_pair);
    }
  }
}

TEST(AvlExport, AnImportExportedKeepsEveryKeywordWeModel) {
  for (const char* file : {"rect-tail.avl", "flaps-ailerons.avl", "polyhedral-sailplane.avl"}) {
    SCOPED_TRACE(file);
    const AvlImport im = read_avl_model(models / file);
    const AvlExport e = export_avl(im.spec);
    const AvlGeometry g = parse_avl(avl_text(e.geometry), "out.avl");
    const AvlImport again = import_avl(g, parse_avl_mass(avl_mass_text(e.mass), "out.mass"), ".");
    ASSERT_EQ(again.spec.surfaces.size(), im.spec.surfaces.size());
    for (std::size_t k = 0; k < im.spec.surfaces.size(); ++k) {
      const SurfaceSpec &a = im.spec.surfaces[k], &b = again.spec.surfaces[k];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.role, b.role);
      EXPECT_EQ(a.mirror, b.mirror);
      ASSERT_EQ(a.sections.size(), b.sections.size());
      for (std::size_t j = 0; j < a.sections.size(); ++j) {
        const SectionSpec &x = a.sections[j], &y = b.sections[j];
        EXPECT_LT((x.leading_edge - y.leading_edge).norm(), 1e-12);
        EXPECT_NEAR(x.chord, y.chord, 1e-12);
        EXPECT_NEAR(x.incidence, y.incidence, 1e-15);
        ASSERT_EQ(x.controls.size(), y.controls.size());
        for (std::size_t c = 0; c < x.controls.size(); ++c) {
          EXPECT_EQ(x.controls[c].name, y.controls[c].name);
          EXPECT_EQ(x.controls[c].gain, y.controls[c].gain);
          EXPECT_EQ(x.controls[c].hinge_xc, y.controls[c].hinge_xc);
          EXPECT_EQ(x.controls[c].mirror_sign, y.controls[c].mirror_sign);
          EXPECT_EQ(x.controls[c].hinge_axis, y.controls[c].hinge_axis);
        }
      }
    }
    expect_same_airframe(compile(im.spec), compile(again.spec));
  }
}

}  // namespace
}  // namespace airplane
