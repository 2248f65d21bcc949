#include "pipeline/artifacts/FitInputs.h"

#include "pipeline/cli/StageKeys.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "analysis/Format.h"
#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/artifacts/SamplePhiC.h"
#include "pipeline/paths/InputArtifact.h"
#include "pipeline/cli/InputError.h"

namespace fj::pipeline {

namespace {

using fj::analysis::fmt_g;

bool close(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
}

// The shear params that must agree between shears that are compared: all but the state (phi, or
// dphi above a find_phic) and gamma0.
std::string shared_shear_params(const store::Artifact& a) {
  return "algorithm_version " + std::to_string(a.provenance.algorithm_version) + " " +
         recorded_params_except(a, {"shear.phi", "shear.gamma0", "shear.dphi"});
}

// G_lin = G_static of the sweep's state in its sample's linear artifact; `g_smallest` is G at the
// smallest amplitude (NaN without shears), for relative_drop.
void set_static_g_lin(const FitInputs& inputs, Sweep& w, double g_smallest) {
  const LinearInput* linear = inputs.linear_of(w.sample);
  const LinearState* state = linear ? linear->at(w.phi) : nullptr;
  if (!state) {
    w.g_lin_problem = linear ? "the linear artifact has no state at phi = " + fmt_g(w.phi)
                             : "no linear artifact of this compression among --linear";
    return;
  }
  w.g_lin = {};
  w.g_lin.g_lin = state->g;
  w.g_lin.method = analysis::LinearLimitMethod::kStatic;
  w.g_lin.relative_drop = state->g != 0.0 ? (state->g - g_smallest) / state->g : NAN;
  w.has_g_lin = true;
}

}  // namespace

std::vector<std::string> FitInputs::keys() const {
  std::vector<std::string> k;
  for (const auto& s : shears) k.push_back(s.key);
  for (const auto& f : phic) k.push_back(f.key);
  return k;
}

std::vector<std::string> FitInputs::shear_keys() const {
  std::vector<std::string> k;
  for (const auto& s : shears) k.push_back(s.key);
  return k;
}

std::vector<std::string> FitInputs::phic_keys() const {
  std::vector<std::string> k;
  for (const auto& f : phic) k.push_back(f.key);
  return k;
}

std::vector<std::string> FitInputs::linear_keys() const {
  std::vector<std::string> k;
  for (const auto& l : linear) k.push_back(l.key);
  return k;
}

const LinearInput* FitInputs::linear_of(const std::string& compress_key) const {
  for (const auto& l : linear)
    if (l.sample == compress_key) return &l;
  return nullptr;
}

std::size_t FitInputs::sample_index(const std::string& compress_key) const {
  const auto it = std::lower_bound(samples.begin(), samples.end(), compress_key);
  if (it == samples.end() || *it != compress_key)
    throw std::logic_error("unknown sample " + compress_key);
  return static_cast<std::size_t>(it - samples.begin());
}

FitInputs read_fit_inputs(const std::filesystem::path& root, const std::vector<std::string>& shears,
                          const std::vector<std::string>& phic,
                          const std::vector<std::string>& linear, bool shears_required) {
  if (shears.empty() && shears_required) throw InputError("no shear artifacts given (--in)");
  FitInputs inputs;
  std::set<std::string> seen;
  std::string reference_params, reference_file;
  for (const auto& name : shears) {
    const store::Artifact a = read_input(root, name);
    if (a.provenance.stage != "shear")
      throw InputError("--in takes shear artifacts; " + a.file.string() + " is a " +
                       a.provenance.stage + " artifact");
    if (!seen.insert(a.provenance.key).second) continue;
    const std::string shared = shared_shear_params(a);
    if (reference_file.empty()) {
      reference_params = shared;
      reference_file = a.file.string();
    } else if (shared != reference_params) {
      throw InputError(
          "shear artifacts with different shear params (other than phi, gamma0) "
          "cannot be compared: " +
          reference_file + " has " + reference_params + ", " + a.file.string() + " has " + shared);
    }
    inputs.shears.push_back(shear_input(a));
  }
  for (const auto& name : phic) {
    const store::Artifact a = read_input(root, name);
    if (a.provenance.stage != "find_phic")
      throw InputError("--phic takes find_phic artifacts; " + a.file.string() + " is a " +
                       a.provenance.stage + " artifact");
    if (!seen.insert(a.provenance.key).second) continue;
    inputs.phic.push_back(phic_input(a));
  }
  for (const auto& name : linear) {
    const store::Artifact a = read_input(root, name);
    if (a.provenance.stage != "linear")
      throw InputError("--linear takes linear artifacts; " + a.file.string() + " is a " +
                       a.provenance.stage + " artifact");
    if (!seen.insert(a.provenance.key).second) continue;
    inputs.linear.push_back(linear_input(a));
  }
  std::sort(inputs.linear.begin(), inputs.linear.end(),
            [](const auto& a, const auto& b) { return a.key < b.key; });
  for (std::size_t k = 1; k < inputs.linear.size(); ++k)
    if (inputs.linear[k].sample == inputs.linear[k - 1].sample)
      throw InputError("two linear artifacts of one compress artifact " + inputs.linear[k].sample);
  std::sort(inputs.shears.begin(), inputs.shears.end(),
            [](const auto& a, const auto& b) { return a.key < b.key; });
  std::sort(inputs.phic.begin(), inputs.phic.end(),
            [](const auto& a, const auto& b) { return a.key < b.key; });
  std::set<std::string> samples;
  for (const auto& s : inputs.shears) samples.insert(s.sample);
  for (const auto& f : inputs.phic) samples.insert(f.sample);
  for (const auto& l : inputs.linear) samples.insert(l.sample);
  inputs.samples.assign(samples.begin(), samples.end());
  // Two find_phic of one sample (other params) would make phi_c ambiguous.
  std::map<std::string, const PhicInput*> by_sample;
  for (const auto& f : inputs.phic) {
    const auto [it, fresh] = by_sample.emplace(f.sample, &f);
    if (!fresh)
      throw InputError("two find_phic artifacts of one compress artifact " + f.sample + ": " +
                       it->second->file.string() + " and " + f.file.string());
  }
  return inputs;
}

std::vector<Sweep> make_sweeps(const FitInputs& inputs,
                               const analysis::LinearLimitOptions& options) {
  std::map<std::tuple<double, std::string, double>, Sweep> by_state;
  for (std::size_t k = 0; k < inputs.shears.size(); ++k) {
    const ShearInput& s = inputs.shears[k];
    Sweep& w = by_state[{s.mu, s.sample, s.phi}];
    w.sample = s.sample;
    w.mu = s.mu;
    w.phi = s.phi;
    w.shears.push_back(k);
  }
  std::vector<Sweep> sweeps;
  for (auto& [state, w] : by_state) {
    std::sort(w.shears.begin(), w.shears.end(), [&](std::size_t a, std::size_t b) {
      return inputs.shears[a].gamma0 < inputs.shears[b].gamma0;
    });
    for (std::size_t k = 1; k < w.shears.size(); ++k)
      if (close(inputs.shears[w.shears[k]].gamma0, inputs.shears[w.shears[k - 1]].gamma0))
        throw InputError("two shear artifacts of one state (mu = " + fmt_g(w.mu) +
                         ", phi = " + fmt_g(w.phi) +
                         ") at one gamma0: " + inputs.shears[w.shears[k - 1]].file.string() +
                         " and " + inputs.shears[w.shears[k]].file.string());
    const SamplePhiC phi_c = phi_c_of(w.sample, w.mu, inputs.phic);
    w.has_phi_c = phi_c.found();
    w.phi_c = phi_c.found() ? phi_c.value : 0.0;
    w.phi_c_error = phi_c.found() ? phi_c.error : 0.0;
    w.phi_c_own = phi_c.own;
    w.phi_c_samples = phi_c.samples;
    if (!inputs.linear.empty()) {
      set_static_g_lin(inputs, w, inputs.shears[w.shears.front()].g);
      sweeps.push_back(std::move(w));
      continue;
    }
    std::vector<double> gamma0, g;
    for (std::size_t k : w.shears) {
      gamma0.push_back(inputs.shears[k].gamma0);
      g.push_back(inputs.shears[k].g);
    }
    try {
      w.g_lin = analysis::extrapolate_to_zero_amplitude(gamma0, g, options);
      w.has_g_lin = true;
    } catch (const std::invalid_argument& e) {
      w.g_lin_problem = e.what();
    }
    sweeps.push_back(std::move(w));
  }
  return sweeps;
}

std::vector<Sweep> static_sweeps(const FitInputs& inputs, const std::vector<double>& dphi) {
  std::vector<Sweep> sweeps;
  for (const PhicInput& f : inputs.phic) {
    const LinearInput* linear = inputs.linear_of(f.sample);
    if (!linear) continue;
    for (double d : dphi) {
      Sweep w;
      w.sample = f.sample;
      w.mu = f.mu;
      w.phi = f.phi_c + d;
      w.has_phi_c = w.phi_c_own = true;
      w.phi_c = f.phi_c;
      w.phi_c_error = f.phi_c_error;
      w.phi_c_samples = 1;
      if (!linear->at(w.phi))
        throw InputError("phi_c + " + fmt_g(d) + " = " + fmt_g(w.phi) + " (phi_c of " +
                         f.file.string() + ") is not a saved state of the compression " +
                         f.sample + ": choose " + kG0StaticDphiKey + " on compress.delta_phi steps "
                         "within compress.save_fine");
      set_static_g_lin(inputs, w, NAN);
      sweeps.push_back(std::move(w));
    }
  }
  std::sort(sweeps.begin(), sweeps.end(), [](const Sweep& a, const Sweep& b) {
    return std::tie(a.mu, a.sample, a.phi) < std::tie(b.mu, b.sample, b.phi);
  });
  return sweeps;
}

double frictionless_g(const FitInputs& inputs, double phi, double gamma0) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& s : inputs.shears)
    if (s.mu == 0.0 && std::fabs(s.phi - phi) <= 1e-9 && close(s.gamma0, gamma0)) {
      sum += s.g;
      ++n;
    }
  return n > 0 ? sum / static_cast<double>(n) : NAN;
}

void require_phi_c(const Sweep& sw, const FitInputs& inputs) {
  if (!sw.has_phi_c)
    throw InputError("no find_phic artifact with mu = " + analysis::fmt_g(sw.mu) +
                     " among --phic, needed by " + inputs.shears[sw.shears.front()].file.string());
}

analysis::LinearLimitOptions linear_limit_options(const params::Params& p) {
  analysis::LinearLimitOptions lin;
  if (static_g_lin(p)) return lin;  // G_static extrapolates nothing: not read, not in the key
  lin.gamma0_min = p.real("fit.gamma0_min");
  lin.n_points = static_cast<std::size_t>(p.integer("fit.lin_points"));
  return lin;
}

}  // namespace fj::pipeline
