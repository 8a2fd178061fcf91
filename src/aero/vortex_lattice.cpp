#include "airplane/aero/vortex_lattice.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "airplane/aero/aero.hpp"
#include "airplane/aero/airframe.hpp"
#include "airplane/core/error.hpp"
#include "airplane/core/units.hpp"
#include "lattice_influence.hpp"

namespace airplane {

namespace {

using Index = Eigen::Index;
constexpr double pi = std::numbers::pi;

// The core of a horseshoe where it acts on another surface, in chords of its strip: a quarter
// chord, AVL 3.32's VRCORE = 0.25 times CHORDV (Drela & Youngren, src/aic.f, VVOR; avl_doc.txt,
// "vortex-spacing rules", rule 1). A length of the surface, not of its lattice, so that the
// lattice converges as it is refined (docs/equations.md, "Biot-Savart with a core").
constexpr double other_surface_core_chords = 0.25;

// Section coefficients of a strip: the table's, or for an opposed pair (two superposed panels
// with normals +-n, which see +-alpha) the pair's sum referred to the first panel's normal:
// cl(a) - cl(-a), cd(a) + cd(-a), cm(a) - cm(-a) (docs/equations.md, "Superposed panels").
inline AirfoilCoefficients section(const AirfoilTable& t, bool opposed, double alpha) {
  const AirfoilCoefficients a = t.at(alpha);
  if (!opposed) return a;
  const AirfoilCoefficients b = t.at(-alpha);
  return {a.cl - b.cl, a.cd + b.cd, a.cm - b.cm};
}

// Span fractions of the strip edges: equal, or cosine spacing. A mirrored half is one half of
// the full span's cosine distribution y = -(b/2) cos(theta), fine at the tip only; a surface
// without a mirror image has two free edges and is fine at both.
std::vector<double> span_edges(int n, LatticeSpacing spacing, bool mirror) {
  std::vector<double> eta(static_cast<std::size_t>(n) + 1);
  for (int j = 0; j <= n; ++j) {
    const double t = static_cast<double>(j) / n;
    double e = t;
    if (spacing == LatticeSpacing::cosine)
      e = mirror ? std::sin(0.5 * pi * t) : 0.5 * (1.0 - std::cos(pi * t));
    eta[static_cast<std::size_t>(j)] = e;
  }
  eta.back() = 1.0;
  return eta;
}

// The span fraction of strip j's control point (see span_edges).
double control_fraction(int j, int n, LatticeSpacing spacing, bool mirror) {
  const double t = (j + 0.5) / n;
  if (spacing == LatticeSpacing::equal) return t;
  return mirror ? std::sin(0.5 * pi * t) : 0.5 * (1.0 - std::cos(pi * t));
}

// Chord fractions of the chordwise element edges: equal, or cosine (fine at both edges).
std::vector<double> chord_edges(int m, LatticeSpacing spacing) {
  std::vector<double> xi(static_cast<std::size_t>(m) + 1);
  for (int i = 0; i <= m; ++i) {
    const double t = static_cast<double>(i) / m;
    xi[static_cast<std::size_t>(i)] =
        spacing == LatticeSpacing::cosine ? 0.5 * (1.0 - std::cos(pi * t)) : t;
  }
  xi.back() = 1.0;
  return xi;
}

// The integral of the chord shape g (c = c_root g) from 0 to eta.
double chord_integral(const LatticeSurface& s, double eta) {
  if (s.chord_law == ChordLaw::elliptic) {
    const double e = std::min(eta, 1.0);
    return 0.5 * (e * std::sqrt(std::max(0.0, 1.0 - e * e)) + std::asin(e));
  }
  return eta - 0.5 * (1.0 - s.taper) * eta * eta;
}

Vec3 mirrored(const Vec3& v) { return {v.x(), -v.y(), v.z()}; }

// The camber of a section on a strip's chordwise lattice (docs/equations.md, "Vortex lattice":
// camber in the normals). The section's table gives its zero-lift angle alpha0 and its moment
// cm0 about the quarter chord there. The camber line is the thin-airfoil line of a uniform
// slope and a parabolic arc (Anderson, Fundamentals of Aerodynamics, 4.8: x = (1 - cos t)/2,
// alpha_L0 = -(1/pi) int dz/dx (cos t - 1) dt, A_n = (2/pi) int dz/dx cos(n t) dt, cm_c/4 =
// (pi/4)(A_2 - A_1)):
//   dz/dx = B0 + B1 cos t   (alpha_L0 = B0 - B1/2, cm_c/4 = -pi B1/4),
// whose two amplitudes are set so that the strip's chordwise lattice alone, in two dimensions
// (a vortex at each element's quarter chord, the normal velocity 1/(2 pi (x_c - x_v)) per unit
// circulation at the control points x_c), has the zero-lift angle alpha0 and the moment cm0
// exactly (in the continuous limit B1 = -4 cm0/pi, B0 = alpha0 - 2 cm0/pi). A section without
// a moment is the zero-lift flat plate (every slope alpha0), as is one element, which carries
// no moment (then `cm` is 0). The elements' normals take the slope at their control points;
// `cm` is the part of the section's moment the vortices carry, the table's moment being added
// less it.
struct ChordwiseCamber {
  std::vector<double> slope;  // per element
  double cm = 0.0;
};

ChordwiseCamber chordwise_camber(const std::vector<double>& xi, double f, double alpha0,
                                 double cm0) {
  const Index m = static_cast<Index>(xi.size()) - 1;
  ChordwiseCamber out;
  out.slope.assign(static_cast<std::size_t>(m), alpha0);
  if (m < 2 || (alpha0 == 0.0 && cm0 == 0.0)) return out;
  Eigen::VectorXd xv(m), xc(m);
  for (Index i = 0; i < m; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    xv(i) = xi[ii] + 0.25 * (xi[ii + 1] - xi[ii]);
    xc(i) = xi[ii] + f * (xi[ii + 1] - xi[ii]);
  }
  Eigen::MatrixXd A(m, m), modes(m, 2);
  for (Index i = 0; i < m; ++i) {
    for (Index k = 0; k < m; ++k) A(i, k) = 1.0 / (2.0 * pi * (xc(i) - xv(k)));
    const double th = std::acos(std::clamp(1.0 - 2.0 * xc(i), -1.0, 1.0));
    modes(i, 0) = 1.0;
    modes(i, 1) = std::cos(th);
  }
  // Per unit speed A Gamma = alpha - s: zero lift at alpha_d(s) = sum A^-1 s / sum A^-1 1, the
  // moment there cm_d(s) = -2 sum Gamma_k (x_v,k - 1/4), both linear in s.
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
  const double g = lu.solve(Eigen::VectorXd::Ones(m)).sum();
  const auto zero_lift = [&](const Eigen::VectorXd& s) {
    const double a = lu.solve(s).sum() / g;
    const Eigen::VectorXd gamma = lu.solve(a * Eigen::VectorXd::Ones(m) - s);
    return Eigen::Vector2d(a, -2.0 * gamma.dot((xv.array() - 0.25).matrix()));
  };
  Eigen::Matrix2d K;
  K << zero_lift(modes.col(0)), zero_lift(modes.col(1));
  const Eigen::Vector2d b = K.fullPivLu().solve(Eigen::Vector2d(alpha0, cm0));
  const Eigen::VectorXd s = modes * b;
  if (!s.allFinite() || !(zero_lift(s) - Eigen::Vector2d(alpha0, cm0)).isZero(1e-9)) return out;
  out.slope.assign(s.data(), s.data() + m);
  out.cm = cm0;
  return out;
}

// One strip as build_lattice() lays it out: its edges on the mean surface and its section.
struct StripGeometry {
  Vec3 le_a, le_b;  // leading-edge points of the edges, on the mean surface
  double chord_a = 1.0, chord_b = 1.0;
  double control = 0.5;  // the control points' span station, a fraction from edge a to b
  Vec3 e_mean;           // the mean surface's chord axis, towards the leading edge
  Vec3 qc_mid;           // the section's quarter-chord point at mid-strip
  double chord = 1.0;    // mean chord, area over width
  double width = 0.0;    // across the chord (0: from the edges)
  Vec3 e_c, e_n;         // the section's axes (its incidence, twist and dihedral)
  double alpha0 = 0.0, slope = 2.0 * pi, f_control = 0.75;
  const ChordwiseCamber* camber = nullptr;  // the section's camber on the chordwise lattice
  int airfoil = 0;
  bool opposed = false;
};

StripGeometry mirrored(StripGeometry g) {
  g.le_a = mirrored(g.le_a), g.le_b = mirrored(g.le_b), g.qc_mid = mirrored(g.qc_mid);
  g.e_mean = mirrored(g.e_mean), g.e_c = mirrored(g.e_c), g.e_n = mirrored(g.e_n);
  return g;
}

// Appends a strip and its chordwise elements to L (docs/equations.md, "Vortex lattice": where
// the vortices sit). Every point lies on the mean surface, at its chord fraction of the chord
// at its own span station: the bound legs from edge a's chord to edge b's, the trailing legs'
// parts on the surface along the edges to the edges' trailing edges, the bound-leg midpoint
// and the control points at the control station. The section's incidence and camber enter
// only through the normals.
void add_strip(VortexLattice& L, StripGeometry g, const std::vector<double>& xi,
               std::vector<Vec3>& t1s, std::vector<Vec3>& t2s) {
  const Vec3 e_s = g.e_c.cross(g.e_n);
  // Bound legs along e_span: from edge a to edge b with (b - a) . e_s > 0.
  if ((g.le_b - g.le_a).dot(e_s) < 0.0) {
    std::swap(g.le_a, g.le_b);
    std::swap(g.chord_a, g.chord_b);
    g.control = 1.0 - g.control;
  }
  // A point at chord fraction f, aft of a leading-edge point of chord c.
  const auto at = [&](const Vec3& le, double c, double f) { return Vec3(le - (f * c) * g.e_mean); };
  // The strip's width across the chord, between its edges' quarter-chord points.
  const Vec3 edge = at(g.le_b, g.chord_b, 0.25) - at(g.le_a, g.chord_a, 0.25);
  const double width = g.width > 0.0 ? g.width : (edge - edge.dot(g.e_mean) * g.e_mean).norm();
  const int strip = static_cast<int>(L.strips());
  L.strip_r_b.push_back(g.qc_mid);
  L.strip_chord_b.push_back(g.e_c);
  L.strip_normal_b.push_back(g.e_n);
  L.strip_span_b.push_back(e_s);
  L.strip_area.push_back(g.chord * width);
  L.strip_chord.push_back(g.chord);
  L.strip_width.push_back(width);
  L.strip_slope.push_back(g.slope);
  L.strip_alpha0.push_back(g.alpha0);
  L.strip_lattice_cm.push_back(g.camber->cm);
  L.strip_airfoil.push_back(g.airfoil);
  L.strip_opposed.push_back(g.opposed ? 1 : 0);
  const Vec3 le_c = g.le_a + g.control * (g.le_b - g.le_a);
  const double chord_c = g.chord_a + g.control * (g.chord_b - g.chord_a);
  const Vec3 te_a = at(g.le_a, g.chord_a, 1.0), te_b = at(g.le_b, g.chord_b, 1.0);
  for (std::size_t i = 0; i + 1 < xi.size(); ++i) {
    const double x0 = xi[i], dx = xi[i + 1] - x0;
    // The bound leg on the element's quarter chord at both edges.
    const Vec3 a = at(g.le_a, g.chord_a, x0 + 0.25 * dx), b = at(g.le_b, g.chord_b, x0 + 0.25 * dx);
    const Vec3 l = b - a;
    const Vec3 t1 = l.cross(g.e_n).normalized();
    const Vec3 t2 = l.normalized().cross(t1);
    L.surface_leg_a_b.push_back(a - te_a);
    L.surface_leg_b_b.push_back(te_b - b);
    L.surface_mid_a_b.push_back(0.5 * (a + te_a));
    L.surface_mid_b_b.push_back(0.5 * (b + te_b));
    L.corner_a_b.push_back(a);
    L.corner_b_b.push_back(b);
    L.mid_b.push_back(a + g.control * l);
    L.leg_b.push_back(l);
    t1s.push_back(t1);
    t2s.push_back(t2);
    L.t1_leg_b.push_back(t1.cross(l));
    L.t2_leg_b.push_back(t2.cross(l));
    L.element_strip.push_back(strip);
    L.control_b.push_back(at(le_c, chord_c, x0 + g.f_control * dx));
    // Normal to the bound leg and to the camber line there: the section's chord turned leading
    // edge down by the camber slope (AVL's ENC, with ANG = AINC - atan(slope)).
    const double phi = -std::atan(g.camber->slope[i]);
    const Vec3 e_camber = std::cos(phi) * g.e_c + std::sin(phi) * g.e_n;
    L.control_normal_b.push_back(l.normalized().cross(e_camber).normalized());
    L.core_radius.push_back(0.01 * std::min(width, dx * g.chord));
    L.other_surface_core_radius.push_back(
        std::max(L.core_radius.back(), other_surface_core_chords * g.chord));
  }
}

// Biot-Savart law of a straight segment from p1 to p2 (unit circulation) at x (Katz &
// Plotkin, Low-Speed Aerodynamics, 2nd ed., eq. 10.115):
//   v = (r1 x r2) / (4 pi |r1 x r2|^2) * r0 . (r1/|r1| - r2/|r2|),  r0 = p2 - p1, ri = x - pi,
// with the Scully core: |r1 x r2|^2 = |r0|^2 h^2 becomes |r0|^2 (h^2 + rc^2), h the distance
// from the line. A point on the line (the segment's own midpoint) gets zero.
inline Vec3 segment_velocity(const Vec3& x, const Vec3& p1, const Vec3& p2, double rc2) {
  const Vec3 r0 = p2 - p1, r1 = x - p1, r2 = x - p2;
  const Vec3 c = r1.cross(r2);
  const double n1 = r1.norm(), n2 = r2.norm();
  const double den = c.squaredNorm() + rc2 * r0.squaredNorm();
  if (!(den > 0.0) || n1 == 0.0 || n2 == 0.0) return Vec3::Zero();
  return (r0.dot(r1 / n1 - r2 / n2) / (4.0 * pi * den)) * c;
}

// A semi-infinite line from p along the unit vector d (unit circulation, directed from p to
// infinity): the limit of the segment formula, v = (d x r) / (4 pi h^2) (1 + d . r/|r|), with
// h^2 = |d x r|^2 and the same core.
inline Vec3 semi_infinite_velocity(const Vec3& x, const Vec3& p, const Vec3& d, double rc2) {
  const Vec3 r = x - p;
  const double n = r.norm();
  const Vec3 c = d.cross(r);
  const double den = c.squaredNorm() + rc2;
  if (!(den > 0.0) || n == 0.0) return Vec3::Zero();
  return ((1.0 + d.dot(r) / n) / (4.0 * pi * den)) * c;
}

}  // namespace

// A horseshoe: from infinity downstream to a, the bound leg a -> b, and from b back to
// infinity, the trailing legs along the wake direction -x of the body axes.
Vec3 horseshoe_velocity(const Vec3& x_b, const Vec3& a_b, const Vec3& b_b, double core) {
  const Vec3 wake = -Vec3::UnitX();
  const double rc2 = core * core;
  return segment_velocity(x_b, a_b, b_b, rc2) + semi_infinite_velocity(x_b, b_b, wake, rc2) -
         semi_infinite_velocity(x_b, a_b, wake, rc2);
}

namespace {

// A degenerate lattice is bad input: which surface holds the element of the smallest pivot
// (the row the elimination found dependent on the others), and why such a matrix comes about.
// A surface in a message: the spec's name when it has one.
std::string surface_label(const std::vector<LatticeSurface>& surfaces, std::size_t k) {
  return surfaces[k].name.empty() ? fmt::format("lattice surface {}", k + 1)
                                  : fmt::format("surface '{}'", surfaces[k].name);
}

InputError singular_lattice(const VortexLattice& L, const std::vector<LatticeSurface>& surfaces,
                            const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>& lu,
                            double rcond) {
  const Eigen::VectorXd pivots = lu.matrixLU().diagonal().cwiseAbs();
  Eigen::Index k = 0;
  pivots.minCoeff(&k);
  // Row i of A is row indices[i] of P A.
  const auto& indices = lu.permutationP().indices();
  Eigen::Index row = 0;
  for (Eigen::Index i = 0; i < indices.size(); ++i)
    if (indices[i] == k) row = i;
  int surface =
      L.strip_surface[static_cast<std::size_t>(L.element_strip[static_cast<std::size_t>(row)])];
  // The surface of the most degenerate element (bound leg against its strip's chord) when one
  // is degenerate (under 1e-3): the cause, where the smallest pivot may fall on a neighbour's.
  double worst = 1e-3;
  for (std::size_t e = 0; e < L.elements(); ++e) {
    const std::size_t j = static_cast<std::size_t>(L.element_strip[e]);
    const double ratio = L.leg_b[e].norm() / L.strip_chord[j];
    if (ratio < worst) worst = ratio, surface = L.strip_surface[j];
  }
  const std::size_t owner = static_cast<std::size_t>(surface);
  return InputError(
      surfaces[owner].where,
      fmt::format("{}: the vortex lattice's influence matrix is singular "
                  "(reciprocal condition number {:.3g}, below 1e-14): its elements are "
                  "degenerate, e.g. a span or chord far smaller than the other (a span of "
                  "millimetres on a chord of metres), or two surfaces that coincide; give "
                  "the surface a plausible size or fly it with --aero strip",
                  surface_label(surfaces, owner), rcond));
}

}  // namespace

VortexLattice build_lattice(const std::vector<LatticeSurface>& surfaces,
                            const std::vector<AirfoilTable>& airfoils, const OnsetField& onset) {
  VortexLattice L;
  std::vector<Vec3> t1s, t2s;  // per element, the unit vectors across its bound leg
  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const LatticeSurface& s = surfaces[si];
    const std::string owner = surface_label(surfaces, si);
    const bool given = !s.given_strips.empty();
    const int strips = given ? static_cast<int>(s.given_strips.size()) : s.strips;
    if (strips < 1 || s.chordwise < 1)
      throw InputError({}, fmt::format("{}: expected at least 1 strip and 1 chordwise element, "
                                       "found {} and {}",
                                       owner, strips, s.chordwise));
    for (const LatticeStrip& g : s.given_strips)
      if (!(g.chord > 0.0) || !std::isfinite(g.chord))
        throw InputError(
            {}, fmt::format("{}: expected positive strip chords, found {} m", owner, g.chord));
    if (!given && (!(s.root_chord > 0.0) || !(s.taper >= 0.0) || !std::isfinite(s.root_chord)))
      throw InputError({}, fmt::format("{}: expected a positive root chord and taper >= 0, "
                                       "found {} m and {}",
                                       owner, s.root_chord, s.taper));
    // The straight line of the section of airfoil `index`: zero-lift angle and the slope there
    // (central difference over 1e-4 rad, inside one interval of a table of fine rows).
    int airfoil = -1;
    double alpha0 = 0.0, slope = 0.0, f_cp = 0.0;
    ChordwiseCamber camber;
    const std::vector<double> xi = chord_edges(s.chordwise, s.chordwise_spacing);
    const auto use_airfoil = [&](int index) {
      if (index == airfoil) return;
      if (index < 0 || static_cast<std::size_t>(index) >= airfoils.size())
        throw InputError(
            {}, fmt::format("{}: airfoil index {} of {} tables", owner, index, airfoils.size()));
      const AirfoilTable& table = airfoils[static_cast<std::size_t>(index)];
      alpha0 = s.opposed_pair ? 0.0 : table.zero_lift_alpha(0.0);
      if (!std::isfinite(alpha0))
        throw InputError({}, fmt::format("{}: its airfoil '{}' has no zero-lift angle within 90 "
                                         "deg of 0",
                                         owner, table.name()));
      const double h = 1e-4;
      slope = (section(table, s.opposed_pair, alpha0 + h).cl -
               section(table, s.opposed_pair, alpha0 - h).cl) /
              (2.0 * h);
      if (!(slope > 0.0))
        throw InputError({}, fmt::format("{}: its airfoil '{}' has lift slope {} at zero lift: "
                                         "expected a positive one",
                                         owner, table.name(), slope));
      // Control point at 1/4 + a/(4 pi) of the element: the discrete vortex then gives the
      // section slope a in two dimensions (3/4 and 2 pi for a thin airfoil; AVL's CLAF).
      f_cp = 0.25 + slope / (4.0 * pi);
      camber = chordwise_camber(xi, f_cp, alpha0, section(table, s.opposed_pair, alpha0).cm);
      airfoil = index;
    };
    use_airfoil(s.airfoil);
    const std::vector<double> eta = span_edges(strips, s.spanwise_spacing, s.mirror);
    const Vec3 span_b = s.tip_qc_b - s.root_qc_b;
    const Vec3 e_m = s.e_mean_chord_b.normalized();
    L.surface_first_strip.push_back(static_cast<int>(L.strips()));
    for (int side = 0; side < (s.mirror ? 2 : 1); ++side) {
      for (int j = 0; j < strips; ++j) {
        StripGeometry g;
        g.e_mean = e_m;
        if (given) {
          // A strip given explicitly: its own edges, chords, axes (twist) and airfoil.
          const LatticeStrip& d = s.given_strips[static_cast<std::size_t>(j)];
          g.le_a = d.le_a_b, g.le_b = d.le_b_b;
          g.chord_a = d.chord_a, g.chord_b = d.chord_b;
          g.control = d.control;
          g.qc_mid = d.qc_mid_b;
          g.chord = d.chord;
          g.width = d.width;
          if (d.e_mean_chord_b.squaredNorm() > 0.0) g.e_mean = d.e_mean_chord_b.normalized();
          g.e_c = d.e_chord_b.normalized(), g.e_n = d.e_normal_b.normalized();
          use_airfoil(d.airfoil >= 0 ? d.airfoil : s.airfoil);
        } else {
          // A generator's strip: the mean surface through its straight quarter-chord line, the
          // chord law's chords at the edges, its mean chord the exact area over the width (as
          // the strip theory's panels).
          const double ea = eta[static_cast<std::size_t>(j)];
          const double eb = eta[static_cast<std::size_t>(j) + 1];
          const double ec = control_fraction(j, strips, s.spanwise_spacing, s.mirror);
          g.chord = s.root_chord * (chord_integral(s, eb) - chord_integral(s, ea)) / (eb - ea);
          // A parallelogram of the strip's exact mean chord (as before issue 21: the
          // trapezoid of a linear law's edge chords moved the triangular planform's lattice
          // Gamma0 from 2.11 to 5.49 deg, unchecked against AVL; docs/vortex-lattice.md).
          g.chord_a = g.chord_b = g.chord;
          g.le_a = s.root_qc_b + ea * span_b + 0.25 * g.chord_a * e_m;
          g.le_b = s.root_qc_b + eb * span_b + 0.25 * g.chord_b * e_m;
          g.control = (ec - ea) / (eb - ea);
          g.qc_mid = s.root_qc_b + 0.5 * (ea + eb) * span_b;
          g.e_c = s.e_chord_b.normalized(), g.e_n = s.e_normal_b.normalized();
        }
        if (side == 1) g = mirrored(g);
        g.alpha0 = alpha0, g.slope = slope, g.f_control = f_cp, g.camber = &camber;
        g.airfoil = airfoil, g.opposed = s.opposed_pair;
        add_strip(L, g, xi, t1s, t2s);
      }
    }
    L.surface_strip_count.push_back(static_cast<int>(L.strips()) - L.surface_first_strip.back());
    L.strip_surface.resize(L.strips(), static_cast<int>(si));
    L.strip_component.resize(L.strips(), s.component < 0
                                             ? static_cast<int>(si)
                                             : static_cast<int>(surfaces.size()) + s.component);
  }
  const Index N = static_cast<Index>(L.elements());
  const Index S = static_cast<Index>(L.strips());
  if (S > max_lattice_strips)
    throw InputError(
        {}, fmt::format("the lattice has {} strips: expected at most {}", S, max_lattice_strips));
  if (N == 0) return L;

