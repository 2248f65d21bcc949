#pragma once
// The one state a stage acts on, from any artifact that holds states (docs/store.md, "Stage
// inputs"): a saved state of a compress artifact, chosen by --phi or --state, or the one state
// of a single-state artifact (`convert from-lammps`, `generate`: the state layout of
// store/StateIO.h at the root), which records no friction, so the stage asks for --mu.

#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>

#include "dem/SystemState.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "store/Artifact.h"

namespace fj::pipeline {

// What --state names within a compress artifact: a saved state's index ("3") or its packing
// fraction ("0.86", 0 < phi < 1, as --phi).
struct StateChoice {
  std::optional<std::size_t> index;
  std::optional<double> phi;
};
// InputError naming the option and the forms it takes when `text` is neither.
StateChoice parse_state_choice(const std::string& text);

// The row of the saved state at phi (within 1e-9); InputError naming the nearest otherwise.
std::size_t saved_state_at(const CompressInput& compress, double phi);
// `index` itself; InputError naming the number of saved states when it is past the last.
std::size_t saved_state_index(const CompressInput& compress, std::size_t index);

// A `convert` or `generate` artifact: one state at the root of the layout.
bool holds_one_state(const store::Artifact& a);
// Its state; InputError naming the kinds of artifact a stage takes when `a` is neither.
dem::SystemState single_state(const store::Artifact& a);

// --mu for a single-state input: finite and >= 0 (compress.mu's range); InputError otherwise.
double friction_option(double mu);

// The options by which a stage (shear, linear) names its one input: --in (required), --state and
// --mu, each with the stage's own help text; the values land here.
struct StateOptions {
  std::string input;
  std::string state_text;
  double mu = 0.0;
  CLI::Option* state = nullptr;
  CLI::Option* mu_option = nullptr;
  bool state_given() const { return state->count() > 0; }
  std::optional<double> mu_given() const;
};
struct StateOptionHelp {
  std::string in, state, mu;
};
void add_state_options(CLI::App& app, StateOptions& options, const StateOptionHelp& help);

// The friction of a single-state input: InputError when one of the stage's state selectors is
// given (`selectors`: their names, "--state" or "--phi, --phic and --state") or --mu is not.
double single_state_friction(const store::Artifact& in, bool selector_given,
                             const std::string& selectors, std::optional<double> mu);
// Otherwise the input must be a compress artifact and --mu absent (`own_law`: what the compress
// artifact's friction is instead); InputError naming the accepted kinds.
void require_compress(const store::Artifact& in, bool mu_given, const std::string& own_law);

}  // namespace fj::pipeline
