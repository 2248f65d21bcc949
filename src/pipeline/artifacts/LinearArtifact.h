#pragma once
// The linear artifact (stage `linear`, SPEC §7): the static response of every saved state of one
// compress artifact, its one writer and its one reader (docs/store.md, "Layouts").
//
//   linear/states   table, one row per saved state, in the compress artifact's order:
//     state, phi, z, z_raw, pressure                    (from the compress artifact's index)
//     G, G_affine, G_nonaffine, status, solver, residual  (sliding contacts as sliding)
//     floppy_modes, self_stresses, shear_residual
//     G_stuck, status_stuck, solver_stuck, residual_stuck, floppy_modes_stuck   (all stuck)
//     disks, rattlers, contacts, stuck, sliding, restuck
//     unjammed_by_rule   1 when the rule of rest classed the state unjammed (P below
//                        relax.P_floor, still creeping: docs/rest.md), else 0; from the index
//   linear/states attributes status_codes, solver_codes (the codes' names)
//   results/summary fit scalars: mu, states, rigid, unjammed, flowing (errors NaN)

#include <string>
#include <vector>

#include "linear/StaticResponse.h"
#include "pipeline/artifacts/Layout.h"
#include "store/Artifact.h"
#include "store/Content.h"

namespace fj::pipeline {

inline constexpr Layout kLinearLayout{"linear", 2};

struct LinearRow {
  std::size_t state = 0;
  double phi = 0.0, z = 0.0, z_raw = 0.0, pressure = 0.0;
  bool unjammed_by_rule = false;
  linear::StaticResult result;
};

void put_linear(store::Content& content, double mu, const std::vector<LinearRow>& rows);

// What the readers need of a linear artifact: the compress artifact it answers, mu, and per
// state phi, G (the paper's rule), G with every contact stuck, the status, and whether the rule
// of rest classed the state unjammed (then below G_th whatever its G, as find_phic takes it).
struct LinearState {
  double phi = 0.0, g = 0.0, g_stuck = 0.0;
  linear::ResponseStatus status = linear::ResponseStatus::kRigid;
  double floppy_modes = 0.0, sliding = 0.0, z = 0.0;
  bool unjammed_by_rule = false;
};

struct LinearInput {
  std::string key, sample;  // sample: the compress artifact's key
  double mu = 0.0;
  std::vector<LinearState> states;  // ascending phi
  // The state at phi (to 1e-9); nullptr when there is none.
  const LinearState* at(double phi) const;
};

// InputError when `a` is not a linear artifact.
LinearInput linear_input(const store::Artifact& a);

}  // namespace fj::pipeline
