#pragma once
/// @file study/lattice_convergence.hpp
/// The vortex lattice against its own size: trim, lift slope, the five modes and the neutral
/// dihedral of one spec flown on lattices refined by a factor, every surface's spanwise strips
/// and chordwise elements scaled together (docs/vortex-lattice.md, "Convergence with the
/// lattice's size").

#include <cstddef>
#include <functional>
#include <vector>

#include "airplane/airframe.hpp"
#include "airplane/modes.hpp"
#include "airplane/study/neutral_dihedral.hpp"
#include "airplane/trim.hpp"
#include "airplane/units.hpp"

namespace airplane {

/// `spec` with the vortex lattice as its aerodynamics and every surface generator's lattice
/// scaled by `refinement` (> 0): lattice_strips and lattice_chordwise (their defaults, when
/// the spec leaves them 0) times the factor, rounded to the nearest whole number, at least 1.
/// Explicit panels keep their lattice (one strip of default_lattice_chordwise elements).
/// Throws InputError when `refinement` is not a finite number > 0.
AirframeSpec with_lattice_refinement(AirframeSpec spec, double refinement);

/// One lattice size.
struct LatticeConvergenceRow {
  double refinement = 1.0;  ///< the factor on every surface's strips and chordwise elements
  int vortices = 0;         ///< horseshoe vortices of the lattice
  int strips = 0;           ///< spanwise strips of the lattice, both halves of every surface
  TrimResult trim;          ///< the glide: alpha, cl_alpha, cm_alpha, ...
  std::vector<Mode> modes;  ///< the modes about it (find_modes), at the spec's own dihedral
  NeutralDihedral neutral;  ///< the dihedral of neutral spiral stability (neutral_dihedral)
};

/// The study: one row per refinement, in the order given.
struct LatticeConvergence {
  double altitude = 0.0;  ///< m
  std::vector<LatticeConvergenceRow> rows;
};

struct LatticeConvergenceOptions {
  /// The refinements; the default spans 0.5 ... 3 times the default lattice (about 40 to 1440
  /// vortices on the note's airframe).
  std::vector<double> refinements = {0.5, 1.0, 1.5, 2.0, 3.0};
  double altitude = 5000.0 * units::ft;  ///< m, of the trimmed glide
  int threads = 0;                       ///< 0: all cores
  /// Called from a worker thread after each row, with the number finished so far.
  std::function<void(std::size_t)> done;
};

/// Trims, linearises and finds the neutral dihedral (searched from [0, 8 deg]) of
/// with_lattice_refinement(spec, r) for every refinement r, the rows in parallel. Throws
/// InputError for a refinement that is not > 0 or a lattice that does not compile,
/// RuntimeFailure for one that cannot be trimmed.
LatticeConvergence lattice_convergence(const AirframeSpec& spec,
                                       const LatticeConvergenceOptions& options = {});

}  // namespace airplane
