#pragma once
// The report as Markdown: a table writer (cells escaped, so a '|' in a value cannot break a row)
// and the whole page: header, the claims table, the protocol table, the onset of rigidity per
// sample, the static limit beside the dynamic G, the finite-size table, where each deviation
// points, and how each row was made.

#include <string>
#include <vector>

#include "analysis/FiniteSize.h"
#include "report/Claims.h"
#include "report/Attribution.h"
#include "report/OnsetSection.h"
#include "report/StaticComparison.h"

namespace fj::report {

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows);

struct Header {
  std::string preset, dates, n_particles, commits;
  std::size_t artifacts = 0;
};

// The 12-character prefix a row lists for an artifact key.
std::string short_key(const std::string& key);

std::string render(const Header& header, const std::vector<ClaimRow>& claims,
                   const std::vector<ProtocolRow>& protocol,
                   const std::vector<StaticComparison>& statics = {},
                   const std::vector<analysis::SizePoint>& finite_size = {},
                   const std::vector<Attribution>& attribution = {},
                   const std::vector<OnsetRow>& onset = {});

}  // namespace fj::report
