#pragma once
/// @file aero/vortex_lattice.hpp
/// Vortex-lattice aerodynamics (docs/equations.md, "Vortex lattice"). Every lifting surface is
/// covered by a lattice of horseshoe vortices, spanwise strips times chordwise elements: the
/// bound leg on the element's quarter chord, the two trailing legs to infinity along body -x,
/// the control point on the element's centre line at 1/4 + a/(4 pi) of its chord (3/4 for the
/// thin-airfoil slope a = 2 pi; AVL's CLAF placement otherwise). The circulations make the
/// normal velocity vanish at every control point, the body rates entering through omega x r;
/// the forces are Kutta-Joukowski's on every bound leg with the local velocity (free stream,
/// rotation and induced). The section tables enter strip by strip through a decambering
/// correction (Mukherjee & Gopalarathnam 2006): where a strip's table leaves the straight line
/// of its zero-lift slope, the strip's zero-lift angle is shifted until the lattice's section
/// lift equals the table's at the strip's effective angle; the profile drag and the section
/// moment are the table's at that angle.
///
/// Because the wake is fixed along body x, the influence coefficients depend on the geometry
/// only: build_lattice() solves once for the circulations per unit body velocity, per unit
/// body rate and per unit strip decambering, and for the induced velocities they cause at the
/// bound legs, so that an evaluation is a few small matrix-vector products and allocates
/// nothing.

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "airplane/aero/controls.hpp"
#include "airplane/core/math.hpp"
#include "airplane/model/airfoil.hpp"
#include "airplane/model/spec.hpp"

