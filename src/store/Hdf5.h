#pragma once
// The HDF5 layer under the artifact's layout (store/Artifact.cpp): ids that close themselves,
// failures that name the system error, attributes of any AttributeValue, datasets of any
// Dataset. Only the store's own files include it; nothing outside the store sees HDF5.

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "store/Content.h"

namespace fj::store::hdf5 {

// HDF5 quiet and without its atexit handler (see Hdf5.cpp); call before any HDF5 call.
void quiet();

// Owns an HDF5 id and closes it with the right function.
class Hid {
 public:
  Hid() = default;
  Hid(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Hid(Hid&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Hid& operator=(Hid&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  ~Hid() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  // Closes now and reports whether the close worked (a file's close writes its metadata).
  herr_t close() {
    const herr_t rc = id_ >= 0 && close_ != nullptr ? close_(id_) : 0;
    id_ = -1;
    return rc;
  }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

struct H5Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throw Failure (naming the system error under it, e.g. "No space left on device").
[[noreturn]] void fail_hdf5(const std::string& what);
hid_t check(hid_t id, const std::string& what);
void check_status(herr_t status, const std::string& what);

Hid vlen_string_type();
Hid space_for(const std::vector<std::uint64_t>& shape);
Hid link_create_props();  // creates intermediate groups
bool link_exists(hid_t file, const std::string& path);

void write_attribute(hid_t obj, const std::string& name, const AttributeValue& value);
AttributeValue read_attribute(hid_t obj, const std::string& name);
std::vector<std::string> attribute_names(hid_t obj);

struct TypePair {
  hid_t file_type, mem_type;
};
TypePair types_of(const Dataset& ds);
Dataset read_dataset(hid_t d, const std::string& path);

}  // namespace fj::store::hdf5
