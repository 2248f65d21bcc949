#include "pipeline/runs/JammingScan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dem/Rest.h"

namespace fj::pipeline {

bool unjammed_by_rule(const CompressInput& in, std::size_t k) {
  if (k >= in.index.size())
    throw std::out_of_range("saved state " + std::to_string(k) + " of " + in.file.string() +
                            ", which has " + std::to_string(in.index.size()));
  return in.relax_rule == "rest" &&
         in.index[k].rest_class == static_cast<double>(dem::RestClass::kUnjammed);
}

JammingScan scan_jamming_point(const CompressInput& in, const std::function<double(std::size_t)>& g,
                               const analysis::JammingScanOptions& options) {
  const std::vector<double> grid = in.phis();
  JammingScan scan;
  scan.point = analysis::find_jamming_point(
      grid,
      [&](double phi) {
        const auto k = static_cast<std::size_t>(std::lower_bound(grid.begin(), grid.end(), phi) -
                                                grid.begin());
        if (unjammed_by_rule(in, k)) {
          ++scan.unjammed_by_rule;
          return 0.0;
        }
        return g(k);
      },
      options);
  if (scan.unjammed_by_rule > 0)
    scan.point.message += "; " + std::to_string(scan.unjammed_by_rule) +
                          " state(s) tried that the rule of rest classed unjammed (P below " +
                          "relax.P_floor) were taken as below G_th";
  return scan;
}

}  // namespace fj::pipeline
