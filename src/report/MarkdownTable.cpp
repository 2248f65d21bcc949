#include "report/MarkdownTable.h"

#include <sstream>

namespace fj::report {

namespace {

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out.empty() ? " " : out;
}

}  // namespace

std::string table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream s;
  s << "|";
  for (const auto& h : header) s << " " << cell(h) << " |";
  s << "\n|";
  for (std::size_t k = 0; k < header.size(); ++k) s << "---|";
  s << "\n";
  for (const auto& r : rows) {
    s << "|";
    for (std::size_t k = 0; k < header.size(); ++k) s << " " << cell(k < r.size() ? r[k] : "") << " |";
    s << "\n";
  }
  return s.str();
}

std::string short_key(const std::string& key) { return key.substr(0, 12); }

}  // namespace fj::report
