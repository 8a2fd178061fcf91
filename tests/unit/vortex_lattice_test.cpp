// The vortex lattice against closed-form theory (docs/equations.md, "Vortex lattice"; the
// sources of each comparison are named above it) and its own defining properties.
#include "airplane/aero/vortex_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aero/lattice_influence.hpp"
#include "support/test_support.hpp"

namespace airplane {
namespace {

using test::near;
constexpr double pi = std::numbers::pi;

// A thin-airfoil section: cl = a0 (alpha - alpha0) round the whole circle, no drag.
AirfoilTable linear_section(double a0, double alpha0) {
  std::vector<double> al, cl, cd;
  for (int i = 0; i <= 720; ++i) {
    const double a = -pi + i * pi / 360.0;
    al.push_back(a);
    cl.push_back(a0 * (a - alpha0));
    cd.push_back(0.0);
  }
  return AirfoilTable("linear", al, cl, cd);
}

// The zero-lift angle the wings of these tests fly at: the free stream is along body x, the
// direction of the wake, and the section's camber gives the angle of attack.
constexpr double alpha_test = 2.0 * pi / 180.0;

struct WingResult {
  double CL, CLa, CDi, AR, S;
};

// A mirrored wing of span 1 m: lift, lift slope and Trefftz-plane induced drag at alpha_test.
WingResult wing(double AR, ChordLaw law, int strips, int chordwise, double taper = 1.0,
                double sweep_qc = 0.0, double a0 = 2.0 * pi) {
  const std::vector<AirfoilTable> tables{linear_section(a0, -alpha_test)};
  LatticeSurface s;
  const double b = 1.0, S = b * b / AR;
  s.chord_law = law;
  s.taper = taper;
  s.root_chord = law == ChordLaw::elliptic ? 4.0 * S / (pi * b) : 2.0 * S / (b * (1.0 + taper));
  s.tip_qc_b = Vec3(-0.5 * b * std::tan(sweep_qc), 0.5 * b, 0.0);
  s.strips = strips;
  s.chordwise = chordwise;
  const VortexLattice L = build_lattice({s}, tables);
  double area = 0.0;
  for (double a : L.strip_area) area += a;
  const LatticeSolution sol = lattice_solution(L, tables, Vec3(1, 0, 0), Vec3::Zero(), 1.0);
  const double CL = -sol.F_b.z() / (0.5 * area);
  // The linear lattice's lift is proportional to sin(alpha) (normal-velocity condition).
  return {CL, CL / std::sin(alpha_test), sol.trefftz_drag / (0.5 * area), b * b / area, area};
}

// Helmbold's lifting-surface approximation (Helmbold 1942; e.g. Anderson, Aircraft Performance
// and Design, eq. 2.18a) and Prandtl's lifting line for the elliptic wing.
double helmbold(double a0, double AR) {
  return a0 * AR / (a0 / pi + std::sqrt(AR * AR + (a0 / pi) * (a0 / pi)));
}
double lifting_line(double a0, double AR) { return a0 / (1.0 + a0 / (pi * AR)); }

TEST(VortexLattice, HorseshoeBoundLegIsTheInfiniteLineNearItsMiddle) {
  // A 1000 m bound leg seen from 1 m behind its middle: (cos t1 - cos t2) / (4 pi h), down
  // (+z) for a leg along +y, plus each trailing leg's (1 + cos t) / (4 pi 500) (Katz & Plotkin
  // eq. 2.68).
  const Vec3 v = horseshoe_velocity(Vec3(-1, 0, 0), Vec3(0, -500, 0), Vec3(0, 500, 0), 0.0);
  const double r = std::sqrt(500.0 * 500.0 + 1.0);
  const double bound = 2.0 * 500.0 / r / (4.0 * pi),
               trailing = (1.0 + 1.0 / r) / (4.0 * pi * 500.0);
  EXPECT_TRUE(near(v.z(), bound + 2.0 * trailing, 1e-12));
  EXPECT_TRUE(near(v.x(), 0.0, 0.0, 1e-12));
  EXPECT_TRUE(near(v.y(), 0.0, 0.0, 1e-12));
}

TEST(VortexLattice, HorseshoeTrailingLegFarDownstreamIsTheInfiniteLine) {
  // Far behind the bound leg each trailing leg acts as an infinite line: 1/(2 pi h).
  const Vec3 v = horseshoe_velocity(Vec3(-1e6, 1, 0), Vec3(0, 0, 0), Vec3(0, 2, 0), 0.0);
  EXPECT_TRUE(near(v.z(), 2.0 * 1.0 / (2.0 * pi * 1.0), 1e-6));
}

TEST(VortexLattice, HorseshoeCoreBoundsTheVelocityOnTheLine) {
  const Vec3 on = horseshoe_velocity(Vec3(0, 1, 0), Vec3(0, 0, 0), Vec3(0, 2, 0), 0.01);
  EXPECT_TRUE(on.allFinite());
  // A point 0.01 m off the leg with a 0.01 m Scully core: half the line vortex's speed.
  const Vec3 v = horseshoe_velocity(Vec3(-0.01, 1, 0), Vec3(0, -1e3, 0), Vec3(0, 1e3, 0), 0.01);
  EXPECT_TRUE(near(v.z(), 0.5 / (2.0 * pi * 0.01), 1e-3));
}

// The vectorised influence kernel (aero/lattice_influence.hpp) is the scalar law: at points
// all round a swept, canted horseshoe, on its bound leg's line (core and no core), on a
// trailing leg's line and at a corner, each component within 1e-13 of the largest.
TEST(VortexLattice, HorseshoeFieldIsTheScalarLawEverywhere) {
  const Vec3 a(0.3, -1.0, 0.1), b(-0.2, 1.5, 0.4);
  std::vector<Vec3> p{a, b, 0.5 * (a + b), a - Vec3(2.0, 0.0, 0.0), Vec3(-1e4, 0.2, 0.0)};
  for (int i = 0; i < 40; ++i)
    p.emplace_back(std::sin(1.7 * i) * 3.0, std::cos(2.3 * i) * 2.0, std::sin(0.9 * i + 1.0));
  Eigen::ArrayXd rc2(static_cast<Eigen::Index>(p.size()));
  for (Eigen::Index i = 0; i < rc2.size(); ++i)
    rc2(i) = i % 3 == 0 ? 0.0 : 1e-4 * static_cast<double>(1 + i % 5);
  const LatticePoints points(p);
  std::vector<Vec3> field(p.size());
  horseshoe_field(points, a, b, rc2, [&](Eigen::Index i, double u, double v, double w) {
    field[static_cast<std::size_t>(i)] = Vec3(u, v, w);
  });
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 ref = horseshoe_velocity(p[i], a, b, std::sqrt(rc2(static_cast<Eigen::Index>(i))));
    ASSERT_TRUE(field[i].allFinite()) << i;
    const double scale = std::max(ref.cwiseAbs().maxCoeff(), 1e-300);
    EXPECT_LE((field[i] - ref).cwiseAbs().maxCoeff(), 1e-13 * scale) << "point " << i;
  }
}

// Elliptic wing, induced drag in the Trefftz plane: C_Di = C_L^2 / (pi AR e), e = 1 for the
// elliptic loading (Prandtl; Katz & Plotkin Sec. 8.1). Cosine spacing with control points at
// the theta midpoints reproduces it; within 1 %.
TEST(VortexLattice, EllipticWingSpanEfficiencyIsOne) {
  for (double AR : {6.0, 10.0}) {
    const WingResult r = wing(AR, ChordLaw::elliptic, 24, 4);
    const double e = r.CL * r.CL / (pi * r.AR * r.CDi);
    EXPECT_TRUE(near(e, 1.0, 0.01)) << "AR " << AR;
  }
}

// The circular wing (AR 4/pi) has an exact lifting-surface solution, C_L_alpha = 1.790 per rad
// (Kinner 1937; quoted by Jordan, "On lifting wings with parabolic tips", ZAMM 1974): within 1 %.
TEST(VortexLattice, CircularWingMatchesKinnersExactLiftSlope) {
  const WingResult r = wing(4.0 / pi, ChordLaw::elliptic, 24, 8);
  EXPECT_TRUE(near(r.CLa, 1.790, 0.01));
}

// Elliptic wings of AR 6 and 10 against Helmbold's closed form. Helmbold itself lies 2.2 %
// above Kinner's exact value at AR 1.27 (1.830 against 1.790) and tends to the lifting line as
// AR grows; the lattice is 1.7 % below it at AR 10 and 2.9 % below at AR 6 (docs/vortex-
// lattice.md), so AR 10 is held to the 2 % and AR 6 to 3 %.
TEST(VortexLattice, EllipticWingLiftSlopeNearHelmbold) {
  EXPECT_TRUE(near(wing(10.0, ChordLaw::elliptic, 24, 8).CLa, helmbold(2 * pi, 10.0), 0.02));
  EXPECT_TRUE(near(wing(6.0, ChordLaw::elliptic, 24, 8).CLa, helmbold(2 * pi, 6.0), 0.03));
}

// As AR grows the lifting-surface slope tends to Prandtl's lifting line a0 / (1 + a0/(pi AR)),
// from below: at AR 40 within 1 % (the lattice: -0.3 %); at AR 20 within 1 % of Helmbold
// (-0.65 %) and 1.5 % of the lifting line (-1.1 %).
TEST(VortexLattice, HighAspectRatioTendsToTheLiftingLine) {
  const double a0 = 2 * pi;
  const WingResult r40 = wing(40.0, ChordLaw::elliptic, 24, 4);
  EXPECT_TRUE(near(r40.CLa, lifting_line(a0, 40.0), 0.01));
  EXPECT_LT(r40.CLa, lifting_line(a0, 40.0));
  const WingResult r20 = wing(20.0, ChordLaw::elliptic, 24, 4);
  EXPECT_TRUE(near(r20.CLa, helmbold(a0, 20.0), 0.01));
  EXPECT_TRUE(near(r20.CLa, lifting_line(a0, 20.0), 0.015));
  EXPECT_LT(r20.CLa, lifting_line(a0, 20.0));
  // And the gap shrinks with AR.
  EXPECT_LT(lifting_line(a0, 40.0) - r40.CLa, lifting_line(a0, 20.0) - r20.CLa);
}

// Slender-wing theory (R. T. Jones, NACA TR-835, 1946): C_L_alpha = pi AR / 2 as AR -> 0.
// Rectangular wings of AR 0.5 and 1: within 10 %.
TEST(VortexLattice, LowAspectRatioNearSlenderWingTheory) {
  for (double AR : {0.5, 1.0}) {
    const WingResult r = wing(AR, ChordLaw::linear, 16, 8);
    EXPECT_TRUE(near(r.CLa, pi * AR / 2.0, 0.10)) << "AR " << AR;
  }
}

// A swept, tapered wing against Kuchemann's extension of Helmbold's formula with the half-chord
// sweep (Anderson, Aircraft Performance and Design, eq. 2.19): AR 5, taper 0.5, quarter-chord
// sweep 30 deg. The formula is an approximation of lifting-surface results (its author quotes a
// few per cent); within 5 %. Sweep lowers the slope against the unswept wing of the same AR.
TEST(VortexLattice, SweptTaperedWingNearKuchemann) {
  const double AR = 5.0, taper = 0.5, sweep_qc = 30.0 * pi / 180.0;
  const WingResult r = wing(AR, ChordLaw::linear, 24, 8, taper, sweep_qc);
  // tan of the half-chord sweep from the quarter chord's: tan L_c/2 = tan L_c/4 - (4/AR)(1/4)
  // (1 - taper)/(1 + taper).
  const double tan_half = std::tan(sweep_qc) - (1.0 / AR) * (1.0 - taper) / (1.0 + taper);
  const double k = 2 * pi * std::cos(std::atan(tan_half)) / (pi * AR);
  const double kuchemann = 2 * pi * std::cos(std::atan(tan_half)) / (std::sqrt(1 + k * k) + k);
  EXPECT_TRUE(near(r.CLa, kuchemann, 0.05));
  EXPECT_LT(r.CLa, wing(AR, ChordLaw::linear, 24, 8, taper, 0.0).CLa);
}

// Roll damping of the elliptic wing by the lifting line: C_l_p = -(a0/8) AR / (AR + 2 a0/pi)
// (the antisymmetric Fourier term A2 of the monoplane equation; docs/equations.md). The
// lifting-surface correction of the antisymmetric load is larger than that of the lift (the
// lattice: -2.8 % at AR 20); at AR 40 within 2 %, and smaller in magnitude.
TEST(VortexLattice, EllipticRollDampingNearTheLiftingLine) {
  const double a0 = 2 * pi, AR = 40.0;
  const std::vector<AirfoilTable> tables{linear_section(a0, 0.0)};
  LatticeSurface s;
  const double b = 1.0, S = b * b / AR;
  s.chord_law = ChordLaw::elliptic;
  s.root_chord = 4.0 * S / (pi * b);
  s.tip_qc_b = Vec3(0, 0.5 * b, 0);
  s.strips = 24;
  s.chordwise = 4;
  const VortexLattice L = build_lattice({s}, tables);
  double area = 0.0;
  for (double a : L.strip_area) area += a;
  const double V = 1.0, p = 0.01 * 2.0 * V / b;  // p b / (2V) = 0.01
  const LatticeSolution sol = lattice_solution(L, tables, Vec3(V, 0, 0), Vec3(p, 0, 0), 1.0);
  const double Clp = sol.M_b.x() / (0.5 * area * b) / 0.01;
  const double ll = -(a0 / 8.0) * AR / (AR + 2.0 * a0 / pi);
  EXPECT_TRUE(near(Clp, ll, 0.02));
  EXPECT_LT(std::abs(Clp), std::abs(ll));
}

// The note's wing alone (rectangular, AR 7.06, section slope 5.3285 per rad) against AVL 3.32
// on the same geometry (tests/data/avl/README.md: wing alone, Gamma = 0, C_L = 0, stability
// axes): C_l_p = -0.4522. AVL's lattice (24 cosine strips a side, 10 chordwise) and ours
// differ in the control points' spanwise place and the vortex core; within 2 %.
TEST(VortexLattice, RectangularWingRollDampingMatchesAvl) {
  const double a0 = 5.3285, ft = 0.3048;
  const std::vector<AirfoilTable> tables{linear_section(a0, 0.0)};
  LatticeSurface s;
  const double b = 33.3 * ft, S = 157.0 * ft * ft;
  s.root_chord = S / b;
  s.tip_qc_b = Vec3(0, 0.5 * b, 0);
  s.strips = 24;
  s.chordwise = 10;
  const VortexLattice L = build_lattice({s}, tables);
  const double V = 50.0, pbar = 0.01;
  const LatticeSolution sol =
      lattice_solution(L, tables, Vec3(V, 0, 0), Vec3(pbar * 2 * V / b, 0, 0), 1.0);
  const double Clp = sol.M_b.x() / (0.5 * V * V * S * b) / pbar;
  EXPECT_TRUE(near(Clp, -0.4522, 0.02));
}

// A symmetric wing in symmetric flight has no side force, rolling or yawing moment.
TEST(VortexLattice, SymmetricFlightHasNoLateralLoads) {
  const std::vector<AirfoilTable> tables{linear_section(2 * pi, -0.05)};
  LatticeSurface s;
  s.tip_qc_b = Vec3(-0.2, 3.0, -0.3);  // swept, with dihedral
  s.root_chord = 1.0;
  s.taper = 0.4;
  const VortexLattice L = build_lattice({s}, tables);
  Vec3 F, M;
  lattice_wrench(L, tables, Vec3(30, 0, 2), Vec3(0, 0.1, 0), 1.2, F, M);
  EXPECT_TRUE(near(F.y(), 0.0, 0.0, 1e-9 * F.norm()));
  EXPECT_TRUE(near(M.x(), 0.0, 0.0, 1e-9 * M.norm()));
  EXPECT_TRUE(near(M.z(), 0.0, 0.0, 1e-9 * M.norm()));
  EXPECT_LT(F.z(), 0.0);  // lift up
}

// The fast evaluation and the detailed one agree; the linear range takes no decambering step.
TEST(VortexLattice, WrenchEqualsSolution) {
  const std::vector<AirfoilTable> tables{linear_section(2 * pi, -0.05)};
  LatticeSurface s;
  s.tip_qc_b = Vec3(0, 4.0, 0);
  const VortexLattice L = build_lattice({s}, tables);
  Vec3 F, M;
  const Vec3 v(40, 3, 2), w(0.2, -0.1, 0.3);
  lattice_wrench(L, tables, v, w, 1.1, F, M);
  const LatticeSolution sol = lattice_solution(L, tables, v, w, 1.1);
  EXPECT_EQ(sol.iterations, 0);
  EXPECT_TRUE(test::near_all(F, sol.F_b, 1e-14, 1e-12));
  EXPECT_TRUE(test::near_all(M, sol.M_b, 1e-14, 1e-12));
}

// A horseshoe acts on another surface through a core of a quarter of its strip's chord, on
// its own surface (and on surfaces of its component) through its own small core
// (docs/equations.md, "Biot-Savart with a core"). A wing cut at half span into two surfaces of
// one component is the same lattice as the whole wing; as two components, the cores between
// the pieces change its loads.
TEST(VortexLattice, OtherSurfacesSeeAQuarterChordCoreUnlessOneComponent) {
  const std::vector<AirfoilTable> tables{linear_section(2 * pi, -0.05)};
  LatticeSurface whole;
  whole.tip_qc_b = Vec3(0, 2.0, 0);
  whole.root_chord = 0.4;
  whole.strips = 8;
  whole.spanwise_spacing = LatticeSpacing::equal;
  LatticeSurface inner = whole, outer = whole;
  inner.tip_qc_b = Vec3(0, 1.0, 0);
  outer.root_qc_b = Vec3(0, 1.0, 0);
  inner.strips = outer.strips = 4;
  const VortexLattice L1 = build_lattice({whole}, tables);
  for (std::size_t m = 0; m < L1.elements(); ++m)
    EXPECT_DOUBLE_EQ(L1.other_surface_core_radius[m], 0.25 * 0.4);
  EXPECT_LT(L1.core_radius.front(), 0.01 * 0.4);
  const Vec3 v(40, 2, 1.5), w(0.3, -0.1, 0.2);
  Vec3 F1, M1, F2, M2, F3, M3;
  lattice_wrench(L1, tables, v, w, 1.2, F1, M1);
  inner.component = outer.component = 0;
  lattice_wrench(build_lattice({inner, outer}, tables), tables, v, w, 1.2, F2, M2);
  EXPECT_TRUE(test::near_all(F2, F1, 1e-12, 1e-12));
  EXPECT_TRUE(test::near_all(M2, M1, 1e-12, 1e-12));
  inner.component = outer.component = -1;
  lattice_wrench(build_lattice({inner, outer}, tables), tables, v, w, 1.2, F3, M3);
  EXPECT_GT(std::abs(F3.z() - F1.z()), 1e-3 * std::abs(F1.z()));
}

// An opposed pair of a cambered section is one symmetric sheet with twice the slope: no side
// force without sideslip, and the same loads as a single symmetric surface with twice the
// section slope.
TEST(VortexLattice, OpposedPairIsOneSheetWithTwiceTheSlope) {
  const double a0 = 5.0;
  const std::vector<AirfoilTable> tables{linear_section(a0, -0.05), linear_section(2 * a0, 0.0)};
  LatticeSurface fin;
  fin.root_qc_b = Vec3(-5, 0, 0.5);
  fin.tip_qc_b = Vec3(-5, 0, -1.0);
  fin.e_normal_b = -Vec3::UnitY();
  fin.mirror = false;
  fin.root_chord = 1.5;
  fin.opposed_pair = true;
  LatticeSurface single = fin;
  single.opposed_pair = false;
  single.airfoil = 1;
  const VortexLattice Lp = build_lattice({fin}, tables), Ls = build_lattice({single}, tables);
  Vec3 F, M, Fs, Ms;
  lattice_wrench(Lp, tables, Vec3(40, 0, 1), Vec3::Zero(), 1.2, F, M);
  EXPECT_TRUE(near(F.y(), 0.0, 0.0, 1e-10));
  lattice_wrench(Lp, tables, Vec3(40, 2, 1), Vec3(0, 0, 0.1), 1.2, F, M);
  lattice_wrench(Ls, tables, Vec3(40, 2, 1), Vec3(0, 0, 0.1), 1.2, Fs, Ms);
  EXPECT_TRUE(test::near_all(F, Fs, 1e-9, 1e-9));
  EXPECT_TRUE(test::near_all(M, Ms, 1e-9, 1e-9));
}

// The note's table stalls near 15 deg: beyond it the decambering makes every strip's lattice
// lift equal the table's at its effective angle, and the wing's lift falls below the linear
// lattice's; below it nothing is decambered.
TEST(VortexLattice, DecamberingFollowsTheTableThroughStall) {
  const Airframe note = test::bundled_airframe();
  const std::vector<AirfoilTable>& tables = note.airfoils;
  LatticeSurface s;
  s.tip_qc_b = Vec3(0, 5.0, 0);
  s.root_chord = 1.4;
  s.strips = 12;
  const VortexLattice L = build_lattice({s}, tables);
  const double V = 40.0;
  const auto at = [&](double alpha) {
    return lattice_solution(L, tables, V * Vec3(std::cos(alpha), 0, std::sin(alpha)), Vec3::Zero(),
                            1.2);
  };
  EXPECT_EQ(at(4.0 * pi / 180).iterations, 0);
  const LatticeSolution stalled = at(20.0 * pi / 180);
  EXPECT_GT(stalled.iterations, 0);
  for (Eigen::Index j = 0; j < stalled.strip_cl.size(); ++j) {
    EXPECT_TRUE(near(stalled.strip_cl(j), tables[0].at(stalled.strip_alpha(j)).cl, 0.0, 1e-9));
    EXPECT_GT(stalled.strip_decamber(j), 0.0);
  }
  // The lift at 20 deg is below the straight line's extrapolation from 4 deg.
  const double L4 = -at(4.0 * pi / 180).F_b.z(), L20 = -stalled.F_b.z();
  EXPECT_LT(L20, L4 * (20.0 + 2.9) / (4.0 + 2.9));
}

}  // namespace
}  // namespace airplane

