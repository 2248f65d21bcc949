#pragma once
// The params an artifact records (the resolved params of its key, provenance.parameters), read
// back by their dotted key: the one place that re-reads them, for what is in a key but not in
// the data (a compression's compress.mu and model.*, a shear's shear.omega, relax.t_relax_min, a
// generate's generate.N). Numbers are read by params::parse_real.

#include <optional>
#include <string>
#include <vector>

#include "store/Artifact.h"

namespace fj::pipeline {

// The recorded value of `key` ("compress.mu"); nullopt when the artifact does not record it.
// InputError naming the file and the key when it is recorded but not a number (or not a
// scalar).
std::optional<double> recorded_real(const store::Artifact& a, const std::string& key);
std::optional<std::string> recorded_text(const store::Artifact& a, const std::string& key);

// The same, InputError naming the file and the key when it is not recorded.
double required_real(const store::Artifact& a, const std::string& key);
std::string required_text(const store::Artifact& a, const std::string& key);

// The recorded params without the dotted `keys`, as canonical text (store/CanonicalParams.h):
// what two artifacts must share to be compared (the shears of one fit: all but the state and
// gamma0).
std::string recorded_params_except(const store::Artifact& a, const std::vector<std::string>& keys);

}  // namespace fj::pipeline
