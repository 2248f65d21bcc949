#pragma once
// A Markdown table (cells escaped, so a '|' in a value cannot break a row) and the short form of a
// key that rows list: what every section of the report writes with (report/Markdown.h is the
// page that puts the sections together).

#include <string>
#include <vector>

namespace fj::report {

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows);

// The 12-character prefix a row lists for an artifact key.
std::string short_key(const std::string& key);

}  // namespace fj::report