  // The squared core of horseshoe m at the points of every element: its own on its own surface
  // (or component), the other-surface core elsewhere (docs/equations.md, "Biot-Savart with a
  // core").
  Eigen::ArrayXi component(N);
  for (Index i = 0; i < N; ++i)
    component(i) =
        L.strip_component[static_cast<std::size_t>(L.element_strip[static_cast<std::size_t>(i)])];
  Eigen::ArrayXd rc2(N);
  const auto squared_cores = [&](std::size_t m) {
    const double own = L.core_radius[m] * L.core_radius[m];
    const double other = L.other_surface_core_radius[m] * L.other_surface_core_radius[m];
    const int c = component(static_cast<Index>(m));
    for (Index i = 0; i < N; ++i) rc2(i) = component(i) == c ? own : other;
  };

  // Influence of horseshoe m on control point i's normal velocity, A_im = n_i . v_m(c_i), a
  // column (one horseshoe at all the control points) at a time; the boundary condition
  // (V_air + v_ind) . n = 0 with V_air = -(v_b + omega x r) gives
  //   A Gamma = B x + E u,   B_i = [n_i^T, (r_i x n_i)^T],   E_ij = 1 if i lies on strip j,
  // u_j the decambering velocity of strip j (V_j delta_j, which lowers the strip's lift). The
  // right-hand sides per unit x and per unit u are the columns of R = [B E].
  const LatticePoints controls(L.control_b), normals(L.control_normal_b);
  Eigen::MatrixXd A(N, N), R = Eigen::MatrixXd::Zero(N, 6 + S);
  for (Index m = 0; m < N; ++m) {
    const std::size_t mm = static_cast<std::size_t>(m);
    squared_cores(mm);
    double* a = A.col(m).data();
    horseshoe_field(controls, L.corner_a_b[mm], L.corner_b_b[mm], rc2,
                    [&](Index i, double u, double v, double w) {
                      a[i] = normals.x(i) * u + normals.y(i) * v + normals.z(i) * w;
                    });
  }
  for (Index i = 0; i < N; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    const Vec3& c = L.control_b[ii];
    const Vec3& n = L.control_normal_b[ii];
    R.block<1, 3>(i, 0) = n.transpose();
    R.block<1, 3>(i, 3) = c.cross(n).transpose();
    R(i, 6 + L.element_strip[ii]) = 1.0;
  }
  // A further onset field (the bodies') v_o = D(c_i) x at the control points adds to the air's
  // velocity: (V_air + v_o + v_ind) . n = 0 makes the right-hand side B_i - n_i^T D(c_i).
  if (onset)
    for (Index i = 0; i < N; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      R.block<1, 6>(i, 0) -= L.control_normal_b[ii].transpose() * onset(L.control_b[ii]);
    }
  // One factorisation (in place), one solve for every right-hand side.
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>> lu(A);
  const double rcond = lu.rcond();
  if (!(std::abs(lu.determinant()) > 0.0) || !std::isfinite(rcond) || rcond < 1e-14)
    throw singular_lattice(L, surfaces, lu, rcond);
  R = lu.solve(R).eval();  // Gamma per unit x (first 6 columns) and per unit u (S columns)
  const auto G = R.leftCols(6);
  const auto H = R.rightCols(S);

