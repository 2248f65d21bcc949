#include "store/CanonicalParams.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <stdexcept>
#include <utility>

#include "params/Number.h"
#include "store/Sha256.h"

namespace fj::store {
namespace {

enum class Kind { kNull, kBool, kInt, kDouble, kString };

struct Scalar {
  Kind kind;
  bool b = false;
  std::int64_t i = 0;
  double d = 0.0;
  std::string s = {};
};

const std::string kTagPrefix = "tag:yaml.org,2002:";

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("canonical params: " + what);
}

// The value of a scalar spelled as a number, by the project's one rule (params/Number.h). The
// kind (integer or real) is the YAML spelling's; 0x2a, 0o52, .inf and .nan are YAML numbers
// that no params file, --set or recorded param can hold, so no key holds one either.
std::int64_t parse_int(const std::string& text) {
  if (const auto v = params::parse_integer(text)) return *v;
  fail("not an integer the params can read (params/Number.h): " + text);
}

double parse_double(const std::string& text) {
  if (const auto v = params::parse_real(text)) return *v;
  fail("not a number the params can read (params/Number.h): " + text);
}

bool is_null_text(const std::string& s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

std::optional<bool> bool_text(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

Scalar classify(const YAML::Node& node) {
  static const std::regex kInt(R"([-+]?[0-9]+|0x[0-9a-fA-F]+|0o[0-7]+)");
  static const std::regex kFloat(
      R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?|[-+]?\.(inf|Inf|INF)|\.(nan|NaN|NAN))");
  const std::string& text = node.Scalar();
  const std::string& tag = node.Tag();
  // "!" is the non-specific tag of a quoted scalar: always a string.
  if (tag == "!" || tag == kTagPrefix + "str") return {Kind::kString, false, 0, 0.0, text};
  if (tag == "?" || tag.empty()) {
    if (is_null_text(text)) return {Kind::kNull};
    if (auto b = bool_text(text)) return {Kind::kBool, *b};
    if (std::regex_match(text, kInt)) return {Kind::kInt, false, parse_int(text)};
    if (std::regex_match(text, kFloat)) return {Kind::kDouble, false, 0, parse_double(text)};
    return {Kind::kString, false, 0, 0.0, text};
  }
  if (tag == kTagPrefix + "int") {
    if (!std::regex_match(text, kInt)) fail("!!int that is not an integer: " + text);
    return {Kind::kInt, false, parse_int(text)};
  }
  if (tag == kTagPrefix + "float") {
    if (!std::regex_match(text, kFloat) && !std::regex_match(text, kInt))
      fail("!!float that is not a number: " + text);
    return {Kind::kDouble, false, 0, parse_double(text)};
  }
  if (tag == kTagPrefix + "bool") {
    auto b = bool_text(text);
    if (!b) fail("!!bool that is not true or false: " + text);
    return {Kind::kBool, *b};
  }
  if (tag == kTagPrefix + "null") return {Kind::kNull};
  fail("unsupported tag " + tag + " on " + text);
}

// Shortest round-trip, always scientific, so a double never reads like an integer.
std::string double_text(double v) {
  if (!std::isfinite(v)) fail("a number that is not finite");  // parse_double reads none
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (ec != std::errc()) fail("cannot format a double");
  return std::string(buf, p);
}

std::string scalar_text(const Scalar& s) {
  switch (s.kind) {
    case Kind::kNull:
      return "null";
    case Kind::kBool:
      return s.b ? "true" : "false";
    case Kind::kInt:
      return std::to_string(s.i);
    case Kind::kDouble:
      return double_text(s.d);
    case Kind::kString:
      return nlohmann::json(s.s).dump();
  }
  return "";
}

// Map entries sorted by key text, duplicates refused. The nodes are never assigned: a
// YAML::Node assignment writes through to the tree (reference semantics), so sorting pairs of
// nodes would scramble the parameters. Sort (key, index) and keep the nodes aside.
struct Entries {
  std::vector<YAML::Node> nodes;
  std::vector<std::pair<std::string, std::size_t>> order;
};

Entries sorted_entries(const YAML::Node& map) {
  Entries e;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) fail("map keys must be scalars");
    e.order.emplace_back(kv.first.Scalar(), e.nodes.size());
    e.nodes.push_back(kv.second);
  }
  std::sort(e.order.begin(), e.order.end());
  for (std::size_t k = 1; k < e.order.size(); ++k)
    if (e.order[k].first == e.order[k - 1].first) fail("duplicate key " + e.order[k].first);
  return e;
}

void canonical(const YAML::Node& node, std::string& out) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out += "null";
      return;
    case YAML::NodeType::Scalar:
      out += scalar_text(classify(node));
      return;
    case YAML::NodeType::Sequence: {
      out += '[';
      bool first = true;
      for (const auto& item : node) {
        if (!first) out += ',';
        first = false;
        canonical(item, out);
      }
      out += ']';
      return;
    }
    case YAML::NodeType::Map: {
      out += '{';
      bool first = true;
      const Entries e = sorted_entries(node);
      for (const auto& [k, idx] : e.order) {
        if (!first) out += ',';
        first = false;
        out += nlohmann::json(k).dump();
        out += ':';
        canonical(e.nodes[idx], out);
      }
      out += '}';
      return;
    }
  }
}

void emit(const YAML::Node& node, YAML::Emitter& out) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      out << YAML::Null;
      return;
    case YAML::NodeType::Scalar: {
      const Scalar s = classify(node);
      if (s.kind == Kind::kString)
        out << YAML::DoubleQuoted << s.s;
      else
        out << scalar_text(s);
      return;
    }
    case YAML::NodeType::Sequence:
      out << YAML::BeginSeq;
      for (const auto& item : node) emit(item, out);
      out << YAML::EndSeq;
      return;
    case YAML::NodeType::Map:
      out << YAML::BeginMap;
      const Entries e = sorted_entries(node);
      for (const auto& [k, idx] : e.order) {
        out << YAML::Key << YAML::DoubleQuoted << k << YAML::Value;
        emit(e.nodes[idx], out);
      }
      out << YAML::EndMap;
      return;
  }
}

}  // namespace

std::string canonical_params(const YAML::Node& params) {
  std::string out;
  canonical(params, out);
  return out;
}

std::string params_yaml(const YAML::Node& params) {
  YAML::Emitter out;
  emit(params, out);
  if (!out.good()) fail(std::string("yaml emitter: ") + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

std::string key_text(const std::string& stage, int algorithm_version, const YAML::Node& params,
                     const std::vector<std::string>& input_keys) {
  std::string text = "fricjam-key-scheme " + std::to_string(kKeySchemeVersion) + "\n";
  text += "stage " + nlohmann::json(stage).dump() + "\n";
  text += "algorithm_version " + std::to_string(algorithm_version) + "\n";
  text += "params " + canonical_params(params) + "\n";
  text += "inputs " + nlohmann::json(input_keys).dump() + "\n";
  return text;
}

std::string compute_key(const std::string& stage, int algorithm_version, const YAML::Node& params,
                        const std::vector<std::string>& input_keys) {
  return Sha256::of(key_text(stage, algorithm_version, params, input_keys));
}

}  // namespace fj::store
