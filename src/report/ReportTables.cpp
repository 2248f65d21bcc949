#include "report/ReportTables.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <vector>

namespace fj::report {

namespace {

// ---- fields ----

std::string number_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

double number_of(const std::string& s) {
  if (s.empty()) throw std::invalid_argument("an empty number");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size())
    throw std::invalid_argument("'" + s + "' is not a number");
  return v;
}

void check_text(const std::string& s, const char* column, char also = '\t') {
  for (char c : s)
    if (c == '\t' || c == '\n' || c == '\r' || c == also)
      throw std::logic_error(std::string("report table column ") + column + ": text '" + s +
                             "' holds a separator");
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(sep, start);
    out.push_back(s.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

std::string join_numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + number_text(x);
  return s;
}

std::vector<double> numbers_of(const std::string& s) {
  std::vector<double> v;
  if (s.empty()) return v;
  for (const std::string& x : split(s, ',')) v.push_back(number_of(x));
  return v;
}

// ---- columns: a name, how a row's field is written and read back ----

template <class T>
struct Column {
  std::string name;
  std::function<std::string(const T&)> put;
  std::function<void(T&, const std::string&)> get;
};

template <class T>
Column<T> real(const char* name, double T::*m) {
  return {name, [m](const T& r) { return number_text(r.*m); },
          [m](T& r, const std::string& s) { r.*m = number_of(s); }};
}
template <class T>
Column<T> maybe_real(const char* name, std::optional<double> T::*m) {
  return {name, [m](const T& r) { return (r.*m) ? number_text(*(r.*m)) : std::string("none"); },
          [m](T& r, const std::string& s) {
            if (s == "none") r.*m = std::nullopt;
            else r.*m = number_of(s);
          }};
}
template <class T>
Column<T> text(const char* name, std::string T::*m) {
  return {name,
          [m, name](const T& r) {
            check_text(r.*m, name);
            return r.*m;
          },
          [m](T& r, const std::string& s) { r.*m = s; }};
}
template <class T>
Column<T> flag(const char* name, bool T::*m) {
  return {name, [m](const T& r) { return std::string(r.*m ? "1" : "0"); },
          [m](T& r, const std::string& s) {
            if (s != "0" && s != "1") throw std::invalid_argument("'" + s + "' is not 0 or 1");
            r.*m = s == "1";
          }};
}
template <class T, class I>
Column<T> whole(const char* name, I T::*m) {
  return {name, [m](const T& r) { return std::to_string(r.*m); },
          [m](T& r, const std::string& s) {
            const double v = number_of(s);
            if (v != static_cast<double>(static_cast<I>(v)) || s.find_first_of(".eE") != std::string::npos)
              throw std::invalid_argument("'" + s + "' is not a whole number");
            r.*m = static_cast<I>(v);
          }};
}
template <class T>
Column<T> reals(const char* name, std::vector<double> T::*m) {
  return {name, [m](const T& r) { return join_numbers(r.*m); },
          [m](T& r, const std::string& s) { r.*m = numbers_of(s); }};
}

// ---- tables ----

template <class T>
std::string table_text(const std::vector<Column<T>>& columns, const std::vector<T>& rows) {
  std::string s;
  for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "\t" : "") + columns[c].name;
  s += "\n";
  for (const T& r : rows) {
    for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "\t" : "") + columns[c].put(r);
    s += "\n";
  }
  return s;
}

