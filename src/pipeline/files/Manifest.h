#pragma once
// The manifest of a product (a figure or the report): which artifacts it is made from, in named
// groups, and the few parameter values it needs to select among them. `plan` writes one per
// product and rewrites it only when its text changes, so a product's rule in dag.mk depends on
// its manifest's time: going back to an old parameter set re-renders without rerunning a stage.
//
// The file is line-oriented text (every name from [A-Za-z0-9_.-], keys are 64 hex digits):
//
//   # fricjam manifest 1
//   product fig1
//   preset quick
//   param phi 0.87
//   input shear shear 3f9a...      <- group, stage, key
//
// Lines keep their order; render and report read groups by name.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fj::pipeline {

struct ManifestInput {
  std::string group, stage, key;
  bool operator==(const ManifestInput&) const = default;
};

struct Manifest {
  std::string product;
  std::string preset;
  std::vector<std::pair<std::string, double>> params;  // in order
  std::vector<ManifestInput> inputs;                   // in order, no duplicate (group, key)

  void add(const std::string& group, const std::string& stage, const std::string& key);
  void param(const std::string& name, double value);

  // The keys of one group, in order; every key once (the rendered event's inputs).
  std::vector<std::string> keys(const std::string& group) const;
  std::vector<std::string> all_keys() const;
  // A param by name (the first of that name); throws std::runtime_error naming the manifest when
  // absent. A list is the same name repeated: param_list gives every value in order.
  double param(const std::string& name) const;
  std::vector<double> param_list(const std::string& name) const;
  bool has_param(const std::string& name) const;

  std::string text() const;
  static Manifest parse(const std::string& text, const std::string& where);
  static Manifest read(const std::filesystem::path& file);
  // Writes atomically, and only when the text differs from the file's: returns true if written.
  bool write_if_changed(const std::filesystem::path& file) const;
};

// True when `name` is non-empty and only [A-Za-z0-9_.-].
bool is_plain_name(const std::string& name);

// The N that a group of the finite_size product names, "N<digits>.<kind>" (plan's finite-size
// chains: N4000.g0, N500.phic); nullopt for any other group name.
std::optional<std::int64_t> finite_size_of_group(const std::string& group);

}  // namespace fj::pipeline
