#include "pipeline/files/Manifest.h"

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "params/Number.h"
#include "params/Params.h"
#include "store/AtomicFile.h"

namespace fj::pipeline {

namespace {

constexpr const char* kHeader = "# fricjam manifest 1";

bool is_key(const std::string& s) {
  return s.size() == 64 &&
         std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

void require_name(const std::string& what, const std::string& name) {
  if (!is_plain_name(name))
    throw std::invalid_argument("manifest: " + what + " '" + name + "' is not a plain name [A-Za-z0-9_.-]");
}

}  // namespace

bool is_plain_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
  });
}

void Manifest::add(const std::string& group, const std::string& stage, const std::string& key) {
  require_name("group", group);
  require_name("stage", stage);
  if (!is_key(key)) throw std::invalid_argument("manifest: '" + key + "' is not a key");
  const ManifestInput in{group, stage, key};
  if (std::find(inputs.begin(), inputs.end(), in) == inputs.end()) inputs.push_back(in);
}

void Manifest::param(const std::string& name, double value) {
  require_name("param", name);
  params.emplace_back(name, value);
}

std::vector<std::string> Manifest::keys(const std::string& group) const {
  std::vector<std::string> k;
  for (const auto& in : inputs)
    if (in.group == group && std::find(k.begin(), k.end(), in.key) == k.end()) k.push_back(in.key);
  return k;
}

std::vector<std::string> Manifest::all_keys() const {
  std::vector<std::string> k;
  std::set<std::string> seen;
  for (const auto& in : inputs)
    if (seen.insert(in.key).second) k.push_back(in.key);
  return k;
}

bool Manifest::has_param(const std::string& name) const {
  return std::any_of(params.begin(), params.end(), [&](const auto& p) { return p.first == name; });
}

double Manifest::param(const std::string& name) const {
  for (const auto& p : params)
    if (p.first == name) return p.second;
  throw std::runtime_error("manifest of " + product + ": no param '" + name + "'");
}

std::vector<double> Manifest::param_list(const std::string& name) const {
  std::vector<double> v;
  for (const auto& p : params)
    if (p.first == name) v.push_back(p.second);
  return v;
}

std::string Manifest::text() const {
  std::ostringstream s;
  s << kHeader << "\nproduct " << product << "\npreset " << preset << "\n";
  for (const auto& [name, value] : params) s << "param " << name << " " << params::real_text(value) << "\n";
  for (const auto& in : inputs) s << "input " << in.group << " " << in.stage << " " << in.key << "\n";
  return s.str();
}

Manifest Manifest::parse(const std::string& text, const std::string& where) {
  Manifest m;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(where + ":" + std::to_string(number) + ": " + why);
  };
  while (std::getline(lines, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader) fail("not a fricjam manifest (first line must be '" + std::string(kHeader) + "')");
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string word, a, b, c, rest;
    words >> word >> a;
    try {
      if (word == "product" || word == "preset") {
        require_name(word, a);
        (word == "product" ? m.product : m.preset) = a;
      } else if (word == "param") {
        words >> b;
        const std::optional<double> v = params::parse_real(b);
        if (!v) fail("param " + a + ": '" + b + "' is not a number");
        m.param(a, *v);
      } else if (word == "input") {
        words >> b >> c;
        m.add(a, b, c);
      } else {
        fail("unknown line '" + line + "'");
      }
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    if (words >> rest) fail("trailing text '" + rest + "'");
  }
  if (m.product.empty()) fail("no product line");
  return m;
}

Manifest Manifest::read(const std::filesystem::path& file) {
  return parse(store::read_file(file), file.string());
}

bool Manifest::write_if_changed(const std::filesystem::path& file) const {
  return store::write_file_if_changed(file, text());
}

std::optional<std::int64_t> finite_size_of_group(const std::string& group) {
  const auto dot = group.find('.');
  if (group.size() < 2 || group[0] != 'N' || dot == std::string::npos || dot < 2 ||
      dot + 1 == group.size())
    return std::nullopt;
  const std::string n = group.substr(1, dot - 1);
  if (n.find_first_not_of("0123456789") != std::string::npos || n.size() > 12) return std::nullopt;
  return std::stoll(n);
}

}  // namespace fj::pipeline
