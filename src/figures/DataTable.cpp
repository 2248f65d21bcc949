#include "figures/DataTable.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace fj::figures {

DataTable::DataTable(std::string name, std::vector<std::string> columns, bool with_series)
    : name_(std::move(name)), columns_(std::move(columns)), with_series_(with_series) {
  if (!with_series_) series_.push_back({});
}

void DataTable::add_series(std::string title) {
  if (!with_series_) throw std::logic_error("table " + name_ + " has no series");
  if (title.find('"') != std::string::npos)
    throw std::invalid_argument("series title with a double quote: " + title);
  series_.push_back({std::move(title), {}});
}

void DataTable::add_row(Row row) {
  if (series_.empty()) throw std::logic_error("table " + name_ + ": add_series before add_row");
  if (row.size() != columns_.size())
    throw std::logic_error("table " + name_ + ": a row of " + std::to_string(row.size()) +
                           " cells for " + std::to_string(columns_.size()) + " columns");
  series_.back().rows.push_back(std::move(row));
}

std::string format_number(double v) {
  if (!std::isfinite(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

void append_row(std::string& out, const Row& row) {
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (c > 0) out += ' ';
    if (const double* d = std::get_if<double>(&row[c]))
      out += format_number(*d);
    else
      out += std::get<std::string>(row[c]);
  }
  out += '\n';
}

}  // namespace

std::string DataTable::text() const {
  std::string out = "#";
  for (const auto& c : columns_) out += ' ' + c;
  out += '\n';
  const Row empty(columns_.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t b = 0; b < series_.size(); ++b) {
    const Series& s = series_[b];
    if (with_series_) {
      if (b > 0) out += "\n\n";
      out += '"' + s.title + "\"\n";
    }
    if (s.rows.empty() && with_series_) append_row(out, empty);
    for (const Row& r : s.rows) append_row(out, r);
  }
  return out;
}

}  // namespace fj::figures