namespace airplane {

/// Chord law of a lattice surface along its span fraction eta in [0, 1].
enum class ChordLaw {
  linear,    ///< c = c_root (1 - (1 - taper) eta): rectangular (taper 1), triangular (taper 0)
  elliptic,  ///< c = c_root sqrt(1 - eta^2)
};

/// One spanwise strip of a lattice surface given explicitly (a sectioned surface's, whose
/// chord, sweep, dihedral and twist change from strip to strip), body axes relative to the CG.
/// Its edges lie on the surface's mean surface (LatticeSurface::e_mean_chord_b): the lattice's
/// vortices and control points sit there, the section's incidence and camber enter through
/// the normals (docs/equations.md, "Vortex lattice").
struct LatticeStrip {
  Vec3 le_a_b, le_b_b;                  ///< m, leading-edge points of the strip's two edges
  double chord_a = 1.0, chord_b = 1.0;  ///< m, the chords at those edges
  /// The span station of its control points, as a fraction of the way from edge a to edge b.
  double control = 0.5;
  Vec3 qc_mid_b;       ///< m, the section's quarter-chord point at mid-strip
  double chord = 1.0;  ///< m, mean chord (area over width)
  double width = 0.0;  ///< m, across the chord (0: from the edges)
  /// unit, the mean surface's chord axis here (zero: the surface's e_mean_chord_b)
  Vec3 e_mean_chord_b = Vec3::Zero();
  Vec3 e_chord_b = Vec3::UnitX();    ///< unit, the section's chord, towards the leading edge
  Vec3 e_normal_b = -Vec3::UnitZ();  ///< unit, the section's normal
  int airfoil = -1;                  ///< its section's airfoil (-1: the surface's)
};

/// One lifting surface to cover with a lattice, in body axes relative to the CG. Its quarter-
/// chord line is straight from `root_qc_b` to `tip_qc_b` (so it may be swept or have dihedral);
/// the chord and normal axes are the same along the span (no twist) — unless `given_strips`
/// lists its strips one by one.
struct LatticeSurface {
  std::string name;               ///< the spec's surface, for messages (empty: "lattice surface K")
  SourceLocation where;           ///< its place in its file
  Vec3 root_qc_b = Vec3::Zero();  ///< m, quarter-chord point of the root section
  Vec3 tip_qc_b = Vec3::UnitY();  ///< m, quarter-chord point of the (right) tip section
  double root_chord = 1.0;        ///< m
  ChordLaw chord_law = ChordLaw::linear;
  double taper = 1.0;                ///< tip chord / root chord of a linear chord law
  Vec3 e_chord_b = Vec3::UnitX();    ///< unit, along the chord towards the leading edge
  Vec3 e_normal_b = -Vec3::UnitZ();  ///< unit, the lift direction at zero angle of attack
  /// unit, the chord axis of the mean surface the vortices lie on (towards the leading edge):
  /// body x for a surface with an incidence (AVL's layout: the sections laid flat), the chord
  /// itself for a surface that has none of its own (an explicit panel).
  Vec3 e_mean_chord_b = Vec3::UnitX();
  bool mirror = true;  ///< also the left half, mirrored in the x-z plane
  /// Two superposed copies facing opposite ways (normals +-e_normal), merged into one sheet
  /// whose section is the pair's sum: cl(a) - cl(-a), cd(a) + cd(-a), cm(a) - cm(-a).
  bool opposed_pair = false;
  int airfoil = 0;    ///< index into the airfoil tables given to build_lattice()
  int strips = 8;     ///< spanwise strips per side
  int chordwise = 4;  ///< chordwise elements per strip
  LatticeSpacing spanwise_spacing = LatticeSpacing::cosine;
  LatticeSpacing chordwise_spacing = LatticeSpacing::cosine;
  /// The strips of the surface (its right half when mirrored), root to tip; when not empty
  /// they replace the root and tip points, the chord law, `strips`, the axes and the spanwise
  /// spacing above.
  std::vector<LatticeStrip> given_strips;
  /// Surfaces of one component (e.g. the sections of one wing, joined edge to edge) act on
  /// each other without the other-surface core, as one surface does on itself (AVL's
  /// COMPONENT); -1: a component of its own.
  int component = -1;
};

/// The compiled lattice: the geometry and everything the influence coefficients give once.
/// N elements (horseshoe vortices), S strips. Immutable once built.
struct VortexLattice {
  /// Per element: bound-leg midpoint relative to the CG (m), bound-leg vector l (m, along
  /// e_chord x e_normal, its length the element's width), t1 x l and t2 x l (m) with t1, t2
  /// unit vectors perpendicular to l, and its strip.
  std::vector<Vec3> mid_b, leg_b, t1_leg_b, t2_leg_b;
  std::vector<int> element_strip;
  /// Per element, the parts of its trailing legs that lie on the surface, from the corners to
  /// the trailing edge: vectors along the circulation (m; at a towards a, at b away from b)
  /// and their midpoints (m, relative to the CG). A cross-flow (sideslip, rotation) loads them.
  std::vector<Vec3> surface_leg_a_b, surface_leg_b_b, surface_mid_a_b, surface_mid_b_b;
  /// Per element, rows 3k, 3k+1, 3k+2: circulation Gamma_k and the induced velocity's
  /// components along t1 and t2 at the bound leg's midpoint, per unit of x = (v_b, omega_b)
  /// (3N x 6, row-major) and per unit decambering velocity u_j of each strip (3N x S,
  /// column-major: an evaluation adds the columns of the strips whose u is not zero).
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> element_x;
  Eigen::MatrixXd element_u;
  /// The Kutta-Joukowski loads of the linear lattice (every strip's decambering zero) as
  /// quadratic forms of x = (v_b, omega_b): per unit air density, component i of the force
  /// (N) is x^T force_x[i] x and of the moment about the CG (N m) x^T moment_x[i] x; the
  /// matrices are symmetric. They sum what the element loop sums, once, at build_lattice().
  std::array<Eigen::Matrix<double, 6, 6>, 3> force_x, moment_x;
  /// Per strip: the sum of its elements' circulations, per unit x (S x 6) and per unit u (S x S).
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> strip_x;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> strip_u;
  /// Per strip: reference point (quarter chord at mid-strip, m, relative to the CG), axes,
  /// area (m^2), mean chord (m), width (m), section airfoil and whether it is an opposed pair,
  /// and the straight line of its section (slope a, 1/rad; zero-lift angle alpha_0, rad).
  std::vector<Vec3> strip_r_b, strip_chord_b, strip_normal_b, strip_span_b;
  std::vector<double> strip_area, strip_chord, strip_width, strip_slope, strip_alpha0;
  /// Per strip: the part of its section's moment at zero lift (about the quarter chord) that
  /// the camber in its elements' normals carries; the table's moment is added less it.
  std::vector<double> strip_lattice_cm;
  std::vector<int> strip_airfoil;
  std::vector<char> strip_opposed;
  /// Per element, the control point (m, relative to the CG) and boundary-condition normal
  /// (the element's normal turned by the strip's zero-lift angle), kept for tests and reports.
  std::vector<Vec3> control_b, control_normal_b;
  /// Per surface: its first strip and strip count (both halves); per strip, its surface and
  /// its component (the surface's own index when it names none, else the surfaces count plus
  /// the component it names).
  std::vector<int> surface_first_strip, surface_strip_count, strip_surface, strip_component;
  /// The vortex core radius of each element's horseshoe, m: where it acts on its own surface
  /// (both halves of a mirrored one), 0.01 of the element's smaller side; where it acts on
  /// another surface, a quarter of its strip's chord (docs/equations.md, "Biot-Savart with a
  /// core"). The Trefftz plane uses the first.
  std::vector<double> core_radius, other_surface_core_radius;
  /// Every horseshoe's corners (bound leg from a to b), m, relative to the CG.
  std::vector<Vec3> corner_a_b, corner_b_b;
  std::size_t elements() const { return mid_b.size(); }
  std::size_t strips() const { return strip_area.size(); }
};

/// A velocity field the lattice's surfaces feel besides the free stream and rotation (the
/// bodies' sources and doublets, aero/body.hpp), linear in x = (v_b, omega_b): at the point
/// r_b (m, body axes relative to the CG) its velocity per unit x (3 x 6, m/s per unit x).
using OnsetField = std::function<Eigen::Matrix<double, 3, 6>(const Vec3& r_b)>;

/// The largest number of strips one lattice may have (the evaluation's scratch lives on the
/// stack).
inline constexpr int max_lattice_strips = 2048;

/// Builds the lattice of `surfaces` and factors its influence matrix once. `airfoils` are the
/// section tables the surfaces name (their slope and zero-lift angle fix each strip's straight
/// line). `onset` (optional) is a further field the surfaces feel: taken once at every control
/// point into the boundary conditions' right-hand side (the influence matrix stays the
/// surfaces' own) and at every bound leg's midpoint into the velocity of its Kutta-Joukowski
/// force (docs/equations.md, "Bodies in the lattice"). Throws InputError without a file position
/// when a surface has fewer than one strip or element, a non-positive chord, a missing airfoil, or
/// the lattice exceeds max_lattice_strips; std::runtime_error when the influence matrix is
/// singular.
VortexLattice build_lattice(const std::vector<LatticeSurface>& surfaces,
                            const std::vector<AirfoilTable>& airfoils,
                            const OnsetField& onset = {});

/// Velocity induced at `x_b` by a horseshoe of unit circulation with bound leg from a_b to b_b
/// and trailing legs to infinity along -x (m/s per m^2/s), with a Scully (Vatistas n = 1)
/// core of radius `core` (m).
Vec3 horseshoe_velocity(const Vec3& x_b, const Vec3& a_b, const Vec3& b_b, double core);

/// Everything one evaluation of the lattice finds (for tests and reports; allocates).
struct LatticeSolution {
  Eigen::VectorXd gamma;           ///< per element, m^2/s
  Eigen::VectorXd strip_gamma;     ///< per strip, m^2/s
  Eigen::VectorXd strip_cl;        ///< per strip, the lattice's section lift coefficient
  Eigen::VectorXd strip_alpha;     ///< per strip, effective angle of attack, rad
  Eigen::VectorXd strip_decamber;  ///< per strip, decambering angle delta, rad
  int iterations = 0;              ///< decambering iterations taken (0: the linear lattice)
  double decamber_residual = 0.0;  ///< max |cl_table - cl_lattice| over the strips at the end
  /// Whether the decambering converged; when not, F_b and M_b are its last iterate's.
  bool converged = true;
  Vec3 F_b = Vec3::Zero();  ///< N, body axes
  Vec3 M_b = Vec3::Zero();  ///< N m, about the CG
  /// Induced drag from the Trefftz plane (far-wake normal velocity of the trailing legs), N.
  double trefftz_drag = 0.0;
  /// Force and moment of each surface (N, N m about the CG), in the order of the surfaces.
  std::vector<Vec3> surface_F_b, surface_M_b;
};

/// The evaluations on this thread whose decambering did not converge (their loads the last
/// iterate's) since the record was last cleared, and the worst of them: for the messages of a
/// flight that met one (a flight clears it when it starts). Like errno, one per thread.
struct LatticeFailures {
  long long count = 0;    ///< evaluations whose decambering did not converge
  int iterations = 0;     ///< the worst one's decambering steps
  double residual = 0.0;  ///< its max |cl_table - cl_lattice|
  double alpha = 0.0;     ///< its flow's angle of attack atan2(w, u), rad
  double beta = 0.0;      ///< and sideslip asin(v / |v|), rad
};
LatticeFailures& lattice_failures();
/// What a LatticeFailures says, in a sentence (empty when its count is 0).
std::string describe(const LatticeFailures& failures);

/// The lattice's force and moment about the CG, body axes (N, N m), and nothing else: the
/// evaluation of the hot loop, which allocates nothing.
/// @param v_b      CG velocity relative to the air, body axes, m/s
/// @param omega_b  body angular velocity, body axes, rad/s
/// @param rho      air density, kg/m^3
/// @param flaps    per strip (lattice.strips() entries), what deflected flaps do to its section:
///                 its zero-lift angle moves by -alpha_shift, its moment by dcm; nullptr: none
void lattice_wrench(const VortexLattice& lattice, const std::vector<AirfoilTable>& airfoils,
                    const Vec3& v_b, const Vec3& omega_b, double rho, Vec3& F_b, Vec3& M_b,
                    const FlapEffect* flaps = nullptr);

/// The same evaluation with its circulations, strip values and Trefftz-plane induced drag.
/// strip_alpha is the angle the (deflected) section's table is read at; strip_decamber the
/// strips' zero-lift shifts, the flaps' included.
LatticeSolution lattice_solution(const VortexLattice& lattice,
                                 const std::vector<AirfoilTable>& airfoils, const Vec3& v_b,
                                 const Vec3& omega_b, double rho,
                                 const FlapEffect* flaps = nullptr);

}  // namespace airplane
