#include "pipeline/artifacts/CompressArtifact.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "params/Number.h"
#include "pipeline/cli/ContactLawParams.h"
#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/cli/InputError.h"
#include "pipeline/cli/StageKeys.h"
#include "store/StateIO.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const std::vector<std::string> kIndexColumns = {
    "phi",         "z",         "z_raw",           "pressure",   "rest_class", "force_ratio", "T",
    "static_pressure", "pressure_change", "relax_time", "windows"};
const store::Units kIndexUnits = {
    {"phi", "1"},         {"z", "1"},          {"z_raw", "1"},
    {"pressure", "k_n"},  {"rest_class", "1"}, {"force_ratio", "1"},
    {"T", "k_n d0^2"},    {"static_pressure", "k_n"}, {"pressure_change", "1"},
    {"relax_time", "tau"}, {"windows", "1"}};

void require_compress(const store::Artifact& a) {
  if (a.provenance.stage != "compress")
    throw InputError(a.file.string() + " is not a compress artifact but a " + a.provenance.stage +
                     " artifact");
  require_layout(a, kCompressLayout);
}

}  // namespace

std::string compress_state_prefix(std::size_t k) { return "states/" + std::to_string(k) + "/"; }

void put_compress_state(store::Content& content, std::size_t k, const dem::SystemState& state) {
  store::put_state(content, state, compress_state_prefix(k));
}

void put_compress_index(store::Content& content, const std::vector<CompressRow>& rows) {
  store::Table index(kIndexColumns);
  for (const CompressRow& r : rows)
    index.add_row({r.phi, r.z, r.z_raw, r.pressure, r.rest_class, r.force_ratio, r.temperature,
                   r.static_pressure, r.pressure_change, r.relax_time, r.windows});
  store::put_table(content, kCompressIndex, index, kIndexUnits);
  set_layout(content, kCompressLayout);  // the index comes last; a checkpoint has the same layout
}

std::vector<CompressRow> get_compress_index(const store::Content& content) {
  const store::Table t = store::get_table(content, kCompressIndex);
  const auto &phi = t.column("phi"), &z = t.column("z"), &z_raw = t.column("z_raw"),
             &pressure = t.column("pressure");
  // The rest test's columns are written since docs/rest.md; older artifacts read as NaN.
  const bool rest_test =
      std::find(t.names().begin(), t.names().end(), "rest_class") != t.names().end();
  std::vector<CompressRow> rows;
  for (std::size_t k = 0; k < t.rows(); ++k) rows.push_back({phi[k], z[k], z_raw[k], pressure[k]});
  if (rest_test) {
    const auto &cls = t.column("rest_class"), &ratio = t.column("force_ratio"),
               &temperature = t.column("T"), &static_p = t.column("static_pressure"),
               &change = t.column("pressure_change"), &time = t.column("relax_time"),
               &windows = t.column("windows");
    for (std::size_t k = 0; k < t.rows(); ++k) {
      CompressRow& row = rows[k];
      row.rest_class = cls[k];
      row.force_ratio = ratio[k];
      row.temperature = temperature[k];
      row.static_pressure = static_p[k];
      row.pressure_change = change[k];
      row.relax_time = time[k];
      row.windows = windows[k];
    }
  }
  return rows;
}

std::vector<double> CompressInput::phis() const {
  std::vector<double> v;
  for (const CompressRow& r : index) v.push_back(r.phi);
  return v;
}

std::string CompressInput::rule_label() const {
  if (relax_rule != "rest") return relax_rule;
  return pipeline::rule_label(true, force_tol, p_floor, relax_method == "fire");
}

std::size_t CompressInput::nearest(double phi) const {
  std::size_t best = 0;
  for (std::size_t k = 1; k < index.size(); ++k)
    if (std::fabs(index[k].phi - phi) < std::fabs(index[best].phi - phi)) best = k;
  return best;
}

CompressInput compress_input(const store::Artifact& a) {
  require_compress(a);
  CompressInput in;
  in.key = a.provenance.key;
  in.file = a.file;
  if (!a.provenance.input_keys.empty()) in.generate = a.provenance.input_keys[0];
  in.mu = required_real(a, "compress.mu");
  in.t_relax_min = recorded_real(a, "relax.t_relax_min").value_or(std::nan(""));
  in.delta_phi = recorded_real(a, "compress.delta_phi").value_or(std::nan(""));
  in.relax_rule = recorded_text(a, "relax.rule").value_or("cold");
  in.relax_method = recorded_text(a, "relax.method").value_or("dynamics");
  in.force_tol = recorded_real(a, "relax.force_tol").value_or(std::nan(""));
  in.p_floor = recorded_real(a, "relax.P_floor").value_or(std::nan(""));
  in.index = get_compress_index(a.content);
  return in;
}

dem::SystemState compress_state(const store::Artifact& a, std::size_t k) {
  require_compress(a);
  return store::get_state(a.content, compress_state_prefix(k));
}

dem::ContactLaw contact_law_of(const store::Artifact& a) {
  bool recorded = a.provenance.stage == "compress" && recorded_real(a, "compress.mu") &&
                  recorded_text(a, kTangentialRuleKey);
  for (const auto& [key, field] : kContactLawReals) recorded = recorded && recorded_real(a, key);
  if (!recorded)
    throw InputError(a.file.string() + " is not a compress artifact with model.* and compress.mu "
                     "in its parameters");
  return contact_law_from([&](const std::string& k) { return required_real(a, k); },
                          [&](const std::string& k) { return required_text(a, k); },
                          required_real(a, "compress.mu"));
}

dem::ContactLaw law_of_compress_input(const store::Artifact& a, const params::Params& p) {
  // The params' model.* are compared, not used: the numbers come from the input's own law, which
  // its key holds. So they are taken as a key takes them (resolved(), not a read: a stage
  // reading a compress input keys the input, not model.*; StageKeys.h, unkeyed_reads).
  const dem::ContactLaw own = contact_law_of(a);
  const auto asked = [&](const std::string& key) {
    return p.resolved({key})[key.substr(0, key.find('.'))][key.substr(key.find('.') + 1)]
        .as<std::string>();
  };
  const auto refuse = [&](const std::string& key, const std::string& given,
                          const std::string& recorded) {
    throw InputError(key + " = " + given + ", but the compress input " + a.file.string() +
                     " was made with " + key + " = " + recorded + ": a compression's states are "
                     "sheared and solved with the law they were made with; drop the --set or "
                     "compress again");
  };
  const auto text = [](double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%.17g", v);
    return std::string(s);
  };
  for (const auto& [key, field] : kContactLawReals) {
    const double given = params::parse_real(asked(key)).value();
    if (given != own.*field) refuse(key, text(given), text(own.*field));
  }
  if (asked(kTangentialRuleKey) != tangential_rule_text(own.rule))
    refuse(kTangentialRuleKey, asked(kTangentialRuleKey), tangential_rule_text(own.rule));
  return own;
}

}  // namespace fj::pipeline
