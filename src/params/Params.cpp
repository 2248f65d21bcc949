#include "params/Params.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <fstream>
#include <functional>
#include <sstream>

#include "params/Number.h"

namespace fj::params {

namespace {

// The line (1-based) of the `---` that starts a second document: the first marker after a line
// of content (a marker before any content starts the first document).
int second_document_line(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  bool content = false;
  for (int n = 1; std::getline(lines, line); ++n) {
    const bool marker = line.rfind("---", 0) == 0 && (line.size() == 3 || std::isspace(
                                                          static_cast<unsigned char>(line[3])));
    if (marker && content) return n;
    const auto first = line.find_first_not_of(" \t");
    if (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%')
      content = true;
  }
  return 1;
}

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::kInteger: return "an integer";
    case Kind::kReal: return "a number";
    case Kind::kChoice: return "one of the choices";
    case Kind::kName: return "a name: a letter, then letters, digits, '_' and '-' (not 'store')";
    case Kind::kRealList: return "a list of numbers";
    case Kind::kIntegerList: return "a list of integers";
  }
  return "?";
}

// A name becomes a folder of the results root (<root>/<preset>/dag.mk) and part of make rules:
// a letter, then letters, digits, '_' and '-'; never the store's own folder.
bool is_name(const std::string& s) {
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0])) || s == "store") return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

// A scalar written in quotes (or as a block, or tagged !!str) is a string to YAML: where a number
// is expected it is refused, not coerced. yaml-cpp tags a plain scalar "?" and a non-plain one
// "!"; an explicit !!int or !!float stays a number.
bool is_string_scalar(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  const std::string& tag = n.Tag();
  return tag != "?" && tag != "tag:yaml.org,2002:int" && tag != "tag:yaml.org,2002:float";
}

std::string shown(const YAML::Node& n) {
  if (is_string_scalar(n)) return "\"" + n.Scalar() + "\"";
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

class Problems {
 public:
  void add(const std::string& where, const std::string& what) { lines_.push_back(where + ": " + what); }
  void throw_if_any() const {
    if (lines_.empty()) return;
    std::string all;
    for (const auto& l : lines_) all += l + "\n";
    all.pop_back();
    throw ParamError(all);
  }

 private:
  std::vector<std::string> lines_;
};

}  // namespace

Params Params::load(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                    const Schema& schema) {
  // A regular file of at most kMaxFileBytes, read no further than that: /dev/zero, a FIFO or a
  // huge file would otherwise be read until memory runs out (or forever).
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw ParamError(file.string() + ": cannot open the params file");
  if (!std::filesystem::is_regular_file(status))
    throw ParamError(file.string() + ": the params file is not a regular file");
  const std::string cap = "1 MiB (" + std::to_string(kMaxFileBytes) + " bytes)";
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw ParamError(file.string() + ": cannot read the params file's size");
  if (size > kMaxFileBytes) throw ParamError(file.string() + ": the params file is larger than " + cap);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ParamError(file.string() + ": cannot open the params file");
  std::string text(kMaxFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxFileBytes)  // it grew since file_size
    throw ParamError(file.string() + ": the params file is larger than " + cap);
  return parse(text, file.string(), overrides, schema);
}