  // Induced velocity at every bound leg's midpoint along t1 and t2 per unit circulation, C1 and
  // C2 (rows k, k + N of C), and what the solved circulations induce there, CR = C R; C is
  // built and multiplied in blocks of horseshoes (columns), the scratch of one block small.
  const LatticePoints mids(L.mid_b), t1(t1s), t2(t2s);
  constexpr Index block = 64;
  Eigen::MatrixXd C(2 * N, std::min(block, N)), CR = Eigen::MatrixXd::Zero(2 * N, 6 + S);
  for (Index m0 = 0; m0 < N; m0 += block) {
    const Index nb = std::min(block, N - m0);
    for (Index j = 0; j < nb; ++j) {
      const std::size_t mm = static_cast<std::size_t>(m0 + j);
      squared_cores(mm);
      double* c = C.col(j).data();
      horseshoe_field(mids, L.corner_a_b[mm], L.corner_b_b[mm], rc2,
                      [&](Index k, double u, double v, double w) {
                        c[k] = t1.x(k) * u + t1.y(k) * v + t1.z(k) * w;
                        c[N + k] = t2.x(k) * u + t2.y(k) * v + t2.z(k) * w;
                      });
      // A bound leg induces nothing on itself: of its own horseshoe only the trailing legs.
      const double rc = L.core_radius[mm];
      const Vec3 self = horseshoe_velocity(L.mid_b[mm], L.corner_a_b[mm], L.corner_b_b[mm], rc) -
                        segment_velocity(L.mid_b[mm], L.corner_a_b[mm], L.corner_b_b[mm], rc * rc);
      c[m0 + j] = t1s[mm].dot(self);
      c[N + m0 + j] = t2s[mm].dot(self);
    }
    CR.noalias() += C.leftCols(nb) * R.middleRows(m0, nb);
  }
  const auto C1R = CR.topRows(N), C2R = CR.bottomRows(N);
  const auto C1G = C1R.leftCols(6), C2G = C2R.leftCols(6);
  const auto C1H = C1R.rightCols(S), C2H = C2R.rightCols(S);
  L.element_x.resize(3 * N, 6);
  L.element_u.resize(3 * N, S);
  for (Index k = 0; k < N; ++k) {
    L.element_x.row(3 * k) = G.row(k);
    L.element_x.row(3 * k + 1) = C1G.row(k);
    L.element_x.row(3 * k + 2) = C2G.row(k);
    // The onset field at the bound leg (its components across the leg) loads it as the
    // induced velocity does.
    if (onset) {
      const std::size_t kk = static_cast<std::size_t>(k);
      const Eigen::Matrix<double, 3, 6> D = onset(L.mid_b[kk]);
      L.element_x.row(3 * k + 1) += t1s[kk].transpose() * D;
      L.element_x.row(3 * k + 2) += t2s[kk].transpose() * D;
    }
    L.element_u.row(3 * k) = H.row(k);
    L.element_u.row(3 * k + 1) = C1H.row(k);
    L.element_u.row(3 * k + 2) = C2H.row(k);
  }
  // The element loop of evaluate() for the linear lattice, summed once into quadratic forms.
  // With g = (Gamma, v_1, v_2) = E_k x (E_k the element's three rows of element_x) and the
  // air's velocity -(v_b + omega x r) = -P(r) x, P(r) = [I, -[r]x], each load
  //   F_k = Gamma (l x P(r_k) x + v_1 (t1 x l) + v_2 (t2 x l)),  M_k = r_k x F_k,
  // and the trailing legs' parts on the surface, Gamma (leg x P(r_leg) x) at r_leg, is
  // (e_0 . x) times a linear form of x: component i is x^T (e_0 b_i^T) x.
  const auto P = [&](const Vec3& r) {
    Eigen::Matrix<double, 3, 6> m;
    m << Mat3::Identity(), -skew(r);
    return m;
  };
  for (std::size_t i = 0; i < 3; ++i) {
    L.force_x[i].setZero();
    L.moment_x[i].setZero();
  }
  for (Index k = 0; k < N; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const Eigen::Matrix<double, 6, 1> e0 = L.element_x.row(3 * k).transpose();
    const Eigen::Matrix<double, 1, 6> e1 = L.element_x.row(3 * k + 1);
    const Eigen::Matrix<double, 1, 6> e2 = L.element_x.row(3 * k + 2);
    // Rows b_i of the linear factor of F and M (3 x 6 each).
    const auto add = [&](const Vec3& r, const Eigen::Matrix<double, 3, 6>& lin) {
      const Eigen::Matrix<double, 3, 6> lin_moment = skew(r) * lin;
      for (std::size_t i = 0; i < 3; ++i) {
        L.force_x[i].noalias() += e0 * lin.row(static_cast<Index>(i));
        L.moment_x[i].noalias() += e0 * lin_moment.row(static_cast<Index>(i));
      }
    };
    const Vec3& r = L.mid_b[kk];
    const Eigen::Matrix<double, 3, 6> Bk = skew(L.leg_b[kk]) * P(r);
    // The induced parts: v_1 (t1 x l) + v_2 (t2 x l) = (t1 x l) e1 x + (t2 x l) e2 x.
    add(r, Bk + L.t1_leg_b[kk] * e1 + L.t2_leg_b[kk] * e2);
    add(L.surface_mid_a_b[kk], skew(L.surface_leg_a_b[kk]) * P(L.surface_mid_a_b[kk]));
    add(L.surface_mid_b_b[kk], skew(L.surface_leg_b_b[kk]) * P(L.surface_mid_b_b[kk]));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    L.force_x[i] = (0.5 * (L.force_x[i] + L.force_x[i].transpose())).eval();
    L.moment_x[i] = (0.5 * (L.moment_x[i] + L.moment_x[i].transpose())).eval();
  }
  L.strip_x = Eigen::MatrixXd::Zero(S, 6);
  L.strip_u = Eigen::MatrixXd::Zero(S, S);
  for (Index k = 0; k < N; ++k) {
    const Index j = L.element_strip[static_cast<std::size_t>(k)];
    L.strip_x.row(j) += G.row(k);
    L.strip_u.row(j) += H.row(k);
  }
  return L;
}

