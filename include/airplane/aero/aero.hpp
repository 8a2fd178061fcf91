#pragma once
/// @file aero/aero.hpp
/// The aerodynamics of a compiled airframe, through one front door: aero_wrench() calls the
/// stage compile() chose for it, strip theory (below) or the vortex lattice
/// (vortex_lattice_wrench; the lattice itself in vortex_lattice.hpp); both have its signature.
///
/// Strip-theory aerodynamics of flat panels. Each panel sees its own local air velocity
/// (the CG's velocity plus omega x r), takes the component in its chord-normal plane, looks up
/// its section coefficients at that plane's angle of attack, and produces lift perpendicular
/// and drag parallel to that in-plane velocity (docs/equations.md, "Panel aerodynamics").
/// The spanwise component of the flow produces no force (simple sweep theory). A deflected
/// control surface shifts its panels' angle of attack in the table and adds to their section
/// moment (controls.hpp; docs/equations.md, "Control surfaces").

#include <string>

#include "airplane/aero/airframe.hpp"
#include "airplane/aero/vortex_lattice.hpp"
#include "airplane/core/math.hpp"
#include "airplane/core/wrench.hpp"

namespace airplane {

/// What one panel produces and sees.
struct PanelLoad {
  Vec3 F_b = Vec3::Zero();  ///< force, N, body axes
  Vec3 M_b = Vec3::Zero();  ///< moment about the CG (r x F plus the section moment), N m
  double alpha = 0.0;       ///< local angle of attack in the chord-normal plane, rad
  double q = 0.0;           ///< local dynamic pressure of the in-plane velocity, Pa
  AirfoilCoefficients coefficients;
};

/// The load of one panel of `airframe`.
/// @param v_b      CG velocity relative to the air, body axes, m/s
/// @param omega_b  body angular velocity, body axes, rad/s
/// @param rho      air density, kg/m^3
/// @param flap     what its flaps do to its section (none by default; panel_flap())
PanelLoad panel_load(const Airframe& airframe, const Panel& panel, const Vec3& v_b,
                     const Vec3& omega_b, double rho, const FlapEffect& flap = {});

/// What `controls` do to panel `panel` (an index into airframe.panels) of `airframe`: the sum
/// of the effects of every flap on it (thin-airfoil theory superposes them).
FlapEffect panel_flap(const Airframe& airframe, std::size_t panel, const Controls& controls);

/// What `controls` do to each strip of airframe.lattice (none without a lattice).
std::vector<FlapEffect> strip_flaps(const Airframe& airframe, const Controls& controls);

/// The vortex-lattice aerodynamics stage of a compiled airframe (airframe.lattice), with the
/// signature of the strip theory's aero_wrench(): force and moment about the CG, body axes.
/// @param v_b      CG velocity relative to the air, body axes, m/s
/// @param omega_b  body angular velocity, body axes, rad/s
/// @param rho      air density, kg/m^3
/// @param controls the control deflections
Wrench vortex_lattice_wrench(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b,
                             double rho, const Controls& controls);

/// Why the vortex lattice of `airframe` gives no converged loads at this flight state: its
/// decambering found no flow the sections' tables allow (vortex_lattice_wrench() gives the
/// last iterate's there). Empty when it converges, and for an airframe without a lattice.
/// Allocates: for messages.
std::string lattice_fault(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b,
                          double rho, const Controls& controls);

/// The aerodynamic force and moment of `airframe` by the stage compile() chose for it
/// (airframe.aero): the sum of its panel loads (strip theory), or its vortex lattice's
/// (vortex_lattice_wrench); same arguments as panel_load, and the control deflections
/// (none by default).
Wrench aero_wrench(const Airframe& airframe, const Vec3& v_b, const Vec3& omega_b, double rho,
                   const Controls& controls = {});

}  // namespace airplane
