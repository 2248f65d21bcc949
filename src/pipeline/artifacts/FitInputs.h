#pragma once
// The inputs of the fit stages (fit_scaling, fit_g0_dz): shear artifacts (G at one mu, phi,
// gamma0) and find_phic artifacts (phi_c and Z0 of one (mu, sample)), read, checked, matched and
// grouped into amplitude sweeps, each with its G_lin (SPEC §4, docs/fit-stages.md).
//
// - A sample is a compress artifact: a shear's and a find_phic's input key. A sweep is the
//   shears of one sample at one phi (every gamma0): one state, one G_lin.
// - phi_c of a sweep: phi_c_of its sample (SamplePhiC.h): its own find_phic when given;
//   otherwise the mean phi_c of the find_phic artifacts at the same mu (phi_c_samples says how
//   many; phi_c_own = false).
// - The artifacts are read through their schemas (ShearArtifact.h, PhicArtifact.h,
//   LinearArtifact.h); the fits' g_lin table is GLinTable.h.
// - Inputs are deduplicated by key and sorted (shears first, then find_phic), because their
//   order enters the key.

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/LinearExtrapolation.h"
#include "params/Params.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/Artifact.h"

namespace fj::pipeline {

struct FitInputs {
  std::vector<ShearInput> shears;         // sorted by key
  std::vector<PhicInput> phic;            // sorted by key
  std::vector<LinearInput> linear;        // sorted by key; G_lin from these when given
  std::vector<std::string> samples;       // sorted compress keys of all inputs: the `sample` column
  std::vector<std::string> keys() const;  // shear keys, then find_phic keys
  std::vector<std::string> shear_keys() const;
  std::vector<std::string> phic_keys() const;
  std::vector<std::string> linear_keys() const;
  const LinearInput* linear_of(const std::string& compress_key) const;
  std::size_t sample_index(const std::string& compress_key) const;
};

// Reads every artifact (file or key); InputError (exit 2) for a missing artifact, a wrong
// stage, shear artifacts whose shear params (other than phi and gamma0) differ, two linear
// artifacts of one compression, or no shears when `shears_required`.
FitInputs read_fit_inputs(const std::filesystem::path& root, const std::vector<std::string>& shears,
                          const std::vector<std::string>& phic,
                          const std::vector<std::string>& linear = {}, bool shears_required = true);

struct Sweep {
  std::string sample;
  double mu = 0.0, phi = 0.0;
  std::vector<std::size_t> shears;  // indices into FitInputs::shears, ascending gamma0
  bool has_phi_c = false;
  double phi_c = 0.0;
  double phi_c_error = 0.0;       // the own sample's; of a mean, the larger of SE and the grid's
  bool phi_c_own = false;         // the sample's own find_phic
  std::size_t phi_c_samples = 0;  // find_phic artifacts averaged
  bool has_g_lin = false;
  analysis::LinearLimit g_lin;
  std::string g_lin_problem;  // why there is no G_lin
  double dphi() const { return phi - phi_c; }
};

// Throws InputError when no find_phic of the sweep's mu is among the inputs, naming the mu and
// the sweep's first shear: a fit needs phi_c for every state it reads.
void require_phi_c(const Sweep& sweep, const FitInputs& inputs);

// G_lin's extrapolation settings from fit.gamma0_min and fit.lin_points (the defaults, unread,
// under fit.g_lin_method = static, which extrapolates nothing).
analysis::LinearLimitOptions linear_limit_options(const params::Params& p);

// The sweeps, sorted by (mu, sample, phi), with phi_c where a find_phic of that mu is given and
// G_lin where the amplitudes allow (extrapolate_to_zero_amplitude with `options`), or, when
// linear artifacts are given, G_static of the sample's linear artifact at that phi.
std::vector<Sweep> make_sweeps(const FitInputs& inputs,
                               const analysis::LinearLimitOptions& options);

// With no shears (fit_g0_dz with the static G_lin): one sweep per sample that has its own
// find_phic and a linear artifact, at each phi_c + dphi, G_lin = G_static there. InputError when
// a phi_c + dphi is not a saved state of the compression.
std::vector<Sweep> static_sweeps(const FitInputs& inputs, const std::vector<double>& dphi);

// The mean G of the mu = 0 shears at this phi and gamma0 (to 1e-9), NaN when there is none.
double frictionless_g(const FitInputs& inputs, double phi, double gamma0);

}  // namespace fj::pipeline
