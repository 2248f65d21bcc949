#include "report/Markdown.h"

#include <cmath>
#include <sstream>

#include "report/ClaimSupport.h"
#include "report/FiniteSizeSection.h"
#include "report/Thresholds.h"

namespace fj::report {

namespace {

std::string cycles_text(const std::vector<double>& g) {
  std::string s;
  for (double v : g) s += (s.empty() ? "" : ", ") + fmt(v);
  return s;
}

// Whether the dynamic G converged over its cycles (threshold cycle_converged; the start-up
// cycle is never compared, so two cycles cannot tell).
std::string converged_text(const std::vector<double>& g) {
  switch (convergence(g)) {
    case Convergence::kConverged: return "yes";
    case Convergence::kNotConverged: return "no";
    case Convergence::kNotKnown: break;
  }
  return "not known (" + std::to_string(g.size()) + " cycles)";
}

const char* status_name(int status) {
  switch (status) {
    case 0: return "rigid";
    case 1: return "unjammed";
    case 3: return "flowing";
  }
  return "?";
}

void static_section(std::ostringstream& s, const std::vector<StaticComparison>& rows) {
  s << "\n## The static limit beside the dynamic G (SPEC §7)\n\n";
  if (rows.empty()) {
    s << "No sheared state with a linear artifact in this report's manifest.\n";
    return;
  }
  s << "G_static is the stiffness-matrix modulus of the saved state (gamma0, omega -> 0; sliding "
       "contacts as sliding, in brackets all stuck). The dynamic G is that of the shear at the "
       "state's smallest gamma0, per cycle; the last cycle is the shear's G, and it converged when the last two cycles differ by at "
       "most cycle_converged of it (the first, the start-up, is never compared). Where they differ, "
       "the per-cycle values show whether the dynamic G is still converging; omega not small "
       "against the state's slowest relaxation (near phi_c) and gamma0 outside the linear range "
       "are the other two causes (docs/linear.md). A state the rule of rest classed unjammed "
       "(stopped at the pressure floor, still creeping) but whose stiffness matrix is not is "
       "marked so: its G_static is not that of a state at rest, and find_phic counts it below "
       "G_th.\n\n";
  std::vector<std::vector<std::string>> t;
  for (const auto& r : rows)
    t.push_back({fmt(r.mu), short_key(r.sample), fmt(r.phi), fmt(r.gamma0), fmt(r.omega),
                 cycles_text(r.cycle_g), converged_text(r.cycle_g), fmt(r.g_static) + " (" + fmt(r.g_stuck) + ")",
                 std::isfinite(r.relative) ? fmt(r.relative) : "-",
                 std::string(status_name(r.status)) +
                     (r.unjammed_by_rule && r.status != 1 ? " (unjammed by the rule)" : ""),
                 fmt(r.sliding)});
  s << table({"mu", "sample", "phi", "gamma0", "omega", "G dynamic, per cycle",
              "converged (last two cycles)", "G_static (all stuck)", "G/G_static - 1", "static state", "sliding contacts"},
             t);
}

}  // namespace

std::string render(const Header& h, const std::vector<ClaimRow>& claims,
                   const std::vector<ProtocolRow>& protocol,
                   const std::vector<StaticComparison>& statics,
                   const std::vector<analysis::SizePoint>& finite_size,
                   const std::vector<Attribution>& attribution,
                   const std::vector<OnsetRow>& onset, const Sources& sources) {
  std::ostringstream s;
  s << "# fricjam report: Otsuki & Hayakawa, PRE 95, 062902 (2017), reproduced\n\n";
  s << "- preset: " << h.preset << "\n- runs dated: " << h.dates << "\n- N: " << h.n_particles
    << "\n- code commit(s): " << h.commits << "\n- input artifacts: " << h.artifacts << "\n\n";
  s << "Verdict rule (docs/report.md): **reproduced** when our 2σ interval (Student-t at the "
       "statistic's degrees of freedom) lies inside the paper's band, **deviates** when it lies "
       "wholly outside, **not resolved** otherwise (with the σ that would decide). Claim numbers "
       "in brackets are those of SPEC §6; the last column says where our protocol differs from "
       "the paper's.\n\n";
  s << "phi_c of a state (pipeline/artifacts/SamplePhiC.h, the rule the fits and the figures use too): its "
       "sample's own find_phic, with the error the save grid's step there / sqrt 12; when that "
       "is not at hand, the mean over the find_phic of its mu, with the larger of their standard "
       "error and the grid's.\n\n";
  s << "## Our numbers beside the paper's\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : claims)
    rows.push_back({c.quantity, c.paper, c.ours, c.verdict.text(), c.method.empty() ? "as the paper" : c.method});
  s << table({"quantity", "paper", "ours", "verdict", "our protocol, where it differs"}, rows);

  s << "\n## phi_c and Z0 against the relaxation protocol\n\n";
  rows.clear();
  for (const auto& p : protocol)
    rows.push_back({std::isfinite(p.disks) ? fmt(p.disks) : "?", fmt(p.mu), p.rule, fmt(p.t_relax_min),
                    std::to_string(p.samples),
                    fmt(p.phi_c) + " ± " + fmt(p.phi_c_spread), fmt(p.z0) + " ± " + fmt(p.z0_spread),
                    std::isfinite(p.relax_per_step) ? fmt(p.relax_per_step) : "none"});
  if (rows.empty()) {
    s << "Not run in this preset (no " << sources.mu_phic << " or " << sources.protocol_phic << " group).\n";
  } else {
    s << table({"N", "mu", "rule (docs/rest.md)", "t_relax_min", "samples", "phi_c (mean ± spread)",
                "Z0 (mean ± spread)", "tau per step below phi_c"},
               rows);
    s << "\n" << protocol_sentence(protocol) << "\n";
    s << "\nThe figure `protocol` (protocol.png among the preset's figures) draws phi_c of each row "
         "against its tau per step below phi_c: the mean, over the samples, of the tau relaxed at each saved "
         "state within 0.005 below phi_c (under FIRE iterations x dt).\n";
  }

  s << onset_section(onset);
  static_section(s, statics);
  if (!finite_size.empty()) s << finite_size_section(finite_size);
  s << attribution_section(attribution);

  s << "\n## The thresholds of the rules (src/report/Thresholds.h)\n\n" << thresholds_markdown();

  s << "\n## How these were computed\n\n";
  for (const auto& c : claims) {
    s << "- **" << c.quantity << "**: " << c.how << ".";
    if (!c.keys.empty()) {
      s << " Artifacts:";
      for (const auto& k : c.keys) s << " `" << short_key(k) << "`";
      s << ".";
    }
    s << "\n";
  }
  if (!protocol.empty()) {
    s << "- **protocol table**: find_phic artifacts of " << sources.mu_phic << " and " << sources.protocol_phic
      << ", grouped by N, mu and "
         "the relax.rule (cold, rest force_tol/P_floor, or fire force_tol/P_floor under "
         "relax.method = fire) and relax.t_relax_min of their compress input; spread = sample "
         "standard deviation; tau per step below phi_c = the mean over the samples of the mean "
         "relax_time of the compression's saved states in [phi_c - 0.005, phi_c) (every state "
         "below phi_c when none is there; none: no state below phi_c). "
         "Artifacts:";
    for (const auto& p : protocol)
      for (const auto& k : p.keys) s << " `" << short_key(k) << "`";
    s << ".\n";
  }
  if (!statics.empty())
    s << "- **static limit table**: every shear of the manifest and of Fig 4's fit at its state's smallest gamma0 "
         "(per omega), beside the row of the same saved state in the linear artifact of its "
         "compression (group static.linear).\n";
  return s.str();
}

}  // namespace fj::report