Params Params::parse(const std::string& text, const std::string& source,
                     const std::vector<std::string>& overrides, const Schema& schema) {
  Params p;
  p.source_ = source;
  p.schema_ = &schema;
  Problems problems;

  // Converts one YAML value for `rule`; reports into `problems` under `where`.
  std::set<std::string> given;  // keys with a value, good or bad: a bad one is not also "missing"
  auto convert = [&](const Rule& rule, const YAML::Node& node, const std::string& where) {
    given.insert(rule.key);
    Value v;
    v.kind = rule.kind;
    v.origin = where;
    const std::string range = rule.range.text();
    auto bad = [&](const std::string& why) {
      problems.add(where, rule.key + " = " + shown(node) + " " + why + " (" + rule.help + ")");
    };
    auto number = [&](const YAML::Node& n, bool integral, double& real, std::int64_t& integer) {
      if (!n.IsScalar()) return false;
      if (integral) {
        const std::optional<std::int64_t> i = parse_integer(n.Scalar());
        if (!i) return false;
        integer = *i;
        real = static_cast<double>(integer);
      } else {
        const std::optional<double> r = parse_real(n.Scalar());
        if (!r) return false;
        real = *r;
      }
      return true;
    };
    switch (rule.kind) {
      case Kind::kInteger:
      case Kind::kReal: {
        const bool integral = rule.kind == Kind::kInteger;
        if (is_string_scalar(node)) return bad("is a quoted string, not " + std::string(kind_name(rule.kind))), false;
        if (!number(node, integral, v.real, v.integer)) return bad("is not " + std::string(kind_name(rule.kind))), false;
        if (!rule.range.contains(v.real)) return bad("is out of range: allowed " + range), false;
        if (rule.even && v.integer % 2 != 0) return bad("must be even"), false;
        break;
      }
      case Kind::kChoice:
      case Kind::kName: {
        if (!node.IsScalar()) return bad("is not " + std::string(kind_name(rule.kind))), false;
        v.text = node.Scalar();
        if (rule.kind == Kind::kName && !is_name(v.text)) return bad("is not " + std::string(kind_name(rule.kind))), false;
        if (rule.kind == Kind::kChoice) {
          bool ok = false;
          std::string list;
          for (const auto& c : rule.choices) ok = ok || c == v.text, list += (list.empty() ? "" : ", ") + c;
          if (!ok) return bad("is not one of: " + list), false;
        }
        break;
      }
      case Kind::kRealList:
      case Kind::kIntegerList: {
        const bool integral = rule.kind == Kind::kIntegerList;
        std::vector<YAML::Node> items;
        if (node.IsSequence())
          for (const auto& item : node) items.push_back(item);
        else
          items.push_back(node);  // a single value is a list of one
        if (items.empty() && !rule.may_be_empty) return bad("is an empty list"), false;
        for (const auto& item : items) {
          double r = 0.0;
          std::int64_t i = 0;
          if (is_string_scalar(item)) return bad("has " + shown(item) + ", a quoted string, not a number"), false;
          if (!number(item, integral, r, i)) return bad("is not " + std::string(kind_name(rule.kind))), false;
          if (!rule.range.contains(r)) return bad("has " + shown(item) + " out of range: allowed " + range), false;
          if (integral && rule.even && i % 2 != 0) return bad("has " + shown(item) + ", which is not even"), false;
          v.reals.push_back(r);
          if (integral) v.integers.push_back(i);
        }
        break;
      }
    }
    p.values_[rule.key] = std::move(v);
    return true;
  };

  // The file: walk the maps; every leaf must be a known key, and every key appear once: yaml-cpp
  // keeps both of a duplicated pair, and the last would silently win. A key counts by its full
  // dotted path, so `generate.N: 64` and `generate: {N: 128}` are one key given twice.
  YAML::Node root;
  try {
    // One document: a second (after `---`) would be ignored by Load, silently.
    const std::vector<YAML::Node> documents = YAML::LoadAll(text);
    if (documents.size() > 1)
      throw ParamError(source + ":" + std::to_string(second_document_line(text)) +
                       ": a second YAML document (after ---): a params file is one document");
    if (!documents.empty()) root = documents.front();
  } catch (const YAML::Exception& e) {
    throw ParamError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsNull() && !root.IsMap()) throw ParamError(source + ": the params file must be a map of keys");
  std::map<std::string, std::string> first_seen;  // full key -> file:line
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& map,
                                                                        const std::string& prefix) {
    for (const auto& kv : map) {
      const std::string where = source + ":" + std::to_string(kv.first.Mark().line + 1);
      if (!kv.first.IsScalar()) {
        problems.add(where, "a key must be a plain name, not " + shown(kv.first));
        continue;
      }
      const std::string key = prefix + kv.first.Scalar();
      if (const auto [first, fresh] = first_seen.emplace(key, where); !fresh) {
        problems.add(where, "duplicate key '" + key + "' (first at " + first->second + ")");
        continue;
      }
      if (const Rule* rule = schema.find(key)) {
        convert(*rule, kv.second, where);
      } else if (kv.second.IsMap()) {
        walk(kv.second, key + ".");
      } else {
        problems.add(where, "unknown key '" + key + "'; did you mean '" + schema.closest(key) + "'?");
      }
    }
  };
  if (root.IsMap()) walk(root, "");

  std::map<std::string, std::string> set_first;  // key -> its first --set
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string key = o.substr(0, eq);
    const Rule* rule = schema.find(key);
    if (eq == std::string::npos || key.empty()) {
      problems.add("--set " + o, "expected key=value");
    } else if (const auto [first, fresh] = set_first.emplace(key, o); !fresh) {
      problems.add("--set " + o, "'" + key + "' is already set by --set " + first->second +
                                     "; give each key once");
    } else if (!rule) {
      problems.add("--set " + o, "unknown key '" + key + "'; did you mean '" + schema.closest(key) + "'?");
    } else {
      YAML::Node value;
      try {
        value = YAML::Load(o.substr(eq + 1));
      } catch (const YAML::Exception& e) {
        problems.add("--set " + o, "the value is not valid YAML: " + e.msg);
        continue;
      }
      convert(*rule, value, "--set " + o);
    }
  }

  for (const Rule& rule : schema.rules()) {
    if (given.count(rule.key)) continue;
    if (rule.fallback)
      convert(rule, YAML::Load(*rule.fallback), "default");
    else
      problems.add(source, "missing required key '" + rule.key + "' (" + rule.help + ")");
  }
  problems.throw_if_any();

  // The rules between keys, once every value is known; what they read is not a stage's read.
  std::vector<KeyFinding> findings;
  for (const KeyRule& rule : schema.between()) rule(p, findings);
  p.reads_->keys.clear();
  for (const KeyFinding& f : findings) {
    if (f.refused)
      problems.add(f.where, f.what);
    else
      p.warnings_.push_back(f.where + ": " + f.what);
  }
  problems.throw_if_any();
  return p;
}