template <class T>
std::vector<T> table_rows(const ReportTables& tables, const std::string& name,
                          const std::vector<Column<T>>& columns) {
  const auto it = tables.find(name);
  const std::string where = "report table " + name + ".tsv";
  if (it == tables.end()) throw TableError(where + " is missing");
  std::istringstream in(it->second);
  std::string line;
  if (!std::getline(in, line)) throw TableError(where + " is empty (no header line)");
  const std::vector<std::string> header = split(line, '\t');
  std::string expected;
  for (std::size_t c = 0; c < columns.size(); ++c) expected += (c ? "\t" : "") + columns[c].name;
  if (line != expected)
    throw TableError(where + ", line 1: columns '" + line + "', today's are '" + expected +
                     "' (a table of another layout: render the gallery again from the store)");
  std::vector<T> rows;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> fields = split(line, '\t');
    if (fields.size() != columns.size())
      throw TableError(where + ", line " + std::to_string(n) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(columns.size()));
    T row{};
    for (std::size_t c = 0; c < columns.size(); ++c) {
      try {
        columns[c].get(row, fields[c]);
      } catch (const std::invalid_argument& e) {
        throw TableError(where + ", line " + std::to_string(n) + ", column " + columns[c].name +
                         ": " + e.what());
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

template <class T>
T single_row(const ReportTables& tables, const std::string& name, const std::vector<Column<T>>& columns) {
  std::vector<T> rows = table_rows(tables, name, columns);
  if (rows.size() != 1)
    throw TableError("report table " + name + ".tsv holds " + std::to_string(rows.size()) +
                     " rows, not 1");
  return rows.front();
}

template <class T>
std::optional<T> optional_row(const ReportTables& tables, const std::string& name,
                              const std::vector<Column<T>>& columns) {
  std::vector<T> rows = table_rows(tables, name, columns);
  if (rows.size() > 1)
    throw TableError("report table " + name + ".tsv holds " + std::to_string(rows.size()) +
                     " rows, not 0 or 1");
  if (rows.empty()) return std::nullopt;
  return rows.front();
}

// ---- the columns of each row kind ----

const std::vector<Column<Header>>& header_columns() {
  static const std::vector<Column<Header>> c{
      text("preset", &Header::preset), text("dates", &Header::dates),
      text("n_particles", &Header::n_particles), text("commits", &Header::commits),
      whole("artifacts", &Header::artifacts)};
  return c;
}

const std::vector<Column<ReportData>>& params_columns() {
  static const std::vector<Column<ReportData>> c{
      maybe_real("linear_regime_phi", &ReportData::linear_regime_phi), maybe_real("jump_mu", &ReportData::jump_mu),
      maybe_real("omega_mu", &ReportData::omega_mu), maybe_real("omega_gamma0", &ReportData::omega_gamma0)};
  return c;
}

const std::vector<Column<Methods>>& methods_columns() {
  static const std::vector<Column<Methods>> c{
      real("N", &Methods::n), real("omega", &Methods::omega), text("phi_c", &Methods::phi_c),
      real("phi_c_gamma0", &Methods::phi_c_gamma0), text("g_lin", &Methods::g_lin),
      real("delta_phi", &Methods::delta_phi), real("t_relax_min", &Methods::t_relax_min)};
  return c;
}

const std::vector<Column<Shear>>& shear_columns() {
  static const std::vector<Column<Shear>> c{
      text("key", &Shear::key),         text("sample", &Shear::sample),
      real("mu", &Shear::mu),           real("phi", &Shear::phi),
      real("gamma0", &Shear::gamma0),   real("omega", &Shear::omega),
      real("G", &Shear::g),             real("G_loss", &Shear::g_loss),
      reals("G_per_cycle", &Shear::cycle_g), reals("loop_strain", &Shear::loop_strain),
      reals("loop_stress", &Shear::loop_stress)};
  return c;
}

const std::vector<Column<StaticState>>& static_columns() {
  static const std::vector<Column<StaticState>> c{
      text("key", &StaticState::key),     text("sample", &StaticState::sample),
      real("mu", &StaticState::mu),       real("phi", &StaticState::phi),
      real("G_static", &StaticState::g),  real("G_stuck", &StaticState::g_stuck),
      real("sliding", &StaticState::sliding), whole("status", &StaticState::status),
      flag("unjammed_by_rule", &StaticState::unjammed_by_rule)};
  return c;
}

const std::vector<Column<Phic>>& phic_columns() {
  static const std::vector<Column<Phic>> c{
      text("key", &Phic::key),          text("sample", &Phic::sample),
      real("mu", &Phic::mu),            real("phi_c", &Phic::phi_c),
      real("Z0", &Phic::z0),            real("t_relax_min", &Phic::t_relax_min),
      real("phi_c_error", &Phic::phi_c_error), real("G_th", &Phic::g_th),
      text("rule", &Phic::rule),        real("N", &Phic::disks),
      real("relax_per_step", &Phic::relax_per_step)};
  return c;
}

const std::vector<Column<Scaling>>& scaling_columns() {
  static const std::vector<Column<Scaling>> c{
      text("key", &Scaling::key),       real("b1", &Scaling::b1),
      real("b1_error", &Scaling::b1_error), real("b2", &Scaling::b2),
      real("b2_error", &Scaling::b2_error), real("A0", &Scaling::a0),
      real("A0_error", &Scaling::a0_error), real("c", &Scaling::c),
      real("c_error", &Scaling::c_error), flag("converged", &Scaling::converged),
      real("used", &Scaling::used),     real("points", &Scaling::points),
      real("reduced_chi2", &Scaling::reduced_chi2)};
  return c;
}

// One point of the fit, as the parallel lists of Scaling hold it.
struct ScalingPoint {
  double mu = 0, reason = 0, g_frictionless = 0, phi = 0, dphi = 0, gamma0 = 0, f = 0;
  std::string sample;
};
const std::vector<Column<ScalingPoint>>& scaling_point_columns() {
  static const std::vector<Column<ScalingPoint>> c{
      text("sample", &ScalingPoint::sample), real("mu", &ScalingPoint::mu),
      real("phi", &ScalingPoint::phi), real("dphi", &ScalingPoint::dphi),
      real("gamma0", &ScalingPoint::gamma0), real("G_over_G_lin", &ScalingPoint::f),
      real("reason", &ScalingPoint::reason), real("G_frictionless", &ScalingPoint::g_frictionless)};
  return c;
}

struct G0Key {
  std::string key;
};
const std::vector<Column<G0Key>>& g0_key_columns() {
  static const std::vector<Column<G0Key>> c{text("key", &G0Key::key)};
  return c;
}

const std::vector<Column<G0Row>>& g0_row_columns() {
  static const std::vector<Column<G0Row>> c{
      real("mu", &G0Row::mu),       real("states", &G0Row::states),
      real("samples", &G0Row::samples), real("phi_c", &G0Row::phi_c),
      real("Z0", &G0Row::z0),       real("Z0_error", &G0Row::z0_error),
      real("G0", &G0Row::g0),       real("G0_error", &G0Row::g0_error),
      real("a", &G0Row::a),         real("a_error", &G0Row::a_error),
      real("dof", &G0Row::dof),     flag("converged", &G0Row::converged)};
  return c;
}

const std::vector<Column<G0Line>>& g0_line_columns() {
  static const std::vector<Column<G0Line>> c{
      real("slope", &G0Line::slope), real("slope_error", &G0Line::slope_error),
      real("intercept", &G0Line::intercept), real("intercept_error", &G0Line::intercept_error),
      real("dof", &G0Line::dof), real("n", &G0Line::n)};
  return c;
}

const std::vector<Column<G0State>>& g0_state_columns() {
  static const std::vector<Column<G0State>> c{
      text("sample", &G0State::sample), real("mu", &G0State::mu), real("phi", &G0State::phi)};
  return c;
}

const std::vector<Column<analysis::SizeSample>>& size_sample_columns() {
  using S = analysis::SizeSample;
  static const std::vector<Column<S>> c{whole("N", &S::n), real("mu", &S::mu),
                                        real("phi_c", &S::phi_c)};
  return c;
}

const std::vector<Column<analysis::SizeFit>>& size_fit_columns() {
  using F = analysis::SizeFit;
  static const std::vector<Column<F>> c{
      whole("N", &F::n),         real("mu", &F::mu),       real("Z0", &F::z0),
      real("Z0_error", &F::z0_error), real("G0", &F::g0),  real("G0_error", &F::g0_error),
      real("a", &F::a),          real("a_error", &F::a_error), flag("converged", &F::converged),
      real("samples", &F::fit_samples), real("dof", &F::fit_dof)};
  return c;
}

template <class T>
std::vector<T> one_or_none(const std::optional<T>& v) {
  return v ? std::vector<T>{*v} : std::vector<T>{};
}

}  // namespace

ReportTables to_tables(const ReportInput& in) {
  const ReportData& d = in.data;
  ReportTables t;
  t["header"] = table_text(header_columns(), {in.header});
  t["params"] = table_text(params_columns(), {d});
  t["methods"] = table_text(methods_columns(), {d.methods});
  t["shears"] = table_text(shear_columns(), d.shears);
  t["linear_regime_shears"] = table_text(shear_columns(), d.linear_regime);
  t["loop_shears"] = table_text(shear_columns(), d.loops);
  t["jump_shears"] = table_text(shear_columns(), d.jump);
  t["omega_shears"] = table_text(shear_columns(), d.omega);
  t["statics"] = table_text(static_columns(), d.statics);
  t["jump_phic"] = table_text(phic_columns(), d.jump_phic);
  t["omega_phic"] = table_text(phic_columns(), d.omega_phic);
  t["mu_phic"] = table_text(phic_columns(), d.mu_phic);
  t["protocol_phic"] = table_text(phic_columns(), d.protocol_phic);
  t["scaling"] = table_text(scaling_columns(), one_or_none(d.scaling));
  std::vector<ScalingPoint> points;
  if (d.scaling) {
    const Scaling& s = *d.scaling;
    for (std::size_t i = 0; i < s.point_mu.size(); ++i)
      points.push_back({s.point_mu[i], s.point_reason.at(i), s.point_g_frictionless.at(i),
                        s.point_phi.at(i), s.point_dphi.at(i), s.point_gamma0.at(i), s.point_f.at(i),
                        s.point_sample.at(i)});
  }
  t["scaling_points"] = table_text(scaling_point_columns(), points);
  std::optional<G0Key> g0_key;
  if (d.g0) g0_key = G0Key{d.g0->key};
  t["g0"] = table_text(g0_key_columns(), one_or_none(g0_key));
  t["g0_per_mu"] = table_text(g0_row_columns(), d.g0 ? d.g0->per_mu : std::vector<G0Row>{});
  t["g0_line"] = table_text(g0_line_columns(), d.g0 ? std::vector<G0Line>{d.g0->line} : std::vector<G0Line>{});
  t["g0_used"] = table_text(g0_state_columns(), d.g0 ? d.g0->used : std::vector<G0State>{});
  t["finite_size_phic"] = table_text(size_sample_columns(), d.finite_size.samples);
  t["finite_size_fits"] = table_text(size_fit_columns(), d.finite_size.fits);
  return t;
}

const std::vector<std::string>& table_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, text] : to_tables({})) n.push_back(name);
    return n;
  }();
  return names;
}

