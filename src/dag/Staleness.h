#pragma once
// Why each stale target of a plan is stale (`make explain`, `plan --explain`): an artifact is
// stale when its file is not in the store, because an input is stale or because no run has asked
// this question yet (then: how it differs from the closest artifact of its stage that exists,
// from the event log); a product is stale when it was never rendered, when its manifest changes
// or changed after it was rendered, or when its script is newer. Reads; writes nothing.

#include <string>
#include <vector>

#include "dag/Plan.h"

namespace fj::dag {

struct StaleTarget {
  std::string target;  // the file make would build
  std::string label;
  std::vector<std::string> reasons;
};

std::vector<StaleTarget> explain(const Plan& plan);
std::string explain_text(const Plan& plan);

}  // namespace fj::dag
