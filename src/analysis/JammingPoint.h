#pragma once
// phi_c for one (mu, sample) (SPEC §4, supplement "Determination of transition point"): the
// smallest phi on the grid of saved compression states whose G at gamma0 = 1e-7 exceeds
// G_th = 1e-3 k_n. Each G costs a shear run, so the grid is scanned coarse-then-fine:
//  1. coarse: indices 0, s, 2s, ... (and the last index), ascending, until the first G > G_th;
//  2. fine: the indices strictly between the last coarse point below and that one, ascending,
//     until the first G > G_th (none: the coarse point is phi_c);
//  3. confirm: the next `confirm_above` grid points above phi_c, which should also be > G_th.
// About n/s + s + confirm_above evaluations; s = ceil(sqrt(n)) by default.
//
// Assumption: G(phi) is a step, <= G_th below phi_c and > G_th from phi_c on. If it is not:
//  - a point above G_th between two coarse points below G_th is not seen (phi_c is then the
//    next crossing the coarse scan meets);
//  - within the bracket the fine scan returns the smallest phi above G_th;
//  - a G <= G_th among the confirm points sets step_confirmed = false, with a message;
// and `trials` records every phi tried with its G, in the order tried, so that a reader can see
// what happened. No grid point is evaluated twice.

#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace fj::analysis {

struct JammingScanOptions {
  double g_threshold = 1e-3;      // G_th (k_n units); "exceeds" is G > G_th
  std::size_t coarse_stride = 0;  // s; 0: ceil(sqrt(grid size))
  std::size_t confirm_above = 2;  // grid points above phi_c checked to be > G_th
};

enum class ScanPhase { kCoarse, kFine, kConfirm };

struct JammingTrial {
  std::size_t index = 0;  // into the grid
  double phi = 0.0;
  double g = 0.0;
  ScanPhase phase = ScanPhase::kCoarse;
};

struct JammingPointResult {
  bool found = false;           // some tried G exceeded G_th
  double phi_c = 0.0;           // valid when found
  std::size_t index = 0;        // grid index of phi_c
  bool at_grid_start = false;   // phi_c is the first grid point: the transition may lie below
  bool step_confirmed = false;  // all confirm points above phi_c exceeded G_th as well
  std::vector<JammingTrial> trials;
  std::string message;
};

// `phi_grid`: strictly increasing, finite, non-empty. `g_of_phi(phi)` is called only with grid
// values and must return a finite G (else std::runtime_error naming phi). Throws
// std::invalid_argument for a bad grid or threshold. Not finding phi_c is not thrown:
// found = false and a message.
[[nodiscard]] JammingPointResult find_jamming_point(std::span<const double> phi_grid,
                                                    const std::function<double(double)>& g_of_phi,
                                                    const JammingScanOptions& options = {});

// The error of a phi_c located on a save grid: phi_c = grid[index] is known only to the step
// below it, over which the jamming point is taken as uniform: step / sqrt(12). (index 0: the
// step above; a one-point grid: NaN.)
double phi_c_grid_error(std::span<const double> grid, std::size_t index);

}  // namespace fj::analysis
