#include "report/Attribution.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "report/FiniteSizeSection.h"
#include "report/MarkdownTable.h"
#include "report/Thresholds.h"
#include "report/Verdict.h"

namespace fj::report {

namespace {

// What a claim rests on, with every_mu resolved to the mu of the protocol table.
RestsOn basis_of(const ClaimRow& c, const std::vector<ProtocolRow>& protocol) {
  RestsOn b = c.rests_on;
  if (b.every_mu) {
    std::set<double> all;
    for (const auto& p : protocol) all.insert(p.mu);
    b.mus.assign(all.begin(), all.end());
  }
  return b;
}

void append(std::string& list, const std::string& item) {
  if (!list.empty()) list += "; ";
  list += item;
}

bool same(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b)); }

Evidence size_evidence(const RestsOn& b, const std::vector<analysis::SizePoint>& sizes) {
  if (sizes.empty()) return {"not run in this preset (finite_size.N is empty)", false};
  Evidence e;
  std::size_t judged = 0, unjudged = 0;  // changes with an error, and without one
  std::set<double> table_mus;
  for (const auto& p : sizes) table_mus.insert(p.mu);
  std::vector<double> mus = b.mus;
  if (std::find(b.sizes.begin(), b.sizes.end(), "a") != b.sizes.end() ||
      std::find(b.sizes.begin(), b.sizes.end(), "G0") != b.sizes.end())
    mus.assign(table_mus.begin(), table_mus.end());
  for (const auto& q : b.sizes)
    for (double mu : mus) {
      const auto c = size_change(sizes, mu, q);
      if (!c) continue;
      append(e.text, q + "(mu = " + fmt(mu) + ") " +
                         (std::isfinite(c->sigmas) ? fmt(c->sigmas) + "σ" : std::string("no error")));
      ++(std::isfinite(c->sigmas) ? judged : unjudged);
      e.points = e.points || c->moves;
    }
  if (e.text.empty())
    return {b.sizes.empty() ? "not in the table (G at a fixed phi: no shears at other N)"
                            : "not in the table (no finite-size row at this mu)",
            false};
  // One verdict that says what was judged: a change without an error is neither within errors
  // nor beyond them.
  if (e.points) e.text += ": still moves with N";
  else if (judged == 0) e.text += ": not judged (one sample per N: no error)";
  else if (unjudged > 0) e.text += ": within errors where judged (" + std::to_string(unjudged) + " without an error)";
  else e.text += ": within errors";
  return e;
}

Evidence protocol_evidence(const RestsOn& b, const std::vector<ProtocolRow>& protocol) {
  if (b.mus.empty()) return {"not tested (the protocol table compares phi_c and Z0, not G at a fixed phi)", false};
  Evidence e;
  for (const ProtocolShift& p : protocol_shifts(protocol)) {
    if (std::none_of(b.mus.begin(), b.mus.end(), [&](double mu) { return same(p.mu, mu); })) continue;
    append(e.text, std::string("phi_c(mu = ") + fmt(p.mu) + ") moves " + fmt(p.shift) + " over t_relax_min " +
                       fmt(p.t_short) + "-" + fmt(p.t_long) +
                       (!std::isfinite(p.k) ? " (one sample: no error)"
                                            : " (" + fmt(std::fabs(p.shift) / p.error) + "σ, 2σ at dof " +
                                                  fmt(p.dof) + ": " + fmt(p.k) + "σ)" +
                                                  (p.resolved ? ": depends" : ": not resolved")));
    e.points = e.points || p.resolved;
  }
  if (e.text.empty()) return {"not run at this mu (one t_relax_min)", false};
  return e;
}

// The states a claim uses: those at its mu (relative to phi_c), or at Fig 1's phi.
Evidence method_evidence(const ClaimRow& c, const RestsOn& b, const ReportData& d,
                         const std::vector<StaticComparison>& statics) {
  if (c.method.empty()) return {"as the paper", false};
  // The row's own saved states when it lists them; else those at its mu or at Fig 1's phi.
  auto used = [&](const StaticComparison& s) {
    if (!c.states.empty())
      return std::any_of(c.states.begin(), c.states.end(), [&](const UsedState& u) {
        return u.sample == s.sample && std::fabs(u.phi - s.phi) <= 1e-9;
      });
    if (b.mus.empty()) return d.linear_regime_phi && same(s.phi, *d.linear_regime_phi);
    return std::any_of(b.mus.begin(), b.mus.end(), [&](double mu) { return same(s.mu, mu); });
  };
  std::vector<double> rel;
  for (const auto& s : statics)
    if (s.status == 0 && !s.unjammed_by_rule && std::isfinite(s.relative) && used(s))
      rel.push_back(std::fabs(s.relative));
  if (rel.empty()) return {"differs (" + c.method + "); no static-vs-dynamic state to compare", false};
  std::sort(rel.begin(), rel.end());
  const double median = rel.size() % 2 ? rel[rel.size() / 2] : 0.5 * (rel[rel.size() / 2 - 1] + rel[rel.size() / 2]);
  const bool points = median > threshold("ratio_band");
  return {"median |G/G_static - 1| = " + fmt(median) + " over " + std::to_string(rel.size()) +
              " rigid states " + (!c.states.empty() ? std::string("the claim uses")
                                        : b.mus.empty() ? "at phi = " + fmt(d.linear_regime_phi.value_or(NAN))
                                                        : std::string("at its mu")) +
              (points ? ": differ" : ": agree"),
          points};
}

}  // namespace

std::vector<Attribution> attribute(const std::vector<ClaimRow>& claims, const ReportData& d,
                                   const std::vector<ProtocolRow>& protocol,
                                   const std::vector<StaticComparison>& statics,
                                   const std::vector<analysis::SizePoint>& sizes) {
  std::vector<Attribution> out;
  for (const auto& c : claims) {
    if (c.verdict.outcome != Outcome::kDeviates) continue;
    const RestsOn b = basis_of(c, protocol);
    Attribution a{c.quantity, size_evidence(b, sizes), protocol_evidence(b, protocol), method_evidence(c, b, d, statics), ""};
    for (const auto& [name, e] : {std::pair{"finite size", &a.finite_size}, std::pair{"protocol", &a.protocol},
                                  std::pair{"method", &a.method}})
      if (e->points) {
        if (!a.points_to.empty()) a.points_to += ", ";
        a.points_to += name;
      }
    if (a.points_to.empty()) a.points_to = "none of the three";
    out.push_back(a);
  }
  return out;
}

std::string attribution_section(const std::vector<Attribution>& rows) {
  if (rows.empty()) return "";
  std::ostringstream s;
  s << "\n## Where each deviation points\n\n";
  std::vector<std::vector<std::string>> t;
  for (const auto& a : rows)
    t.push_back({a.quantity, a.finite_size.text, a.protocol.text, a.method.text, a.points_to});
  s << table({"deviating quantity", "finite size (N table)", "protocol (t_relax_min table)",
              "method (static vs dynamic table)", "points to"},
             t);
  s << "\nFinite size: the change between the two largest N of what the claim rests on, above "
       "its 2σ interval (Student-t at its dof); protocol: phi_c's shift between the shortest and longest t_relax_min "
       "beyond its 2σ interval (the protocol table's rule); method: the median |G/G_static - 1| over the rigid states of the static "
       "table above ratio_band (omega and gamma0 against the static limit). \"None of the three\": "
       "these tables rule them out or cannot test them at this size; the deviation is then "
       "unexplained here.\n";
  return s.str();
}

}  // namespace fj::report
