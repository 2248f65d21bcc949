#pragma once
// What each stage puts into its artifact's key (docs/store.md, "The key"): the stage name, its
// algorithm version, the resolved params it reads and the keys of its inputs. The stages build
// their StageRun from these, and `plan` computes every key of a preset from them without running
// anything, so the two cannot drift apart.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "params/Params.h"

namespace fj::pipeline {

struct RunKey {
  std::string stage;
  int version = 1;
  YAML::Node params;
  std::vector<std::string> inputs;

  std::string key() const;  // store::compute_key of the above
};

RunKey generate_key(const params::Params& p, std::int64_t seed);
// How a relaxation rule is named wherever it is shown (report tables, plan jobs, the protocol
// figure): "cold", "rest <force_tol>/<P_floor>" (docs/rest.md), or under relax.method = fire
// "fire <force_tol>/<P_floor>" (FIRE needs the rule of rest).
std::string rule_label(bool rest, double force_tol, double p_floor, bool fire = false);
// The compression's key: compress_param_keys (pipeline/cli/CompressSettings.h) and mu.
RunKey compress_key(const params::Params& p, double mu, const std::string& generate);
// The static linear response of every saved state of a compress artifact (SPEC §7).
RunKey linear_key(const params::Params& p, const std::string& compress);
// find_phic.method = dynamic: from shears at find_phic.gamma0 (the shear params in the key);
// static: from the linear artifact of the same compression (`linear`, required then).
// `compress_rule`: the relax.rule the compression was made under (its version depends on it).
RunKey find_phic_key(const params::Params& p, const std::string& compress,
                     const std::string& linear = {}, const std::string& compress_rule = "cold");
// A shear at a saved phi, or at phi_c + dphi of a find_phic artifact of the same compression.
RunKey shear_key_at_phi(const params::Params& p, const std::string& compress, double phi,
                        double gamma0);
RunKey shear_key_at_dphi(const params::Params& p, const std::string& compress,
                         const std::string& find_phic, double dphi, double gamma0);
// A shear of the saved state `index` of a compress artifact (shear --state <index>).
RunKey shear_key_of_saved_state(const params::Params& p, const std::string& compress,
                                std::size_t index, double gamma0);
// A shear of the one state of a single-state artifact (convert, generate) with friction mu.
RunKey shear_key_of_state(const params::Params& p, const std::string& state, double mu,
                          double gamma0);
// The static response of one saved state of a compress artifact (linear --state), and of the
// one state of a single-state artifact with friction mu and the law of model.*.
RunKey linear_key_of_saved_state(const params::Params& p, const std::string& compress,
                                 std::size_t index);
RunKey linear_key_of_state(const params::Params& p, const std::string& state, double mu);
// The preset key of the phi - phi_c of fit_g0_dz's states under fit.g_lin_method = static, which
// its key holds: Fig 5's dphi (declared with its range and default by src/products/Fig5.cpp).
inline const std::string kG0StaticDphiKey = "figures.fig5.dphi";
// The fits take shear keys, find_phic keys and, with fit.g_lin_method = static, the linear keys
// whose G_static is G_lin (fit_g0_dz then needs no shears: its states are phi_c + each of
// kG0StaticDphiKey). Each list is deduplicated and sorted (the order of the command line must
// not change the key). Algorithm version 2 (the numbers of version 1 came from older code).
RunKey fit_scaling_key(const params::Params& p, std::vector<std::string> shears,
                       std::vector<std::string> find_phic, std::vector<std::string> linear = {});
RunKey fit_g0_dz_key(const params::Params& p, std::vector<std::string> shears,
                     std::vector<std::string> find_phic, std::vector<std::string> linear = {});

// The params a stage read (params::Params::reads) that its key does not hold: empty for a stage
// whose key says everything its numbers depend on. Exempt, because they never change a result:
// integrator.skin (the neighbour list's reach: tests/dem), relax.max_steps (a cap: reaching it
// is an error, below it the run is the same), and a choice at the value keys were made under
// before the choice existed (relax.rule = cold, find_phic.method = dynamic, fit.g_lin_method =
// extrapolated): those keys leave the choice out and stay as they were.
std::vector<std::string> unkeyed_reads(const params::Params& p, const YAML::Node& key_params);

// The preset's choices of method (SPEC §7): phi_c and G_lin from the stiffness matrix.
bool static_phi_c(const params::Params& p);
bool static_g_lin(const params::Params& p);

}  // namespace fj::pipeline
