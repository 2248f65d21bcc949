#include "products/ProductSpec.h"

namespace fj::products {

bool matches(const std::string& declared, const std::string& group) {
  const auto at = declared.find("<n>");
  if (at == std::string::npos) return declared == group;
  const std::string prefix = declared.substr(0, at), suffix = declared.substr(at + 3);
  if (group.size() < prefix.size() + suffix.size() + 1) return false;
  if (group.compare(0, prefix.size(), prefix) != 0) return false;
  if (group.compare(group.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  const std::string digits = group.substr(prefix.size(), group.size() - prefix.size() - suffix.size());
  return digits.size() <= 12 && digits.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace fj::products
