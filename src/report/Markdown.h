#pragma once
// The report as one Markdown page: header, the claims table, the protocol table, the onset of
// rigidity per sample, the static limit beside the dynamic G, the finite-size table, where each
// deviation points, and how each row was made. The sections write their tables with
// report/MarkdownTable.h, which includes none of them.

#include <string>
#include <vector>

#include "analysis/FiniteSize.h"
#include "report/Claims.h"
#include "report/MarkdownTable.h"
#include "report/Attribution.h"
#include "report/OnsetSection.h"
#include "report/Rows.h"
#include "report/StaticComparison.h"

namespace fj::report {

struct Header {
  std::string preset, dates, n_particles, commits;
  std::size_t artifacts = 0;
};

std::string render(const Header& header, const std::vector<ClaimRow>& claims,
                   const std::vector<ProtocolRow>& protocol,
                   const std::vector<StaticComparison>& statics = {},
                   const std::vector<analysis::SizePoint>& finite_size = {},
                   const std::vector<Attribution>& attribution = {},
                   const std::vector<OnsetRow>& onset = {}, const Sources& sources = {});

}  // namespace fj::report
