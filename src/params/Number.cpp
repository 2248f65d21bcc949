#include "params/Number.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fj::params {

namespace {

std::string_view without_plus(std::string_view s) {
  return !s.empty() && s.front() == '+' ? s.substr(1) : s;
}

std::optional<double> real_without_sign(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> parse_real(std::string_view text) {
  return real_without_sign(without_plus(text));
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  const std::string_view s = without_plus(text);
  std::int64_t v = 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec == std::errc() && r.ptr == end) return v;
  // 1e8 is an integer where it is a whole number that fits.
  const std::optional<double> d = real_without_sign(s);
  if (d && *d == std::floor(*d) && std::fabs(*d) < 9.2e18) return static_cast<std::int64_t>(*d);
  return std::nullopt;
}

double real_of(std::string_view text, const std::string& what) {
  if (const auto v = parse_real(text)) return *v;
  throw std::invalid_argument(what + ": '" + std::string(text) + "' is not a number");
}

std::int64_t integer_of(std::string_view text, const std::string& what) {
  if (const auto v = parse_integer(text)) return *v;
  throw std::invalid_argument(what + ": '" + std::string(text) + "' is not an integer");
}

}  // namespace fj::params
