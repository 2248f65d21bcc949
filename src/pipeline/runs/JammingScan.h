#pragma once
// find_phic's scan of one compression (analysis/JammingPoint.h) with what the compression itself
// knows: a saved state that the rule of rest classed unjammed (cold, P below relax.P_floor;
// docs/rest.md) is below phi_c whatever its G, and costs no shear. Such a state can carry a
// tenuous network at P ~ 1e-8 whose G_static exceeds G_th and then changes by 5-100% in 5000 tau
// more (docs/rest.md, "N = 4000"); the first state the rule found balanced is the jamming point.
// A cold-rule compression records no class, and its scan is the plain one.

#include <cstddef>
#include <functional>

#include "analysis/JammingPoint.h"
#include "pipeline/artifacts/CompressArtifact.h"

namespace fj::pipeline {

// Whether saved state k of `in` is unjammed by the rule of rest that made it.
bool unjammed_by_rule(const CompressInput& in, std::size_t k);

struct JammingScan {
  analysis::JammingPointResult point;
  std::size_t unjammed_by_rule = 0;  // states counted below G_th by the rule, g not called
};

// The scan over in.phis() with g(k) the G of saved state k; g is not called for a state the
// rule classed unjammed (its G is taken as 0). The point's message says how many there were.
JammingScan scan_jamming_point(const CompressInput& in, const std::function<double(std::size_t)>& g,
                               const analysis::JammingScanOptions& options);

}  // namespace fj::pipeline
