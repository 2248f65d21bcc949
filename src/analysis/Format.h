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

// Six significant digits, as printf's %g: for labels and short messages.
inline std::string fmt_g(double v) { return fmt(v, 6); }

}  // namespace fj::analysis
