#include "pipeline/artifacts/PhicArtifact.h"

#include <cmath>
#include <optional>

#include "pipeline/artifacts/RecordedParams.h"
#include "pipeline/cli/InputError.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::pipeline {

namespace {

const char* const kScalars = "fit/scalars";
const char* const kTrials = "trials";

int require_phic(const store::Artifact& a) { return require_layout_of_compress_child(a, kPhicLayout); }

// G_th: the key's param (NaN when an artifact made by hand records none); layout 1 stored it
// again among the scalars.
double g_threshold(const store::Artifact& a, int layout, const store::FitResult& s) {
  if (layout == 1) return s.at("G_th").value;
  return recorded_real(a, "find_phic.G_th").value_or(std::nan(""));
}

double count(std::size_t n) { return static_cast<double>(n); }
double flag(bool b) { return b ? 1.0 : 0.0; }

}  // namespace

void put_phic(store::Content& out, const PhicResult& r) {
  store::FitResult scalars;  // phi_c to a grid step; the others exact: error 0 (flags, counts: NaN)
  scalars.add("phi_c", r.phi_c, r.phi_c_error);
  scalars.add("Z0", r.z0, 0.0);
  scalars.add("Z0_raw", r.z0_raw, 0.0);
  scalars.add("pressure", r.pressure, 0.0);
  scalars.add("mu", r.mu, 0.0);
  scalars.add("gamma0", r.gamma0, 0.0);
  scalars.add("index", count(r.index), NAN);
  scalars.add("found", flag(r.found), NAN);
  scalars.add("at_grid_start", flag(r.at_grid_start), NAN);
  scalars.add("step_confirmed", flag(r.step_confirmed), NAN);
  scalars.add("grid_size", count(r.grid_size), NAN);
  scalars.add("shears", count(r.shears), NAN);
  if (r.by_static) scalars.add("static", 1.0, NAN);
  store::Units units = {{"phi_c", "1"}, {"Z0", "1"}, {"Z0_raw", "1"}, {"pressure", "k_n"},
                        {"mu", "1"}, {"gamma0", "1"}};
  for (const store::FitValue& v : scalars.values) units.emplace(v.name, "1");  // flags, counts
  store::put_fit(out, kScalars, scalars, units);
  out.set_attribute(kScalars, "message", r.message);

  store::Table trials({"index", "phi", "G", "G_loss", "phase", "z", "z_raw"});
  for (const PhicTrial& t : r.trials)
    trials.add_row({count(t.index), t.phi, t.g, t.g_loss,
                    static_cast<double>(static_cast<int>(t.phase)), t.z, t.z_raw});
  store::put_table(out, kTrials, trials,
                   {{"index", "1"}, {"phi", "1"}, {"G", "k_n"}, {"G_loss", "k_n"}, {"phase", "1"},
                    {"z", "1"}, {"z_raw", "1"}});
  out.set_attribute(kTrials, "phase_codes",
                    r.by_static ? std::vector<std::string>{"3 static: every saved state"}
                                : std::vector<std::string>{"0 coarse", "1 fine", "2 confirm"});
  set_layout(out, kPhicLayout);
}

PhicInput phic_input(const store::Artifact& a) {
  const int layout = require_phic(a);
  const store::FitResult s = store::get_fit(a.content, kScalars);
  PhicInput in{a.provenance.key,   a.provenance.input_keys[0], a.file,
               s.at("mu").value,   s.at("phi_c").value,        s.at("Z0").value,
               s.at("Z0_raw").value, s.at("phi_c").error};
  in.method = recorded_text(a, "find_phic.method").value_or("dynamic");
  in.method_gamma0 = recorded_real(a, "find_phic.gamma0").value_or(std::nan(""));
  in.g_th = g_threshold(a, layout, s);
  return in;
}

PhicResult phic_result(const store::Artifact& a) {
  const int layout = require_phic(a);
  const store::FitResult s = store::get_fit(a.content, kScalars);
  auto value = [&](const char* name) { return s.at(name).value; };
  auto size = [&](const char* name) { return static_cast<std::size_t>(value(name)); };
  PhicResult r;
  r.phi_c = value("phi_c");
  r.phi_c_error = s.at("phi_c").error;
  r.z0 = value("Z0");
  r.z0_raw = value("Z0_raw");
  r.pressure = value("pressure");
  r.mu = value("mu");
  r.gamma0 = value("gamma0");
  r.g_th = g_threshold(a, layout, s);
  r.index = size("index");
  r.grid_size = size("grid_size");
  r.shears = size("shears");
  r.found = value("found") == 1.0;
  r.at_grid_start = value("at_grid_start") == 1.0;
  r.step_confirmed = value("step_confirmed") == 1.0;
  r.by_static = false;
  for (const store::FitValue& v : s.values) r.by_static = r.by_static || v.name == "static";
  if (const auto* m = a.content.attribute(kScalars, "message"))
    if (const auto* text = std::get_if<std::string>(m)) r.message = *text;
  const store::Table t = store::get_table(a.content, kTrials);
  for (std::size_t k = 0; k < t.rows(); ++k)
    r.trials.push_back({static_cast<std::size_t>(t.column("index")[k]), t.column("phi")[k],
                        t.column("G")[k], t.column("G_loss")[k],
                        static_cast<PhicPhase>(static_cast<int>(t.column("phase")[k])),
                        t.column("z")[k], t.column("z_raw")[k]});
  return r;
}

}  // namespace fj::pipeline
