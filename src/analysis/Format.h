#pragma once
// Numbers in error messages: enough digits to identify the offending value.

#include <sstream>
#include <string>

namespace fj::analysis {

inline std::string fmt(double v, int precision = 10) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

}  // namespace fj::analysis
