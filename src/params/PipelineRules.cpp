// The rules between the pipeline's keys (issue 40): what a single key's range cannot say.
// Checked wherever params are loaded, so that `plan` refuses what a stage would refuse hours
// later, and every message names where each value came from (file:line, --set, default).

#include <algorithm>
#include <cmath>
#include <sstream>

#include "params/Params.h"

namespace fj::params {

namespace {

bool from_command_line(const std::string& origin) { return origin.rfind("--set ", 0) == 0; }

std::string shown(const Params& p, const std::string& key) {
  std::ostringstream s;
  const Rule* rule = p.schema().find(key);
  if (rule->kind == Kind::kReal) s << p.real(key);
  else if (rule->kind == Kind::kInteger) s << p.integer(key);
  else s << p.text(key);
  return key + " = " + s.str() + " (" + p.origin(key) + ")";
}

// Keys read only when a condition holds: when each of its switches is on. One given while a
// switch is off is refused: the user meant something, and the run would silently not do it. The
// exception: a switch turned off on the command line (`plan`'s protocol chains run
// --set relax.rule=cold on a preset, or a user's --set, of the rule of rest) carries the keys
// given for it unread, with a warning.
struct Switch {
  std::string key;
  bool (*on)(const Params&);
};

bool rest_rule(const Params& p) { return p.text("relax.rule") == "rest"; }
bool fire_method(const Params& p) { return p.text("relax.method") == "fire"; }
bool coarse_steps(const Params& p) { return p.real("compress.coarse_delta_phi") > 0.0; }
bool coarse_schedule(const Params& p) { return rest_rule(p) && coarse_steps(p); }

struct ReadOnlyWhen {
  std::vector<std::string> keys;
  std::vector<Switch> switches;
  std::string condition;  // as a user would write it

  void operator()(const Params& p, std::vector<KeyFinding>& found) const {
    std::string off;
    bool off_by_set = false;
    for (const Switch& s : switches) {
      if (s.on(p)) continue;
      off += (off.empty() ? "" : ", ") + shown(p, s.key);
      off_by_set = off_by_set || from_command_line(p.origin(s.key));
    }
    if (off.empty()) return;
    std::vector<std::string> carried;
    for (const std::string& k : keys) {
      const std::string& origin = p.origin(k);
      if (origin == "default") continue;
      if (off_by_set) {
        carried.push_back(k);
        continue;
      }
      found.push_back({origin, k + " is read only under " + condition + ", and here " + off +
                                   ": it would do nothing; remove it, or choose " + condition});
    }
    if (carried.empty()) return;
    std::string names;
    for (const std::string& k : carried) names += (names.empty() ? "" : ", ") + k;
    found.push_back({p.source(), names + " carried unread: the command line chose " + off, false});
  }
};

// FIRE stops on the rule of rest's force test: it has no temperature to be cold by.
void fire_needs_the_rule_of_rest(const Params& p, std::vector<KeyFinding>& found) {
  if (!fire_method(p) || rest_rule(p)) return;
  found.push_back({p.origin("relax.method"),
                   "relax.rule = cold (" + p.origin("relax.rule") + ") with relax.method = fire (" +
                       p.origin("relax.method") +
                       "): FIRE stops on the rule of rest's force test; set relax.rule: rest"});
}

// A coarse step must land on the fine grid the saved states are on.
void coarse_step_on_the_fine_grid(const Params& p, std::vector<KeyFinding>& found) {
  if (!coarse_schedule(p)) return;
  const double ratio = p.real("compress.coarse_delta_phi") / p.real("compress.delta_phi");
  if (ratio >= 1.0 && std::fabs(ratio - std::round(ratio)) <= 1e-6) return;
  found.push_back({p.origin("compress.coarse_delta_phi"),
                   shown(p, "compress.coarse_delta_phi") + " must be a whole multiple of " +
                       shown(p, "compress.delta_phi") + ": a coarse step lands on the fine grid "
                       "the states are saved on"});
}

// A relaxation runs at least t_relax_min (and, under the rule of rest, a verification window
// t_verify): a cap below that many steps fails every step, and its message would blame T.
void max_steps_cover_the_minimum_time(const Params& p, std::vector<KeyFinding>& found) {
  const double dt = p.real("integrator.dt");
  std::string time_key = "relax.t_relax_min";
  if (rest_rule(p) && p.real("relax.t_verify") > p.real(time_key)) time_key = "relax.t_verify";
  const double needed = std::max(1.0, std::ceil(p.real(time_key) / dt));  // dem::relax's count
  if (static_cast<double>(p.integer("relax.max_steps")) >= needed) return;
  std::ostringstream what;
  what << shown(p, "relax.max_steps") << " is fewer than the " << static_cast<long long>(needed)
       << " steps of " << shown(p, time_key) << " at " << shown(p, "integrator.dt")
       << ": no relaxation could end; raise relax.max_steps";
  found.push_back({p.origin("relax.max_steps"), what.str()});
}

// The compression's span and its fine save window.
void the_save_grid_is_a_span(const Params& p, std::vector<KeyFinding>& found) {
  if (!(p.real("compress.phi_max") > p.real("generate.phi_I")))
    found.push_back({p.origin("compress.phi_max"), shown(p, "compress.phi_max") +
                                                       " must exceed " + shown(p, "generate.phi_I") +
                                                       ": the compression starts at phi_I"});
  const std::vector<double>& fine = p.reals("compress.save_fine");
  if (fine.size() != 2 || !(fine[0] <= fine[1]))
    found.push_back({p.origin("compress.save_fine"),
                     "compress.save_fine must be [lo, hi] with lo <= hi (two values)"});
}

}  // namespace

std::vector<KeyRule> pipeline_key_rules() {
  return {
      ReadOnlyWhen{{"relax.force_tol", "relax.P_floor", "relax.t_check", "relax.t_verify",
                    "relax.verify_rtol", "compress.coarse_delta_phi"},
                   {{"relax.rule", rest_rule}},
                   "relax.rule = rest"},
      ReadOnlyWhen{{"compress.fine_above"},
                   {{"relax.rule", rest_rule}, {"compress.coarse_delta_phi", coarse_steps}},
                   "a coarse schedule (relax.rule = rest, compress.coarse_delta_phi > 0)"},
      ReadOnlyWhen{{"relax.fire_dt_max"}, {{"relax.method", fire_method}}, "relax.method = fire"},
      fire_needs_the_rule_of_rest,
      coarse_step_on_the_fine_grid,
      max_steps_cover_the_minimum_time,
      the_save_grid_is_a_span,
  };
}

}  // namespace fj::params
