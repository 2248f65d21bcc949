#include "protocol/Compress.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace fj::protocol {

std::vector<long> grid_steps(double phi_initial, double delta_phi, const std::vector<double>& save) {
  if (!(delta_phi > 0.0)) throw std::invalid_argument("compress: delta_phi must be > 0");
  std::vector<long> steps;
  for (double phi : save) {
    const double k = (phi - phi_initial) / delta_phi;
    const long kk = std::lround(k);
    if (kk < 0 || std::fabs(phi - (phi_initial + static_cast<double>(kk) * delta_phi)) > 1e-9) {
      std::ostringstream msg;
      msg << "compress: save phi " << phi << " is not on the grid phi_I + k delta_phi (phi_I = "
          << phi_initial << ", delta_phi = " << delta_phi << ")";
      throw std::invalid_argument(msg.str());
    }
    steps.push_back(kk);
  }
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

void check_schedule(const CompressSpec& spec) {
  if (!(spec.coarse_delta_phi > 0.0)) return;
  if (!spec.relax.mechanical_rest)
    throw std::invalid_argument(
        "compress: a coarse schedule needs the rule of rest (it steps coarsely until a balanced "
        "state, which the cold rule does not test)");
  const double ratio = spec.coarse_delta_phi / spec.delta_phi;
  if (ratio < 1.0 || std::fabs(ratio - std::round(ratio)) > 1e-6) {
    std::ostringstream msg;  // a coarse step must land on the fine grid the saves are on
    msg << "compress: coarse_delta_phi = " << spec.coarse_delta_phi
        << " must be a whole multiple of delta_phi = " << spec.delta_phi;
    throw std::invalid_argument(msg.str());
  }
}

namespace {

// Relaxes at the current phi (and verifies, when the state is to be saved and a window is set).
SavedRest relax_here(dem::Simulation& sim, const CompressSpec& spec, bool verify) {
  const double t0 = sim.time();
  dem::RelaxResult r = dem::relax(sim, spec.relax);
  SavedRest out;
  out.pressure_change = std::numeric_limits<double>::quiet_NaN();
  if (verify && spec.relax.mechanical_rest && spec.verify_time > 0.0) {
    dem::RelaxSettings again = spec.relax;
    again.min_time = spec.verify_time;
    while (r.rest_class == dem::RestClass::kBalanced) {
      if (out.windows == spec.verify_max_windows) {
        std::ostringstream msg;
        msg << "compress: the state at phi = " << dem::packing_fraction(sim) << " kept changing its "
            << "pressure by more than verify_rtol = " << spec.verify_rtol << " over "
            << out.windows << " windows of " << spec.verify_time << " tau (last change "
            << out.pressure_change << ")";
        throw dem::RelaxationError(msg.str());
      }
      const double before = r.rest.pressure;
      r = dem::relax(sim, again);
      ++out.windows;
      out.pressure_change = std::fabs(r.rest.pressure - before) / before;
      if (out.pressure_change <= spec.verify_rtol) break;
    }
  }
  out.rest = r.rest;
  out.rest_class = r.rest_class;
  out.relax_time = sim.time() - t0;
  return out;
}

}  // namespace

void compress(const dem::SystemState& start, const CompressSpec& spec, const SavedCallback& saved,
              const std::function<void(double)>& progress) {
  const double phi_initial = start.packing_fraction();
  const std::vector<long> steps = grid_steps(phi_initial, spec.delta_phi, spec.save);
  if (steps.empty()) return;
  check_schedule(spec);
  const long coarse = spec.coarse_delta_phi > 0.0
                          ? std::lround(spec.coarse_delta_phi / spec.delta_phi)
                          : 1L;
  const long fine_span = std::lround(spec.fine_above / spec.delta_phi);
  const auto phi_of = [&](long k) { return phi_initial + static_cast<double>(k) * spec.delta_phi; };
  const auto is_saved = [&](long k) { return std::binary_search(steps.begin(), steps.end(), k); };

  dem::Simulation sim(start, spec.law, dem::ShearProtocol{}, spec.integrator);
  // The schedule: kSearch (coarse, until a balanced state), kFine, kAbove (coarse again).
  enum class Phase { kSearch, kFine, kAbove } phase = coarse > 1 ? Phase::kSearch : Phase::kFine;
  std::optional<long> fine_until;  // kFine: the last fine step, once a balanced state is seen
  std::optional<dem::SystemState> last_unjammed;  // kSearch: where to go back to
  long last_unjammed_k = 0;

  long k = 0;
  if (is_saved(0)) {  // the start itself, relaxed once with friction on
    const SavedRest r = relax_here(sim, spec, true);
    saved(phi_initial, sim.state(), r);
  }
  last_unjammed = sim.state();
  while (k < steps.back()) {
    const long stride = phase == Phase::kFine ? 1 : coarse;
    const auto next_save = std::upper_bound(steps.begin(), steps.end(), k);
    const long k_next = std::min(k + stride, *next_save);
    dem::compress_to(sim, phi_of(k_next));
    const bool save = is_saved(k_next);
    const SavedRest r = relax_here(sim, spec, save);
    const bool balanced = spec.relax.mechanical_rest && r.rest_class == dem::RestClass::kBalanced;
    if (phase == Phase::kSearch && balanced) {
      // Back to the last unjammed state and through phi_c finely; this excursion never happened.
      sim = dem::Simulation(*last_unjammed, spec.law, dem::ShearProtocol{}, spec.integrator);
      k = last_unjammed_k;
      phase = Phase::kFine;
      last_unjammed.reset();
      continue;
    }
    k = k_next;
    if (progress) progress(phi_of(k));
    if (save) saved(phi_of(k), sim.state(), r);
    if (phase == Phase::kSearch) {
      last_unjammed = sim.state();
      last_unjammed_k = k;
    } else if (phase == Phase::kFine && coarse > 1) {
      if (balanced && !fine_until) fine_until = k + fine_span;
      if (fine_until && k >= *fine_until) phase = Phase::kAbove;
    }
  }
}

}  // namespace fj::protocol
