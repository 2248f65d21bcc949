#include "store/Content.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "store/Sha256.h"

namespace fj::store {

static_assert(std::endian::native == std::endian::little,
              "the content hash and HDF5 types assume a little-endian host");

std::uint64_t Dataset::elements() const {
  return std::visit([](const auto& v) { return static_cast<std::uint64_t>(v.size()); }, data);
}

const char* Dataset::dtype() const {
  switch (data.index()) {
    case 0:
      return "f64le";
    case 1:
      return "i64le";
    case 2:
      return "u64le";
    default:
      return "u32le";
  }
}

std::size_t Dataset::byte_size() const {
  return std::visit([](const auto& v) { return v.size() * sizeof(v[0]); }, data);
}

const void* Dataset::bytes() const {
  return std::visit([](const auto& v) { return static_cast<const void*>(v.data()); }, data);
}

namespace {

void check_path(const std::string& path) {
  if (path.empty() || path.front() == '/' || path.back() == '/' ||
      path.find("//") != std::string::npos)
    throw std::invalid_argument("bad content path '" + path + "'");
}

}  // namespace

void Content::put(const std::string& path, Buffer data, std::vector<std::uint64_t> shape) {
  check_path(path);
  std::uint64_t n = 1;
  for (auto d : shape) n *= d;
  Dataset ds{std::move(shape), std::move(data)};
  if (ds.elements() != n)
    throw std::invalid_argument("dataset " + path + ": shape does not match its size");
  datasets_[path] = std::move(ds);
}

void Content::set_attribute(const std::string& path, const std::string& name,
                            AttributeValue value) {
  check_path(path);
  if (name.empty()) throw std::invalid_argument("empty attribute name on " + path);
  attributes_[path][name] = std::move(value);
}

void require_units_of(const std::string& what, const std::vector<std::string>& names,
                      const Units& units) {
  for (const auto& name : names)
    if (!units.count(name)) throw std::logic_error(what + ": " + name + " has no unit declared");
  for (const auto& [name, unit] : units)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw std::logic_error(what + ": a unit is declared for " + name + ", which it does not hold");
}

void Content::set_unit(const std::string& path, const std::string& unit) {
  if (unit.empty()) throw std::invalid_argument("empty unit on " + path);
  set_attribute(path, "unit", unit);
}

const Dataset& Content::at(const std::string& path) const {
  auto it = datasets_.find(path);
  if (it == datasets_.end()) throw std::out_of_range("no dataset " + path);
  return it->second;
}

template <class T>
const std::vector<T>& Content::get(const std::string& path) const {
  const auto* v = std::get_if<std::vector<T>>(&at(path).data);
  if (v == nullptr) throw std::runtime_error("dataset " + path + " has another type");
  return *v;
}
template const std::vector<double>& Content::get(const std::string&) const;
template const std::vector<std::int64_t>& Content::get(const std::string&) const;
template const std::vector<std::uint64_t>& Content::get(const std::string&) const;
template const std::vector<std::uint32_t>& Content::get(const std::string&) const;

double Content::get_scalar_double(const std::string& path) const {
  const auto& v = get<double>(path);
  if (v.size() != 1) throw std::runtime_error("dataset " + path + " is not a scalar");
  return v[0];
}

std::uint64_t Content::get_scalar_u64(const std::string& path) const {
  const auto& v = get<std::uint64_t>(path);
  if (v.size() != 1) throw std::runtime_error("dataset " + path + " is not a scalar");
  return v[0];
}

const AttributeValue* Content::attribute(const std::string& path, const std::string& name) const {
  auto it = attributes_.find(path);
  if (it == attributes_.end()) return nullptr;
  auto jt = it->second.find(name);
  return jt == it->second.end() ? nullptr : &jt->second;
}

namespace {

void hash_field(Sha256& h, const std::string& s) {
  h.update(std::to_string(s.size()));
  h.update(":");
  h.update(s);
  h.update("\n");
}

std::string attribute_text(const AttributeValue& v) {
  struct V {
    std::string operator()(const std::string& s) const { return std::string("str ") + s; }
    std::string operator()(std::int64_t i) const { return std::string("i64 ") + std::to_string(i); }
    std::string operator()(double d) const {
      // Bit pattern: exact and independent of formatting.
      return std::string("f64 ") + std::to_string(std::bit_cast<std::uint64_t>(d));
    }
    std::string operator()(const std::vector<std::string>& a) const {
      std::string t = std::string("str[] ") + std::to_string(a.size());
      for (const auto& s : a) t.append("\n").append(std::to_string(s.size())).append(":").append(s);
      return t;
    }
    std::string operator()(const std::vector<std::int64_t>& a) const {
      std::string t = std::string("i64[] ") + std::to_string(a.size());
      for (auto i : a) t.append(" ").append(std::to_string(i));
      return t;
    }
  };
  return std::visit(V{}, v);
}

}  // namespace

std::string content_hash(const Content& content) {
  Sha256 h;
  h.update("fricjam-content-hash 1\n");
  if (!content.layout().empty()) hash_field(h, "layout " + content.layout());
  for (const auto& [path, ds] : content.datasets()) {
    hash_field(h, "dataset " + path);
    std::string shape = ds.dtype();
    shape += " [";
    for (std::size_t k = 0; k < ds.shape.size(); ++k)
      shape.append(k ? "," : "").append(std::to_string(ds.shape[k]));
    shape.append("] ").append(std::to_string(ds.byte_size()));
    hash_field(h, shape);
    h.update(ds.bytes(), ds.byte_size());
    h.update("\n");
  }
  for (const auto& [path, attrs] : content.attributes())
    for (const auto& [name, value] : attrs) {
      hash_field(h, "attribute " + path + " " + name);
      hash_field(h, attribute_text(value));
    }
  return h.hex_digest();
}

void require_finite(const Content& content) {
  const auto refuse = [](const std::string& where, std::size_t k, double v) {
    std::ostringstream msg;
    msg << where << "[" << k << "] = " << v << ": an infinite number is not stored (every stored "
        << "number is finite, or NaN where not measured); nothing was published";
    throw std::invalid_argument(msg.str());
  };
  for (const auto& [path, d] : content.datasets())
    if (const auto* v = std::get_if<std::vector<double>>(&d.data))
      for (std::size_t k = 0; k < v->size(); ++k)
        if (std::isinf((*v)[k])) refuse(path, k, (*v)[k]);
  for (const auto& [path, attrs] : content.attributes())
    for (const auto& [name, value] : attrs)
      if (const auto* v = std::get_if<double>(&value))
        if (std::isinf(*v)) refuse(path + " attribute " + name, 0, *v);
}

}  // namespace fj::store