ReportInput from_tables(const ReportTables& t) {
  ReportInput in;
  in.header = single_row(t, "header", header_columns());
  ReportData& d = in.data;
  const ReportData params = single_row(t, "params", params_columns());
  d.linear_regime_phi = params.linear_regime_phi;
  d.jump_mu = params.jump_mu;
  d.omega_mu = params.omega_mu;
  d.omega_gamma0 = params.omega_gamma0;
  d.methods = single_row(t, "methods", methods_columns());
  d.shears = table_rows(t, "shears", shear_columns());
  d.linear_regime = table_rows(t, "linear_regime_shears", shear_columns());
  d.loops = table_rows(t, "loop_shears", shear_columns());
  d.jump = table_rows(t, "jump_shears", shear_columns());
  d.omega = table_rows(t, "omega_shears", shear_columns());
  d.statics = table_rows(t, "statics", static_columns());
  d.jump_phic = table_rows(t, "jump_phic", phic_columns());
  d.omega_phic = table_rows(t, "omega_phic", phic_columns());
  d.mu_phic = table_rows(t, "mu_phic", phic_columns());
  d.protocol_phic = table_rows(t, "protocol_phic", phic_columns());
  d.scaling = optional_row(t, "scaling", scaling_columns());
  const std::vector<ScalingPoint> points = table_rows(t, "scaling_points", scaling_point_columns());
  if (!d.scaling && !points.empty())
    throw TableError("report table scaling_points.tsv holds points of no fit (scaling.tsv is empty)");
  if (d.scaling)
    for (const ScalingPoint& p : points) {
      d.scaling->point_mu.push_back(p.mu);
      d.scaling->point_reason.push_back(p.reason);
      d.scaling->point_g_frictionless.push_back(p.g_frictionless);
      d.scaling->point_phi.push_back(p.phi);
      d.scaling->point_dphi.push_back(p.dphi);
      d.scaling->point_gamma0.push_back(p.gamma0);
      d.scaling->point_f.push_back(p.f);
      d.scaling->point_sample.push_back(p.sample);
    }
  const std::optional<G0Key> g0_key = optional_row(t, "g0", g0_key_columns());
  std::vector<G0Row> per_mu = table_rows(t, "g0_per_mu", g0_row_columns());
  std::optional<G0Line> line = optional_row(t, "g0_line", g0_line_columns());
  std::vector<G0State> used = table_rows(t, "g0_used", g0_state_columns());
  if (g0_key) {
    if (!line) throw TableError("report table g0_line.tsv: no row for the fit of g0.tsv");
    d.g0 = G0Dz{g0_key->key, std::move(per_mu), *line, std::move(used)};
  } else if (!per_mu.empty() || line || !used.empty()) {
    throw TableError("report tables g0_per_mu, g0_line, g0_used hold rows of no fit (g0.tsv is empty)");
  }
  d.finite_size.samples = table_rows(t, "finite_size_phic", size_sample_columns());
  d.finite_size.fits = table_rows(t, "finite_size_fits", size_fit_columns());
  return in;
}

}  // namespace fj::report