namespace {

// Solves J s = r for s, S unknowns, by Gaussian elimination with partial pivoting (Golub & Van
// Loan, Matrix Computations, 4th ed., Alg. 3.4.1 and back substitution): J row-major (S x S)
// and r are overwritten, r by s. Unblocked, for the decambering's small systems (one a Newton
// step; Eigen's blocked LU spends more on its blocking than on the arithmetic at these sizes).
// False when a pivot is zero or not finite (the step is then not taken).
bool solve_in_place(double* J, double* r, Index S) {
  for (Index k = 0; k < S; ++k) {
    // The pivot: the largest magnitude in column k on or below the diagonal.
    Index p = k;
    for (Index i = k + 1; i < S; ++i)
      if (std::abs(J[i * S + k]) > std::abs(J[p * S + k])) p = i;
    const double pivot = J[p * S + k];
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    if (p != k) {
      std::swap_ranges(J + k * S + k, J + k * S + S, J + p * S + k);
      std::swap(r[k], r[p]);
    }
    // Eliminate column k below the diagonal.
    const double* row_k = J + k * S;
    for (Index i = k + 1; i < S; ++i) {
      double* row_i = J + i * S;
      const double f = row_i[k] / pivot;
      if (f == 0.0) continue;
      for (Index m = k + 1; m < S; ++m) row_i[m] -= f * row_k[m];
      r[i] -= f * r[k];
    }
  }
  // Back substitution on the upper triangle.
  for (Index k = S - 1; k >= 0; --k) {
    const double* row_k = J + k * S;
    double sum = r[k];
    for (Index m = k + 1; m < S; ++m) sum -= row_k[m] * r[m];
    r[k] = sum / row_k[k];
  }
  return true;
}

// Decambering iteration (Mukherjee & Gopalarathnam, J. Aircraft 43(1), 2006, in its simplest,
// strip-diagonal form). The lattice's section lift of strip j is cl_j = 2 Gamma_j / (V_j c_j);
// the effective angle it stands for on the strip's straight line is
//   alpha_j = alpha_0j + delta_j + cl_j / a_j,
// and the residual R_j = cl_table(alpha_j) - cl_j. Newton steps on delta_j with
//   dR/d delta = cl_table'(alpha) (1 - s_j / a_j) + s_j,   s_j = -d cl_j / d delta_j,
// each shortened to at most 0.2 rad on any strip and then halved (up to 8 times) until it
// lowers sum R_j^2 (a backtracking line search, Dennis & Schnabel, Numerical Methods for
// Unconstrained Optimization, Sec. 6.3: near the maximum lift cl_table' -> 0 and a full
// Newton step can cycle between the sides of the table's peak), until max |R| <= 1e-10 or 50
// steps. Where the table is its straight line R = 0 at delta = 0 and the lattice is the linear
// one. A deflected flap (controls.hpp) makes the strip's section the table read at
// alpha + s_f: its zero-lift angle moves by -s_f, so delta starts at -s_f (the linear lattice
// of the deflected section), the table is read at alpha_j + s_f and its moment gains the
// flap's dcm (docs/equations.md, "Control surfaces"). A solve that ends above the tolerance
// has found no flow the sections' tables allow (strips past their maximum lift with no
// solution near): it is reported as not converged, never used as a result.
constexpr int max_decamber_iterations = 50;
constexpr int max_decamber_halvings = 8;
constexpr double decamber_tolerance = 1e-10;
constexpr double max_decamber_step = 0.2;  // rad per step

struct StripState {
  double* V;      // in-plane speed at the strip's reference point, m/s
  double* delta;  // decambering angle, rad
  double* u;      // V delta, m/s
  double* gamma;  // strip circulation, m^2/s
  double* cl;     // lattice section lift
  double* alpha;  // effective angle, rad
  double* cd;     // the section's drag and moment coefficients at alpha
  double* cm;
  const FlapEffect* flap;  // per strip, or nullptr: no flap deflected
};

struct Residuals {
  double worst = 0.0;   // max_j |R_j|
  double sum_sq = 0.0;  // sum_j R_j^2
};

// The strips' residuals R_j at their circulations (st.gamma), into st.u; the table's section
// coefficients at each strip's effective angle into st.cl, st.alpha, st.cd, st.cm.
Residuals strip_residuals(const VortexLattice& L, const std::vector<AirfoilTable>& airfoils,
                          const StripState& st) {
  Residuals out;
  const std::size_t S = L.strips();
  for (std::size_t j = 0; j < S; ++j) {
    const double V = st.V[j];
    st.cl[j] = V > 0.0 ? 2.0 * st.gamma[j] / (V * L.strip_chord[j]) : 0.0;
    st.alpha[j] = L.strip_alpha0[j] + st.delta[j] + st.cl[j] / L.strip_slope[j];
    if (st.flap) st.alpha[j] += st.flap[j].alpha_shift;  // the table's angle
    const AirfoilCoefficients c = section(airfoils[static_cast<std::size_t>(L.strip_airfoil[j])],
                                          L.strip_opposed[j], st.alpha[j]);
    st.cd[j] = c.cd;  // kept for the profile drag and moment at the final alpha
    st.cm[j] = st.flap ? c.cm + st.flap[j].dcm : c.cm;
    const double r = c.cl - st.cl[j];
    out.worst = std::max(out.worst, std::abs(r));
    out.sum_sq += r * r;
    st.u[j] = r;  // the residual, for the Newton step
  }
  return out;
}

// The Newton step of all strips' delta together into `step`, from the residuals in st.u:
// with D_jm = d cl_j / d delta_m = 2 strip_u(j, m) V_m / (V_j c_j) the Jacobian is
//   dR_j / d delta_m = cl_table'(alpha_j) (I_jm + D_jm / a_j) - D_jm.
// The matrix (row-major) is the thread's own, grown once (no allocation after the first
// stalled evaluation). False when the Jacobian is singular.
bool newton_step(const VortexLattice& L, const std::vector<AirfoilTable>& airfoils,
                 const StripState& st, double* step) {
  const Index S = static_cast<Index>(L.strips());
  thread_local std::vector<double> jacobian;
  if (jacobian.size() < static_cast<std::size_t>(S * S))
    jacobian.resize(static_cast<std::size_t>(S * S));
  double* J = jacobian.data();
  for (Index j = 0; j < S; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const AirfoilTable& t = airfoils[static_cast<std::size_t>(L.strip_airfoil[jj])];
    const double h = 1e-3;
    const double dcl = (section(t, L.strip_opposed[jj], st.alpha[jj] + h).cl -
                        section(t, L.strip_opposed[jj], st.alpha[jj] - h).cl) /
                       (2.0 * h);
    const double a = L.strip_slope[jj];
    const double k = st.V[jj] > 0.0 ? 2.0 / (st.V[jj] * L.strip_chord[jj]) : 0.0;
    const double* strip_u = L.strip_u.row(j).data();
    double* row = J + j * S;
    for (Index m = 0; m < S; ++m) {
      const double D = k * strip_u[m] * st.V[m];
      row[m] = dcl * D / a - D;
    }
    row[j] += dcl;
    step[j] = st.u[jj];
  }
  return solve_in_place(J, step, S);
}

struct Decambering {
  int iterations = 0;     // Newton steps taken (0: the linear lattice)
  double residual = 0.0;  // max_j |R_j| at the end
  bool converged = true;  // residual <= decamber_tolerance
};

Decambering decamber(const VortexLattice& L, const std::vector<AirfoilTable>& airfoils,
                     const Eigen::Matrix<double, 6, 1>& x, const StripState& st) {
  const Index S = static_cast<Index>(L.strips());
  Eigen::Map<Eigen::VectorXd> gamma(st.gamma, S);
  const Eigen::Map<const Eigen::VectorXd> u(st.u, S);
  // The circulations at the strips' delta: those of the linear lattice, plus the decambering's.
  const auto circulations = [&](bool decambered) {
    gamma.noalias() = L.strip_x * x;
    if (!decambered) return;
    for (Index j = 0; j < S; ++j) st.u[j] = st.V[j] * st.delta[j];
    gamma.noalias() += L.strip_u * u;
  };
  circulations(st.flap != nullptr);  // the linear lattice, with the flaps' zero-lift shifts
  Residuals r = strip_residuals(L, airfoils, st);
  Decambering out;
  thread_local std::vector<double> step_of, delta_of;
  if (step_of.size() < static_cast<std::size_t>(S)) {
    step_of.resize(static_cast<std::size_t>(S));
    delta_of.resize(static_cast<std::size_t>(S));
  }
  double* step = step_of.data();
  double* start = delta_of.data();
  while (r.worst > decamber_tolerance && out.iterations < max_decamber_iterations) {
    if (!newton_step(L, airfoils, st, step)) break;
    double longest = 0.0;
    for (Index j = 0; j < S; ++j) longest = std::max(longest, std::abs(step[j]));
    if (!std::isfinite(longest)) break;
    ++out.iterations;
    double lambda = longest > max_decamber_step ? max_decamber_step / longest : 1.0;
    std::copy(st.delta, st.delta + S, start);
    for (int halving = 0;; ++halving, lambda *= 0.5) {
      for (Index j = 0; j < S; ++j) st.delta[j] = start[j] - lambda * step[j];
      circulations(true);
      const Residuals next = strip_residuals(L, airfoils, st);
      if (next.sum_sq < r.sum_sq || halving == max_decamber_halvings) {
        r = next;
        break;
      }
    }
  }
  out.residual = r.worst;
  out.converged = !(r.worst > decamber_tolerance);
  if (out.iterations == 0 && !st.flap) {
    for (Index j = 0; j < S; ++j) st.u[j] = 0.0;
    return out;
  }
  for (Index j = 0; j < S; ++j) st.u[j] = st.V[j] * st.delta[j];
  return out;
}

// One evaluation. The scratch lives on the stack; `solution` (optional) receives the detail.
void evaluate(const VortexLattice& L, const std::vector<AirfoilTable>& airfoils, const Vec3& v_b,
              const Vec3& omega_b, double rho, const FlapEffect* flaps, Vec3& F_b, Vec3& M_b,
              LatticeSolution* solution) {
  const Index S = static_cast<Index>(L.strips());
  F_b.setZero();
  M_b.setZero();
  if (S == 0) return;
  Eigen::Matrix<double, 6, 1> x;
  x << v_b, omega_b;
  std::array<double, max_lattice_strips> V, delta, u, gamma, cl, alpha, cd, cm;
  const StripState st{V.data(),     delta.data(), u.data(),  gamma.data(), cl.data(),
                      alpha.data(), cd.data(),    cm.data(), flaps};
  // Each strip's in-plane speed at its reference point, from the free stream and rotation.
  for (Index j = 0; j < S; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const Vec3 v = v_b + omega_b.cross(L.strip_r_b[jj]);
    const double uc = v.dot(L.strip_chord_b[jj]), un = v.dot(L.strip_normal_b[jj]);
    V[jj] = std::sqrt(uc * uc + un * un);
    delta[jj] = flaps ? -flaps[jj].alpha_shift : 0.0;
  }
  const Decambering dec = decamber(L, airfoils, x, st);
  // The strips' zero-lift angles are the sections' own (u = 0): the linear lattice.
  const bool linear = dec.iterations == 0 && !flaps;

  // Kutta-Joukowski on every bound leg: F_k = rho Gamma_k (V_k x l_k) with the local air
  // velocity V_k = -(v_b + omega x r_k) + v_ind,k; of v_ind only the components along t1, t2
  // (perpendicular to l_k) give a force.
  const Index N = static_cast<Index>(L.elements());
  const Eigen::Map<const Eigen::VectorXd> uv(u.data(), S);
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  // The linear lattice's loads are the quadratic forms build_lattice() summed; the element
  // loop runs when the strips are decambered or the detail is asked for.
  const bool summed = linear && !solution;
  if (summed)
    for (std::size_t i = 0; i < 3; ++i) {
      F(static_cast<Index>(i)) = x.dot(L.force_x[i] * x);
      M(static_cast<Index>(i)) = x.dot(L.moment_x[i] * x);
    }
  // The elements' (Gamma, v_1, v_2) a chunk of elements at a time, in one product of the
  // chunk's rows, on the stack (nothing allocated).
  constexpr Index chunk = 128;
  std::array<double, 3 * chunk> chunk_g;
  for (Index k = 0; k < (summed ? 0 : N); ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const Index k0 = k - k % chunk;
    if (k == k0) {
      const Index rows = 3 * std::min(chunk, N - k0);
      Eigen::Map<Eigen::VectorXd> g_chunk(chunk_g.data(), rows);
      g_chunk.noalias() = L.element_x.middleRows(3 * k0, rows) * x;
      // The decambered and flapped strips' part: u is zero on most strips (those of a linear
      // section and no flap deflected), whose columns are skipped.
      if (!linear)
        for (Index j = 0; j < S; ++j)
          if (uv(j) != 0.0) g_chunk.noalias() += uv(j) * L.element_u.col(j).segment(3 * k0, rows);
    }
    const Eigen::Map<const Vec3> g(chunk_g.data() + 3 * (k - k0));
    const Vec3& r = L.mid_b[kk];
    const Vec3 v_air = -(v_b + omega_b.cross(r));
    const Vec3 Fk =
        g(0) * (v_air.cross(L.leg_b[kk]) + g(1) * L.t1_leg_b[kk] + g(2) * L.t2_leg_b[kk]);
    // The legs on the surface in the free stream and rotation (their induced velocity left
    // out): the lift-dependent rolling moment in sideslip, side force in roll.
    const Vec3& ra = L.surface_mid_a_b[kk];
    const Vec3& rb = L.surface_mid_b_b[kk];
    const Vec3 Fa = g(0) * (-(v_b + omega_b.cross(ra))).cross(L.surface_leg_a_b[kk]);
    const Vec3 Fb = g(0) * (-(v_b + omega_b.cross(rb))).cross(L.surface_leg_b_b[kk]);
    F += Fk + Fa + Fb;
    M += r.cross(Fk) + ra.cross(Fa) + rb.cross(Fb);
    if (solution) {
      solution->gamma(k) = g(0);
      const std::size_t s =
          static_cast<std::size_t>(L.strip_surface[static_cast<std::size_t>(L.element_strip[kk])]);
      solution->surface_F_b[s] += rho * (Fk + Fa + Fb);
      solution->surface_M_b[s] += rho * (r.cross(Fk) + ra.cross(Fa) + rb.cross(Fb));
    }
  }
  F *= rho;
  M *= rho;
  // Profile drag and section moment of every strip from its table at the effective angle,
  // with the strip's free-stream-and-rotation velocity (induced velocity left out), at the
  // strip's quarter chord: the strip theory's drag and moment terms (docs/equations.md).
  for (Index j = 0; j < S; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const AirfoilCoefficients c{0.0, cd[jj], cm[jj]};  // the table's at alpha (decamber())
    const Vec3& r = L.strip_r_b[jj];
    const Vec3 v = v_b + omega_b.cross(r);
    const double uc = v.dot(L.strip_chord_b[jj]), un = v.dot(L.strip_normal_b[jj]);
    const double k = 0.5 * rho * L.strip_area[jj] * V[jj];
    const Vec3 Fd = (-k * c.cd) * (uc * L.strip_chord_b[jj] + un * L.strip_normal_b[jj]);
    const double cm_j = c.cm - L.strip_lattice_cm[jj];  // the vortices carry the camber's
    const Vec3 Md = r.cross(Fd) + (k * V[jj] * L.strip_chord[jj] * cm_j) * L.strip_span_b[jj];
    F += Fd;
    M += Md;
    if (solution) {
      const std::size_t s = static_cast<std::size_t>(L.strip_surface[jj]);
      solution->surface_F_b[s] += Fd;
      solution->surface_M_b[s] += Md;
    }
  }
  F_b = F;
  M_b = M;
  // A decambering that did not converge (decamber()) is counted on this thread, its worst
  // kept, so that no trim takes it for a result and a flight that met one says so
  // (LatticeFailures; aero.hpp, lattice_fault()). Its loads are the last iterate's.
  if (!dec.converged && dec.residual >= lattice_failures().residual) {
    LatticeFailures& f = lattice_failures();
    f.iterations = dec.iterations;
    f.residual = dec.residual;
    f.alpha = std::atan2(v_b.z(), v_b.x());
    f.beta = std::asin(std::clamp(v_b.y() / std::max(v_b.norm(), 1e-300), -1.0, 1.0));
  }
  if (!dec.converged) ++lattice_failures().count;
  if (solution) {
    solution->iterations = dec.iterations;
    solution->decamber_residual = dec.residual;
    solution->converged = dec.converged;
    for (Index j = 0; j < S; ++j) {
      solution->strip_gamma(j) = gamma[static_cast<std::size_t>(j)];
      solution->strip_cl(j) = cl[static_cast<std::size_t>(j)];
      solution->strip_alpha(j) = alpha[static_cast<std::size_t>(j)];
      solution->strip_decamber(j) = delta[static_cast<std::size_t>(j)];
    }
  }
}

}  // namespace

