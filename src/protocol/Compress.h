#pragma once
// The compress protocol (SPEC §4): from a generated state, with friction mu on, repeat
//   phi_{n+1} = phi_n + Delta phi;  L, r_i scaled by sqrt(phi_n / phi_{n+1});  relax
// and hand over the relaxed state at every phi of the save grid.
//
// Relaxed means what spec.relax says: at least t_relax_min, then T < T_th (the cold rule), or
// with relax.mechanical_rest also a balanced or unjammed network (dem/Rest.h, docs/rest.md).
// Under the rest rule two more things hold (docs/rest.md):
// - verification: a state to be saved is relaxed verify_time more and relaxed again; it is
//   saved only when its static pressure changed by at most verify_rtol over that window
//   (otherwise the window repeats, from where the trajectory now is: one trajectory, and the
//   saved state is the one it reached), or when it is unjammed;
// - schedule (coarse_delta_phi > 0): steps of coarse_delta_phi (stopping at every save phi)
//   until the first balanced state; back to the last unjammed state before it, then steps of
//   Delta phi up to fine_above past the first balanced one; then coarse steps again. The
//   discarded excursion is never handed over, so every saved state lies on the trajectory.

#include <functional>
#include <optional>
#include <vector>

#include "dem/Relaxation.h"
#include "dem/Simulation.h"

namespace fj::protocol {

struct CompressSpec {
  dem::ContactLaw law;          // mu > 0: frictional packings, one history per mu
  double delta_phi = 1e-4;
  std::vector<double> save;     // packing fractions to hand over, on the grid phi_I + k Delta phi
  dem::IntegratorSettings integrator;
  dem::RelaxSettings relax;
  double verify_time = 0.0;       // tau; 0: no verification window
  double verify_rtol = 1e-3;      // |P_after - P_before| / P_before allowed over the window
  int verify_max_windows = 1000;  // more is a RelaxationError
  double coarse_delta_phi = 0.0;  // 0: every step is delta_phi (a multiple of delta_phi)
  double fine_above = 0.01;       // fine steps up to this far past the first balanced state
};

// How a handed-over state was reached and tested.
struct SavedRest {
  dem::RestMeasure rest;            // of the saved state
  dem::RestClass rest_class = dem::RestClass::kMoving;
  double relax_time = 0.0;          // tau relaxed at this phi (with every verification window)
  double pressure_change = 0.0;     // |dP| / P over the last verification window (NaN: none)
  int windows = 0;                  // verification windows run
};

using SavedCallback =
    std::function<void(double phi, const dem::SystemState& state, const SavedRest& rest)>;

// The schedule's phases: coarse until a balanced state, fine through phi_c, coarse again.
enum class CompressPhase { kSearch = 0, kFine = 1, kAbove = 2 };

// Where a compression stands after a step: everything it needs to go on exactly as if it had not
// stopped (a Simulation made from a state continues bitwise: tests/dem, NeighbourList). The
// compress stage's checkpoint holds one (pipeline/paths/CompressCheckpoint.h).
struct CompressCursor {
  long k = 0;  // grid steps done: the state is at phi_I + k Delta phi
  CompressPhase phase = CompressPhase::kFine;
  std::optional<long> fine_until;                 // kFine: the last fine step, once known
  std::optional<dem::SystemState> last_unjammed;  // kSearch: where to go back to
  long last_unjammed_k = 0;
  dem::SystemState state;  // relaxed at step k; Simulation::resume_state(), every spring kept
};

struct CompressHooks {
  std::function<void(double phi)> progress;  // after every step
  // After every step (and its save): checkpoint_due() is asked, and when it says yes,
  // checkpoint() is given the cursor. checkpoint() may throw to stop the run there.
  std::function<bool()> checkpoint_due;
  std::function<void(const CompressCursor&)> checkpoint;
};

// Calls `saved(phi, state, rest)` for every phi of spec.save, in increasing order. The grid is
// phi_I + k Delta phi with phi_I the packing fraction of `start`; a save phi off the grid by
// more than 1e-9 is an error, reported before any work is done. With `resume` (a cursor a
// checkpoint of the same start and spec handed over), it goes on from there: the states saved
// after it are bitwise those of a run that never stopped, and those before are not handed over
// again.
void compress(const dem::SystemState& start, const CompressSpec& spec, const SavedCallback& saved,
              const CompressHooks& hooks = {}, const CompressCursor* resume = nullptr);

// Refuses a schedule compress cannot follow (std::invalid_argument): a coarse step without the
// rule of rest, or one that is not a whole multiple of delta_phi. compress calls it first.
void check_schedule(const CompressSpec& spec);

// The grid steps k (phi = phi_I + k Delta phi) of the save list, validated.
std::vector<long> grid_steps(double phi_initial, double delta_phi, const std::vector<double>& save);

}  // namespace fj::protocol
