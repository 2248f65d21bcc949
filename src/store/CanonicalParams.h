#pragma once
// The artifact key: SHA-256 of a canonical text of (stage, algorithm version, the resolved
// parameters the stage reads, its input keys). See docs/store.md, "The key".
//
// Scalars are typed by their YAML spelling (YAML 1.2 core schema): a plain scalar that reads as
// an integer (42, -7, +007) is an integer, one that reads as a float (0.1, 1e-1, .5, 1.) is a
// double, true/false and null are themselves, anything else or anything quoted is a string. The
// value is read by params/Number.h, the project's one rule: the YAML numbers it cannot read
// (0x2a, 0o52, .inf, .nan) are refused. So 0.1 == 1e-1 == 1.0E-1, but 4000 (integer) != 4000.0 (double): the two
// are different YAML values, and a spurious new key is safer than a false cache hit. Doubles are
// written in shortest round-trip scientific form (1e-01, 4e+03), integers in decimal, strings as
// JSON strings, maps with sorted keys. The canonical text is itself valid YAML (JSON-like flow
// style) and a fixed point: canonicalising its parse gives it back.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace fj::store {

inline constexpr int kKeySchemeVersion = 1;

// Canonical one-line text of a parameter tree. Throws std::invalid_argument on what it cannot
// represent canonically (duplicate keys after normalisation, non-scalar map keys, integers
// beyond 64 bits, numbers params/Number.h cannot read, unknown explicit tags).
std::string canonical_params(const YAML::Node& params);

// Block YAML of the same values, keys sorted and strings double-quoted, for people to read
// (the `parameters` attribute and the audit). canonical_params(YAML::Load(it)) equals
// canonical_params(params).
std::string params_yaml(const YAML::Node& params);

// The full text that is hashed into a key; starts with the scheme line
// "fricjam-key-scheme 1". Input keys keep their order: a stage's inputs have roles.
std::string key_text(const std::string& stage, int algorithm_version, const YAML::Node& params,
                     const std::vector<std::string>& input_keys);

std::string compute_key(const std::string& stage, int algorithm_version, const YAML::Node& params,
                        const std::vector<std::string>& input_keys);

}  // namespace fj::store
