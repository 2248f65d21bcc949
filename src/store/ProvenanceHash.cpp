#include "store/ProvenanceHash.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

#include "store/Sha256.h"

namespace fj::store {

namespace {

// name, then value, each with its byte count first, so that no two field lists hash alike.
void field(Sha256& h, const std::string& name, const std::string& value) {
  for (const std::string* s : {&name, &value}) {
    const std::uint64_t n = s->size();
    h.update(&n, sizeof n);
    h.update(*s);
  }
}

std::string bits_of(double d) {
  std::uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return std::to_string(u);
}

}  // namespace

std::string provenance_hash(const Provenance& p) {
  Sha256 h;
  h.update("fricjam-provenance-hash 1\n");
  for_each_field(p, [&](const std::string& name, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, std::string>) {
      field(h, name, value);
    } else if constexpr (std::is_same_v<T, bool>) {
      field(h, name, value ? "1" : "0");
    } else if constexpr (std::is_same_v<T, double>) {
      field(h, name, bits_of(value));
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
      field(h, name, std::to_string(value));
    } else {  // the input keys: their count, then each
      field(h, name, std::to_string(value.size()));
      for (const std::string& k : value) field(h, "input_key", k);
    }
  });
  return h.hex_digest();
}

}  // namespace fj::store
