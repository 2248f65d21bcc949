#pragma once
// The SHA-256 of an artifact's provenance (docs/store.md, "The audit"): every field of
// `Provenance` (git commit, host, compiler, executable hash, times, ...), each named and length
// prefixed. The `finished` event records it, so a byte changed in the provenance of an artifact
// is caught by the audit. It is kept apart from the content hash on purpose: the content hash
// covers the physics data only and stays the same across machines and builds.

#include <string>

#include "store/Artifact.h"

namespace fj::store {

std::string provenance_hash(const Provenance& provenance);

}  // namespace fj::store
