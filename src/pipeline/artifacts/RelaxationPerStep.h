#pragma once
// The relaxation per compression step below phi_c of one compression: how long its protocol
// relaxed each step where the packing creeps towards jamming (the protocol figure, the report's
// protocol table). The mean of the index's relax_time (tau relaxed at each saved state, with its
// verification windows; under relax.method = fire iterations x dt, work in steps of the dynamics)
// over the saved states with phi_c - kCreepWindow <= phi < phi_c; when none lies there, over every
// saved state below phi_c; NaN when still none. A relax_time that is not finite (an artifact
// written before it was recorded) is left out.

#include <vector>

#include "pipeline/artifacts/CompressArtifact.h"

namespace fj::pipeline {

// The unjammed stretch just below jamming where the rule of rest spends most of its time
// (docs/rest.md, "Cost": at N = 4000, mu = 0.01, the 47 steps of 0.840-0.8446 relaxed 56% of the
// compression's tau).
inline constexpr double kCreepWindow = 0.005;

double relaxation_per_step(const std::vector<CompressRow>& index, double phi_c);

}  // namespace fj::pipeline