void lattice_wrench(const VortexLattice& lattice, const std::vector<AirfoilTable>& airfoils,
                    const Vec3& v_b, const Vec3& omega_b, double rho, Vec3& F_b, Vec3& M_b,
                    const FlapEffect* flaps) {
  evaluate(lattice, airfoils, v_b, omega_b, rho, flaps, F_b, M_b, nullptr);
}

LatticeSolution lattice_solution(const VortexLattice& lattice,
                                 const std::vector<AirfoilTable>& airfoils, const Vec3& v_b,
                                 const Vec3& omega_b, double rho, const FlapEffect* flaps) {
  LatticeSolution s;
  const Index N = static_cast<Index>(lattice.elements());
  const Index S = static_cast<Index>(lattice.strips());
  s.gamma = Eigen::VectorXd::Zero(N);
  s.strip_gamma = s.strip_cl = s.strip_alpha = s.strip_decamber = Eigen::VectorXd::Zero(S);
  s.surface_F_b.assign(lattice.surface_first_strip.size(), Vec3::Zero());
  s.surface_M_b.assign(lattice.surface_first_strip.size(), Vec3::Zero());
  evaluate(lattice, airfoils, v_b, omega_b, rho, flaps, s.F_b, s.M_b, &s);
  // Trefftz plane (a cut of the wake far downstream, normal to x): each trailing leg is an
  // infinite line there, inducing (d x r) / (2 pi |r|^2) in the plane; the bound legs see
  // half of it (Katz & Plotkin Sec. 8.2; Drela, Flight Vehicle Aerodynamics, Sec. 5.5), so
  //   D_i = sum_k rho Gamma_k (w_k / 2 x l_k) . (-x).
  const auto planar = [](const Vec3& p) { return Vec3(0.0, p.y(), p.z()); };
  double D = 0.0;
  for (Index k = 0; k < N; ++k) {
    const std::size_t kk = static_cast<std::size_t>(k);
    const Vec3 xk = planar(lattice.mid_b[kk]);
    Vec3 w = Vec3::Zero();
    for (Index m = 0; m < N; ++m) {
      const std::size_t mm = static_cast<std::size_t>(m);
      const double rc2 = lattice.core_radius[mm] * lattice.core_radius[mm];
      // Leg from infinity to a (direction +x), and from b to infinity (direction -x).
      for (int end = 0; end < 2; ++end) {
        const Vec3 p = planar(end == 0 ? lattice.corner_a_b[mm] : lattice.corner_b_b[mm]);
        const Vec3 d = end == 0 ? Vec3::UnitX() : Vec3(-Vec3::UnitX());
        const Vec3 r = xk - p;
        const double den = r.squaredNorm() + rc2;
        if (den > 0.0) w += (s.gamma(m) / (2.0 * pi * den)) * d.cross(r);
      }
    }
    const Vec3 l = planar(lattice.leg_b[kk]);
    D -= rho * s.gamma(k) * (0.5 * w).cross(l).x();
  }
  s.trefftz_drag = D;
  return s;
}

