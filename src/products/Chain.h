#pragma once
// A chain's protocol beside the preset's own (generate -> compress -> linear/find_phic), and a
// shear's protocol beside the preset's shear.*: what a product's plan may ask for other than the
// preset (the protocol table's relaxation times and rules, the finite-size table's N, Figs S1
// and S2's omega, Fig 3's cycles). Each override goes into the job's --set list, and so into
// its key and its cost.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fj::products {

// A rule of the relaxation other than the preset's (docs/rest.md): the cold rule, or the rule of
// rest at another (force_tol, P_floor), by the dynamics or by FIRE (relax.method = fire).
struct Rule {
  bool rest = false;
  double force_tol = 0.0, p_floor = 0.0;
  bool fire = false;
  // Beside a preset of relax.method = fire the other rules say relax.method = dynamics, so that
  // each chain relaxes by the method its label names.
  bool dynamics = false;
  // Whether the chain's generate relaxes otherwise than the preset's: FIRE's generate reads the
  // rule, and its key holds the method (pipeline::generate_key).
  bool own_generate() const { return fire || dynamics; }
};

// Another relaxation time or rule (the report's protocol table) or another N (the finite-size
// table); all empty: the preset's own chain.
struct Chain {
  std::optional<double> t_relax;
  std::optional<std::int64_t> disks;
  std::optional<Rule> rule;

  std::vector<std::string> sets() const;  // the --set overrides, in a fixed order
  std::string label() const;              // " N=1000 rest(...) t_relax_min=50", for people
  bool preset() const { return !t_relax && !disks && !rule; }
  // The chain as its generate sees it: its N, and its rule when that changes the generate.
  Chain generation() const { return {{}, disks, rule && rule->own_generate() ? rule : std::nullopt}; }
};

// Another omega (Figs S1, S2) or more cycles (Fig 3's small amplitudes, whose first cycles near
// phi_c are the start-up).
struct ShearProtocol {
  std::optional<double> omega;
  std::optional<std::int64_t> cycles;

  std::vector<std::string> sets() const;
  std::string label() const;  // " omega=0.01 cycles=12"
};

}  // namespace fj::products
