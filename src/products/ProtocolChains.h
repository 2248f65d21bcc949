#pragma once
// The protocol table's chains (the report's trelax.phic, the protocol figure): the relaxation
// times and rules beside the preset's, at the preset's N or at report.t_relax_N, over
// report.t_relax_mu and their samples. Both products read them here, so that they agree.

#include <optional>
#include <vector>

#include "products/JobPlanner.h"

namespace fj::products {

struct ProtocolChains {
  // report.t_relax_N when it is not generate.N: then the first chain is that N's own protocol
  // (a finite-size chain), the preset's row of the table.
  std::optional<std::int64_t> disks;
  std::vector<Chain> chains;  // the cold rule at each report.t_relax_min, then the rule of rest
                              // at each (rest_force_tol, rest_P_floor), then FIRE's
  std::vector<double> mus;    // report.t_relax_mu, or kSweepMu (G0Fit.h) when it is empty
  std::size_t samples = 0;    // every seed at the preset's N; at another N samples_at_other_n
};

// Throws params::ParamError naming the key for a mu outside kSweepMu, an N outside
// finite_size.N, or paired lists of unequal length.
ProtocolChains protocol_chains(JobPlanner& jobs);

}  // namespace fj::products