namespace {

// The strips' flap effects, superposed where several flaps cover one strip.
void strip_flaps(const Airframe& airframe, const Controls& controls, FlapEffect* flaps) {
  const VortexLattice& L = *airframe.lattice;
  for (std::size_t j = 0; j < L.strips(); ++j) flaps[j] = FlapEffect{};
  for (const ControlPanel& c : airframe.control_strips) {
    const std::size_t j = static_cast<std::size_t>(c.index);
    const FlapEffect f =
        flap_effect(c.hinge_xc, section_deflection(c, controls, L.strip_span_b[j]));
    flaps[j].alpha_shift += f.alpha_shift;
    flaps[j].dcm += f.dcm;
  }
}

}  // namespace

std::vector<FlapEffect> strip_flaps(const Airframe& airframe, const Controls& controls) {
  std::vector<FlapEffect> flaps(airframe.lattice ? airframe.lattice->strips() : 0);
  if (airframe.lattice) strip_flaps(airframe, controls, flaps.data());
  return flaps;
}

// Without a deflected control the lattice is evaluated exactly as without controls.
Wrench vortex_lattice_wrench(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b,
                             double rho, const Controls& controls) {
  Wrench w;
  if (!airframe.lattice) return w;
  if (!any_deflected(controls, airframe.controls.size()) || airframe.control_strips.empty()) {
    lattice_wrench(*airframe.lattice, airframe.airfoils, v_b, omega_b, rho, w.F_b, w.M_b);
    return w;
  }
  std::array<FlapEffect, max_lattice_strips> flaps;
  strip_flaps(airframe, controls, flaps.data());
  lattice_wrench(*airframe.lattice, airframe.airfoils, v_b, omega_b, rho, w.F_b, w.M_b,
                 flaps.data());
  return w;
}

