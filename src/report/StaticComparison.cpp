#include "report/StaticComparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace fj::report {

std::vector<StaticComparison> static_comparison(const std::vector<Shear>& shears,
                                                const std::vector<StaticState>& statics) {
  // The smallest gamma0 of each (state, omega).
  std::map<std::tuple<std::string, double, double>, const Shear*> smallest;
  for (const Shear& s : shears) {
    const auto id = std::make_tuple(s.sample, std::round(s.phi * 1e9), s.omega);
    auto [it, fresh] = smallest.emplace(id, &s);
    if (!fresh && s.gamma0 < it->second->gamma0) it->second = &s;
  }
  std::vector<StaticComparison> rows;
  for (const auto& [id, s] : smallest) {
    const auto st = std::find_if(statics.begin(), statics.end(), [&](const StaticState& x) {
      return x.sample == s->sample && std::fabs(x.phi - s->phi) <= 1e-9;
    });
    if (st == statics.end()) continue;
    StaticComparison c;
    c.sample = s->sample;
    c.mu = s->mu;
    c.phi = s->phi;
    c.gamma0 = s->gamma0;
    c.omega = s->omega;
    c.cycle_g = s->cycle_g;
    c.g_static = st->g;
    c.g_stuck = st->g_stuck;
    c.status = st->status;
    c.unjammed_by_rule = st->unjammed_by_rule;
    c.sliding = st->sliding;
    c.relative = st->g != 0.0 ? s->g / st->g - 1.0 : NAN;
    c.keys = {s->key, st->key};
    rows.push_back(std::move(c));
  }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return std::tie(a.mu, a.sample, a.phi, a.omega) < std::tie(b.mu, b.sample, b.phi, b.omega);
  });
  return rows;
}

}  // namespace fj::report
