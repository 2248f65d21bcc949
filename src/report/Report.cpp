#include "report/Report.h"

#include "analysis/FiniteSize.h"
#include "report/Attribution.h"
#include "report/Claims.h"
#include "report/OnsetSection.h"
#include "report/StaticComparison.h"

namespace fj::report {

std::string report_text(const ReportInput& in) {
  const ReportData& d = in.data;
  const auto claims = all_claims(d);
  const auto protocol = protocol_rows(d);
  const auto statics = static_comparison(d.shears, d.statics);
  const auto sizes = analysis::finite_size_points(d.finite_size.samples, d.finite_size.fits);
  return render(in.header, claims, protocol, statics, sizes,
                attribute(claims, d, protocol, statics, sizes),
                onset_rows(d.statics, d.every_phic(), d.methods.t_relax_min), d.sources);
}

}  // namespace fj::report
