#include "report/Thresholds.h"

#include <stdexcept>

#include "report/Verdict.h"

namespace fj::report {

std::string thresholds_markdown() {
  std::string s = "| name | value | rule |\n|---|---|---|\n";
  for (const Threshold& t : kThresholds)
    s += "| `" + std::string(t.name) + "` | " + fmt(t.value) + " | " + std::string(t.rule) + " |\n";
  return s;
}

double threshold(std::string_view name) {
  for (const Threshold& t : kThresholds)
    if (t.name == name) return t.value;
  throw std::logic_error("no threshold named " + std::string(name));
}

}  // namespace fj::report
