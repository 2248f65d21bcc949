#include "store/FitResult.h"

#include <stdexcept>

namespace fj::store {

const FitValue& FitResult::at(const std::string& name) const {
  for (const auto& v : values)
    if (v.name == name) return v;
  throw std::out_of_range("fit: no value " + name);
}

void put_fit(Content& c, const std::string& group, const FitResult& fit, const Units& units) {
  std::vector<std::string> names;
  for (const auto& v : fit.values) {
    if (v.name.empty() || v.name.find('/') != std::string::npos)
      throw std::invalid_argument("fit: bad name '" + v.name + "'");
    names.push_back(v.name);
  }
  require_units_of("fit " + group, names, units);
  for (const auto& v : fit.values) {
    c.put_scalar(group + "/" + v.name + "/value", v.value);
    c.put_scalar(group + "/" + v.name + "/error", v.error);
    c.set_unit(group + "/" + v.name, units.at(v.name));
  }
  c.set_attribute(group, "names", names);
}

FitResult get_fit(const Content& c, const std::string& group) {
  const auto* names = c.attribute(group, "names");
  if (names == nullptr || !std::holds_alternative<std::vector<std::string>>(*names))
    throw std::runtime_error("fit " + group + ": no names attribute");
  FitResult fit;
  for (const auto& name : std::get<std::vector<std::string>>(*names))
    fit.add(name, c.get_scalar_double(group + "/" + name + "/value"),
            c.get_scalar_double(group + "/" + name + "/error"));
  return fit;
}

}  // namespace fj::store
