#pragma once
// dag.mk: one make rule per artifact and one per product. An artifact's inputs are order-only
// prerequisites: its key already names them, so an artifact that exists is up to date whatever
// the file times say (touching an input reruns nothing). A product depends on its manifest and
// its script by time (plan rewrites a manifest only when its text changes) and on its inputs
// order-only. Every command goes through $(LAUNCH); stages get --threads $(STAGE_THREADS).
//
// Only plain paths (require_plain_path), keys, stage names and numbers in shortest round-trip
// form reach the file: nothing a params file says can become make or shell syntax.

#include <string>

#include "dag/Plan.h"

namespace fj::dag {

std::string make_rules(const Plan& plan);

}  // namespace fj::dag
