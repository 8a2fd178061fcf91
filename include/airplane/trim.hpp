#pragma once
/// @file trim.hpp
/// Trim: the steady, straight, wings-level power-off glide of an airframe without controls,
/// and the note's initial condition (trim plus a sideslip).
///
/// With the rates zero and no sideslip every panel sees the same air velocity, so each panel
/// force scales with the dynamic pressure and the pitching moment coefficient Cm depends on
/// the angle of attack alone. The glide is then found in three exact steps
/// (docs/equations.md, "Trim"):
///   1. alpha: the root of Cm(alpha) = 0 with dCm/dalpha < 0 and positive lift, nearest zero;
///   2. gamma: the aerodynamic force must balance the weight, so it points straight up:
///      tan gamma = -D / L;
///   3. airspeed: q S_ref |C_F| = W.

#include "airplane/airframe.hpp"
#include "airplane/dynamics.hpp"
#include "airplane/state.hpp"

namespace airplane {

/// The trimmed glide.
struct TrimResult {
  double altitude;       ///< m (geometric)
  double alpha;          ///< body angle of attack, rad
  double gamma;          ///< flight-path angle, rad (negative: descending)
  double theta;          ///< pitch attitude alpha + gamma, rad
  double tas;            ///< true airspeed, m/s
  double cas;            ///< calibrated airspeed, m/s
  double eas;            ///< equivalent airspeed, m/s
  double q;              ///< dynamic pressure, Pa
  double cl;             ///< airframe lift coefficient on the reference (wing) area
  double cd;             ///< airframe drag coefficient on the reference area
  double cm_alpha;       ///< dCm/dalpha at trim, 1/rad (negative: statically stable)
  double cl_alpha;       ///< dCL/dalpha at trim, 1/rad
  double static_margin;  ///< -cm_alpha / cl_alpha, fraction of the reference chord
  double residual;       ///< max(|sum F| / W, |sum M| / (W c_ref)) at the trimmed state
  State state;           ///< the trimmed state: wings level, heading north, at `altitude`
};

/// Trims `airframe` at `altitude_m` (geometric, m) in `env`: its gravity g sets the weight,
/// its density (when set, else the standard atmosphere's at `altitude_m`) the airspeed. Throws
/// RuntimeFailure, saying why, when no steady glide exists: no panels, the pitching moment
/// never vanishes, the only equilibria are statically unstable or have negative lift, or the
/// airspeed is not subsonic; OutsideAtmosphere for an altitude outside the atmosphere model.
TrimResult trim(const Airframe& airframe, double altitude_m, const Environment& env = {});

/// The trimmed state with a sideslip: the body-axis air velocity is turned by `beta` (rad,
/// positive: air from the right, v > 0) at the same airspeed and angle of attack; the
/// attitude is unchanged. The note starts its flights with beta = 1 deg.
State with_sideslip(const TrimResult& trim, double beta);

/// `x` banked by `phi` (rad, positive: right wing down) about its wind x axis, the direction
/// of its air velocity: the attitude turned by phi about R_nb v_b, with the body-axis velocity
/// and rates as they are, so that airspeed, angle of attack and sideslip stay those of x and
/// the flight path keeps its direction. The start of the flight-test spiral check (a trimmed
/// airframe banked and released). Throws InputError when x has no airspeed (no wind axis).
State with_bank(const State& x, double phi);

/// Pitching moment coefficient about the CG, on the reference area and chord, at angle of
/// attack alpha (rad) with no sideslip and no rotation.
double pitching_moment_coefficient(const Airframe& airframe, double alpha);

}  // namespace airplane
