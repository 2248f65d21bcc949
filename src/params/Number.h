#pragma once
// Text to number, the project's one rule: params files and --set, manifests, the params an
// artifact records, LAMMPS data files. The whole text must be the number (no trailing text, no
// spaces), read by std::from_chars (locale-free and correctly rounded, so the shortest
// round-trip spelling real_text() writes reads back bit for bit), with an optional leading '+';
// a real must be finite; an integer may also be written as a whole real (1e8).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fj::params {

std::optional<double> parse_real(std::string_view text);
std::optional<std::int64_t> parse_integer(std::string_view text);

// The same, or std::invalid_argument "<what>: '<text>' is not a number" ("... an integer").
double real_of(std::string_view text, const std::string& what);
std::int64_t integer_of(std::string_view text, const std::string& what);

}  // namespace fj::params
