#pragma once
// The compression a stage builds from the params (SPEC §4, docs/rest.md): its schedule (Delta
// phi, the save grid, the coarse steps below the first balanced state), its contact law and its
// relaxation, beside the list of the params keys that determine it (what compress's key holds,
// pipeline/cli/StageKeys.h), so that a key read here and a key keyed are seen together.

#include <string>
#include <vector>

#include "dem/Simulation.h"
#include "params/Params.h"
#include "protocol/Compress.h"

namespace fj::pipeline {

// The params a compression reads: those of the cold rule, and the rule of rest's and FIRE's
// when chosen.
std::vector<std::string> compress_param_keys(const params::Params& p);

// The spec of a compression with friction mu that saves the states of `save` (save_grid).
protocol::CompressSpec compress_spec(const params::Params& p, double mu, std::vector<double> save,
                                     const dem::IntegratorSettings& integrator);

// Whether the compression steps coarsely below its first balanced state (relax.rule = rest and
// compress.coarse_delta_phi > 0): only then is compress.fine_above read and keyed.
bool coarse_schedule(const params::Params& p);

// The compress stage's save grid: every compress.save_coarse in phi from phi_I, every step in
// compress.save_fine = [lo, hi], and phi_max. ParamError when the keys are inconsistent.
std::vector<double> save_grid(double phi_initial, const params::Params& p);

}  // namespace fj::pipeline