LatticeFailures& lattice_failures() {
  thread_local LatticeFailures failures;
  return failures;
}

std::string describe(const LatticeFailures& f) {
  if (f.count == 0) return {};
  return fmt::format(
      "{} of the vortex lattice did not converge: its decambering (strips past their maximum "
      "lift) left a section's lift up to {:.3g} off its table after {} steps (tolerance {:.0e}), "
      "at alpha {:.2f} deg, beta {:.2f} deg; the loads there are its last iterate's, approximate "
      "(docs/equations.md, 'Decambering')",
      f.count == 1 ? std::string("an evaluation") : fmt::format("{} evaluations", f.count),
      f.residual, f.iterations, decamber_tolerance, f.alpha / units::deg, f.beta / units::deg);
}

std::string lattice_fault(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b,
                          double rho, const Controls& controls) {
  if (!airframe.lattice) return {};
  const std::vector<FlapEffect> flaps = strip_flaps(airframe, controls);
  const bool deflected =
      any_deflected(controls, airframe.controls.size()) && !airframe.control_strips.empty();
  const LatticeSolution s = lattice_solution(*airframe.lattice, airframe.airfoils, v_b, omega_b,
                                             rho, deflected ? flaps.data() : nullptr);
  if (s.converged) return {};
  LatticeFailures f;
  f.count = 1;
  f.iterations = s.iterations;
  f.residual = s.decamber_residual;
  f.alpha = std::atan2(v_b.z(), v_b.x());
  f.beta = std::asin(std::clamp(v_b.y() / std::max(v_b.norm(), 1e-300), -1.0, 1.0));
  return describe(f);
}

}  // namespace airplane
