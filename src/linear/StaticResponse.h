#pragma once
// The static shear modulus of a saved state (SPEC §7): the omega -> 0, gamma0 -> 0 limit of the
// oscillatory shear, as one sparse linear solve instead of a dynamic run.
//
//   1. the contact network: rattlers removed, static forces, sliding contacts (ContactNetwork.h);
//   2. floppy modes: if the affine strain is a floppy motion, the state carries no shear stress,
//      G = 0 (unjammed: an answer, not an error) (FloppyModes.h);
//   3. otherwise K q = b (LinearSolve.h), G = affine + stress . q (StiffnessMatrix.h), with the
//      relative residual |K q - b| / |b|. Floppy modes that the strain does not drive make K
//      singular (gears that counter-rotate) and are solved exactly by least squares; floppy
//      modes that it drives have no static answer (kFlowing: G is the least-squares part).
// A solve that fails, or whose residual exceeds `max_residual`, in a state without floppy modes
// is a failure (status kFailed, G = NaN), which the stage reports loudly.
//
// Both treatments of sliding contacts are computed: as sliding (the paper's rule, the main
// result) and all stuck (SPEC §7: what contacts at the limit do under one sign of strain).

#include <cstddef>
#include <string>

#include "dem/ContactLaw.h"
#include "dem/SystemState.h"
#include "linear/ContactNetwork.h"
#include "linear/FloppyModes.h"
#include "linear/Solver.h"

namespace fj::linear {

enum class ResponseStatus {
  kRigid = 0,     // solved: G from K q = b
  kUnjammed = 1,  // the shear is floppy (or nothing is left after removing rattlers): G = 0
  kFailed = 2,    // singular or inaccurate solve that no floppy mode explains: an error
  kFlowing = 3,   // the strain drives floppy modes (b outside the range of K): a few disks slip
                  // on; G is the least-squares (stored) part of the response
};

std::string to_string(ResponseStatus status);

struct ShearResponse {
  ResponseStatus status = ResponseStatus::kUnjammed;
  Solver solver = Solver::kNone;
  double g = 0.0;            // d sigma_xy / d gamma
  double g_affine = 0.0;     // at q = 0 (with mu > 0 it can be negative: torques unbalanced)
  double g_nonaffine = 0.0;  // stress . q; in an unjammed state -g_affine, so that g = 0
  double residual = 0.0;     // |K q - b| / |b| (0 when nothing was solved)
  FloppyCount floppy;
  std::string message;       // why a solve failed
};

struct StaticResult {
  std::size_t disks = 0, rattlers = 0;
  std::size_t contacts = 0;  // between kept disks
  std::size_t stuck = 0, sliding = 0;  // of those: the paper's rule |k_t delta| >= mu k_n xi
  std::size_t restuck = 0;   // sliding contacts of disks with no stuck one: respond as stuck
  ShearResponse response;    // sliding contacts as sliding
  ShearResponse all_stuck;   // every contact stuck (equal to `response` when none slides)
};

struct StaticOptions {
  double max_residual = 1e-8;
};

// `known`: the network's floppy modes when the caller knows them (skips the count).
ShearResponse shear_response(const ContactNetwork& net, const dem::ContactLaw& law,
                             const StaticOptions& options = {},
                             const FloppyCount* known = nullptr);

StaticResult static_response(const dem::SystemState& state, const dem::ContactLaw& law,
                             const StaticOptions& options = {});

}  // namespace fj::linear
