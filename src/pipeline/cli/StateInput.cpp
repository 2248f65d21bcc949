#include "pipeline/cli/StateInput.h"

#include <cmath>
#include <cstdio>

#include "params/Number.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/cli/NumberOption.h"
#include "pipeline/cli/StageCli.h"
#include "store/StateIO.h"

namespace fj::pipeline {

StateChoice parse_state_choice(const std::string& text) {
  StateChoice c;
  if (const std::optional<std::int64_t> k = params::parse_integer(text); k && *k >= 0) {
    c.index = static_cast<std::size_t>(*k);
    return c;
  }
  if (const std::optional<double> phi = params::parse_real(text);
      phi && std::isfinite(*phi) && *phi > 0.0 && *phi < 1.0) {
    c.phi = *phi;
    return c;
  }
  throw InputError("--state " + text +
                   ": give the index of a saved state (0, 1, ...) or its packing fraction phi, "
                   "0 < phi < 1");
}

std::size_t saved_state_at(const CompressInput& compress, double phi) {
  const std::size_t best = compress.index.empty() ? 0 : compress.nearest(phi);
  if (compress.index.empty() || std::fabs(compress.index[best].phi - phi) > 1e-9) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "the compress artifact has no state at phi = %.6g (nearest %.6g)",
                  phi, compress.index.empty() ? 0.0 : compress.index[best].phi);
    throw InputError(msg);
  }
  return best;
}

std::size_t saved_state_index(const CompressInput& compress, std::size_t index) {
  if (index >= compress.index.size())
    throw InputError("--state " + std::to_string(index) + ": " + compress.file.string() +
                     " holds " + std::to_string(compress.index.size()) +
                     " saved states, numbered from 0");
  return index;
}

bool holds_one_state(const store::Artifact& a) {
  return a.provenance.stage == "convert" || a.provenance.stage == "generate";
}

dem::SystemState single_state(const store::Artifact& a) {
  if (!holds_one_state(a))
    throw InputError(a.file.string() + " is a " + a.provenance.stage +
                     " artifact: give a compress artifact or a single-state artifact (convert, "
                     "generate)");
  require_layout(a, a.provenance.stage == "convert" ? kConvertLayout : kGenerateLayout);
  return store::get_state(a.content);
}

double friction_option(double mu) {
  if (!std::isfinite(mu) || mu < 0.0) {
    char msg[120];
    std::snprintf(msg, sizeof msg, "--mu %.17g is out of range: a friction coefficient >= 0", mu);
    throw InputError(msg);
  }
  return mu;
}

std::optional<double> StateOptions::mu_given() const {
  return mu_option->count() ? std::optional<double>(mu) : std::nullopt;
}

void add_state_options(CLI::App& app, StateOptions& options, const StateOptionHelp& help) {
  app.add_option("--in", options.input, help.in)->required();
  options.state = app.add_option("--state", options.state_text, help.state);
  options.mu_option = app.add_option("--mu", options.mu, help.mu)
                          ->check(real_in(range_of("compress.mu")));
}

double single_state_friction(const store::Artifact& in, bool selector_given,
                             const std::string& selectors, std::optional<double> mu) {
  const std::string what = in.file.string() + " is a " + in.provenance.stage + " artifact, which ";
  if (selector_given)
    throw InputError(what + "holds one state: " + selectors +
                     " name a saved state of a compress artifact");
  if (!mu) throw InputError(what + "records no friction: give --mu");
  return friction_option(*mu);
}

void require_compress(const store::Artifact& in, bool mu_given, const std::string& own_law) {
  if (in.provenance.stage != "compress")
    throw InputError("--in must be a compress artifact, not " + in.provenance.stage + " (" +
                     in.file.string() + "), or a single-state artifact (convert, generate) with --mu");
  if (mu_given)
    throw InputError("--mu is for a single-state artifact: a compress artifact's friction is " +
                     own_law);
}

}  // namespace fj::pipeline