const Params::Value& Params::get(const std::string& key, Kind kind) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("params: no key " + key + " in the schema");
  if (it->second.kind != kind) throw std::logic_error("params: " + key + " read as the wrong kind");
  note_read(key);
  return it->second;
}

void Params::note_read(const std::string& key) const {
  const std::lock_guard<std::mutex> lock(reads_->mutex);
  reads_->keys.insert(key);
}

std::set<std::string> Params::reads() const {
  const std::lock_guard<std::mutex> lock(reads_->mutex);
  return reads_->keys;
}

double Params::real(const std::string& key) const { return get(key, Kind::kReal).real; }
std::int64_t Params::integer(const std::string& key) const {
  return get(key, Kind::kInteger).integer;
}
const std::string& Params::text(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end() || (it->second.kind != Kind::kChoice && it->second.kind != Kind::kName))
    throw std::logic_error("params: " + key + " is not a choice or a name");
  note_read(key);
  return it->second.text;
}
const std::vector<double>& Params::reals(const std::string& key) const {
  return get(key, Kind::kRealList).reals;
}
const std::vector<std::int64_t>& Params::integers(const std::string& key) const {
  return get(key, Kind::kIntegerList).integers;
}
const std::string& Params::origin(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("params: no key " + key);
  return it->second.origin;
}

std::string real_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  return std::string(buf, r.ptr);  // always with an exponent: a double
}

YAML::Node real_value(double v) { return YAML::Node(real_text(v)); }

YAML::Node Params::resolved(const std::vector<std::string>& keys) const {
  YAML::Node root(YAML::NodeType::Map);
  const auto real_node = real_value;
  for (const std::string& key : keys) {
    const auto it = values_.find(key);
    if (it == values_.end()) throw std::logic_error("params: no key " + key);
    const Value& v = it->second;
    YAML::Node leaf;
    switch (v.kind) {
      case Kind::kInteger: leaf = YAML::Node(std::to_string(v.integer)); break;
      case Kind::kReal: leaf = real_node(v.real); break;
      case Kind::kChoice:
      case Kind::kName: leaf = YAML::Node(v.text); break;
      case Kind::kRealList:
        leaf = YAML::Node(YAML::NodeType::Sequence);
        for (double r : v.reals) leaf.push_back(real_node(r));
        break;
      case Kind::kIntegerList:
        leaf = YAML::Node(YAML::NodeType::Sequence);
        for (std::int64_t i : v.integers) leaf.push_back(YAML::Node(std::to_string(i)));
        break;
    }
    // Nest along the dots.
    std::vector<std::string> parts;
    std::stringstream ss(key);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    YAML::Node node = root;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (!node[parts[k]]) node[parts[k]] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[parts[k]]);
    }
    node[parts.back()] = leaf;
  }
  return root;
}

}  // namespace fj::params