namespace airplane {
namespace {

// Near the sections' maximum lift the decambering's Newton step could cycle between the sides
// of the table's peak (cessna150-controls at alpha 15.3 deg: the residual alternated between
// 0.016 and 0.022 for 30 steps); the line search makes it converge there. Wherever it does not
// converge, the solution says so, lattice_fault() says why and the thread's LatticeFailures
// count it; wherever it does, every strip's lift is its table's.
TEST(VortexLattice, DecamberingConvergesThroughTheStallOrSaysItDidNot) {
  AirframeSpec spec = test::bundled("cessna150-controls");
  spec.aerodynamics = AeroModel::vortex_lattice;
  const Airframe af = compile(spec);
  const VortexLattice& L = *af.lattice;
  int converged = 0, failed = 0;
  lattice_failures() = {};
  for (double deg = 10.0; deg <= 40.0; deg += 0.25) {
    const double a = deg * pi / 180.0;
    const Vec3 v(30.0 * std::cos(a), 0.0, 30.0 * std::sin(a));
    const LatticeSolution s = lattice_solution(L, af.airfoils, v, Vec3::Zero(), 1.2);
    const std::string fault = lattice_fault(af, v, Vec3::Zero(), 1.2, Controls{});
    if (s.converged) {
      ++converged;
      EXPECT_TRUE(s.F_b.allFinite() && s.M_b.allFinite()) << deg;
      EXPECT_LE(s.decamber_residual, 1e-10) << deg;
      EXPECT_TRUE(fault.empty()) << deg;
    } else {
      ++failed;
      EXPECT_GT(s.decamber_residual, 1e-10) << deg;
      EXPECT_NE(fault.find("did not converge"), std::string::npos) << deg << ": " << fault;
    }
    if (deg <= 16.0) {
      EXPECT_TRUE(s.converged) << deg << ": residual " << s.decamber_residual;
    }
  }
  // Both branches are met: deep in the stall (about half the angles here, at 30 m/s) the
  // decambering does not converge.
  EXPECT_GT(converged, 0);
  EXPECT_GT(failed, 0);
  // Each failed angle counted twice (the solution and lattice_fault()'s), the worst kept.
  EXPECT_EQ(lattice_failures().count, 2 * failed);
  EXPECT_GT(lattice_failures().residual, 1e-10);
}

}  // namespace
}  // namespace airplane
