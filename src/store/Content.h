#pragma once
// The data of an artifact, in memory: named datasets (typed arrays with a shape) and descriptive
// attributes on groups and datasets. Paths are HDF5 paths without the leading slash, e.g.
// "particles/all/position". Ordered maps give the fixed order of the content hash.

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace fj::store {

using Buffer = std::variant<std::vector<double>, std::vector<std::int64_t>,
                            std::vector<std::uint64_t>, std::vector<std::uint32_t>>;

struct Dataset {
  std::vector<std::uint64_t> shape;  // empty: a scalar (one element)
  Buffer data;

  std::uint64_t elements() const;
  const char* dtype() const;  // "f64le", "i64le", "u64le", "u32le"
  std::size_t byte_size() const;
  const void* bytes() const;
};

// The unit of each named number of a table or fit (column or value name -> unit), declared by
// the writer beside its layout; see Content::set_unit.
using Units = std::map<std::string, std::string>;

// A table's or fit's names against its declared units (put_table, put_fit): std::logic_error
// naming `what` and the first name without a unit or unit without a name.
void require_units_of(const std::string& what, const std::vector<std::string>& names,
                      const Units& units);

using AttributeValue = std::variant<std::string, std::int64_t, double, std::vector<std::string>,
                                    std::vector<std::int64_t>>;

class Content {
 public:
  // Adds or replaces a dataset; checks that the shape matches the number of elements.
  void put(const std::string& path, Buffer data, std::vector<std::uint64_t> shape);
  void put(const std::string& path, std::vector<double> v) { put1(path, std::move(v)); }
  void put(const std::string& path, std::vector<std::uint32_t> v) { put1(path, std::move(v)); }
  void put(const std::string& path, std::vector<std::uint64_t> v) { put1(path, std::move(v)); }
  void put(const std::string& path, std::vector<std::int64_t> v) { put1(path, std::move(v)); }
  void put_scalar(const std::string& path, double v) { put(path, std::vector<double>{v}, {}); }
  void put_scalar(const std::string& path, std::uint64_t v) {
    put(path, std::vector<std::uint64_t>{v}, {});
  }
  void put_scalar(const std::string& path, std::int64_t v) {
    put(path, std::vector<std::int64_t>{v}, {});
  }

  // Descriptive attribute on a group or dataset at `path` (groups are created as needed).
  // The root group's attributes are reserved for provenance and the layout.
  void set_attribute(const std::string& path, const std::string& name, AttributeValue value);
  // The physical unit of the number at `path` (a dataset, or a fit value's group), in the units
  // of SPEC §1 ("d0", "tau", "k_n", "m0 d0/tau", "1" for a pure number): its attribute `unit`.
  void set_unit(const std::string& path, const std::string& unit);

  // The layout of the data, "<kind> <version>" (pipeline/artifacts/Layout.h): which writer wrote them and
  // so how they are read. Stored as the root attribute `layout`; empty in files written before
  // layouts were recorded.
  void set_layout(std::string layout) { layout_ = std::move(layout); }
  const std::string& layout() const { return layout_; }

  bool has(const std::string& path) const { return datasets_.count(path) > 0; }
  const Dataset& at(const std::string& path) const;  // throws naming the path
  template <class T>
  const std::vector<T>& get(const std::string& path) const;
  double get_scalar_double(const std::string& path) const;
  std::uint64_t get_scalar_u64(const std::string& path) const;
  const AttributeValue* attribute(const std::string& path, const std::string& name) const;

  const std::map<std::string, Dataset>& datasets() const { return datasets_; }
  const std::map<std::string, std::map<std::string, AttributeValue>>& attributes() const {
    return attributes_;
  }

 private:
  template <class T>
  void put1(const std::string& path, std::vector<T> v) {
    const auto n = static_cast<std::uint64_t>(v.size());
    put(path, Buffer(std::move(v)), {n});
  }

  std::map<std::string, Dataset> datasets_;
  std::map<std::string, std::map<std::string, AttributeValue>> attributes_;
  std::string layout_;
};

// SHA-256 over the content in a fixed order: the layout (when there is one), every dataset by
// path (its path, dtype, shape, byte count, raw little-endian bytes), then every attribute by
// (path, name). See docs/store.md. A file without a layout hashes as it did before layouts.
std::string content_hash(const Content& content);

// Every stored number is finite or NaN (a stated "not measured"): throws std::invalid_argument
// naming the first dataset or attribute holding an infinity, its element and value. Stages call
// it (StageRun::finish) before anything is published.
void require_finite(const Content& content);

}  // namespace fj::store
