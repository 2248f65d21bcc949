#include "store/Hdf5.h"

#include <cstring>

namespace fj::store::hdf5 {

// HDF5 prints its error stack on every failed call; we report errors ourselves. And HDF5 must
// not close what is still open at exit: a file whose close failed (a full disk) stays half
// closed, and closing it again from HDF5's atexit handler segfaults (HDF5 1.10). Every file is
// closed explicitly, so nothing is lost by skipping that handler.
void quiet() {
  static const bool once = [] {
    H5dont_atexit();  // before the library initialises; harmless if it already has
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

namespace {

// The system error under a failed HDF5 call, e.g. "No space left on device": the file driver
// records it in its entry of HDF5's error stack as "error message = '...'".
std::string system_error_of_hdf5() {
  std::string found;
  auto cb = [](unsigned, const H5E_error2_t* e, void* data) -> herr_t {
    const std::string desc = e->desc ? e->desc : "";
    const std::string tag = "error message = '";
    const auto at = desc.find(tag);
    auto* out = static_cast<std::string*>(data);
    if (at != std::string::npos && out->empty()) {
      const auto end = desc.find('\'', at + tag.size());
      *out = desc.substr(at + tag.size(), end == std::string::npos ? end : end - at - tag.size());
    }
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, cb, &found);
  return found;
}

}  // namespace

[[noreturn]] void fail_hdf5(const std::string& what) {
  const std::string cause = system_error_of_hdf5();
  throw H5Failure(cause.empty() ? what : what + ": " + cause);
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail_hdf5(what);
  return id;
}
void check_status(herr_t status, const std::string& what) {
  if (status < 0) fail_hdf5(what);
}

Hid vlen_string_type() {
  Hid t(H5Tcopy(H5T_C_S1), H5Tclose);
  check_status(H5Tset_size(t, H5T_VARIABLE), "string type");
  check_status(H5Tset_cset(t, H5T_CSET_UTF8), "string type");
  return t;
}

Hid space_for(const std::vector<std::uint64_t>& shape) {
  if (shape.empty()) return Hid(check(H5Screate(H5S_SCALAR), "scalar space"), H5Sclose);
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  return Hid(
      check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace"),
      H5Sclose);
}

void write_attribute(hid_t obj, const std::string& name, const AttributeValue& value) {
  if (H5Aexists(obj, name.c_str()) > 0) check_status(H5Adelete(obj, name.c_str()), name);
  struct W {
    hid_t obj;
    const std::string& name;
    void make(hid_t file_type, hid_t mem_type, const Hid& space, const void* data) const {
      Hid a(check(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                  "attribute " + name),
            H5Aclose);
      if (data != nullptr) check_status(H5Awrite(a, mem_type, data), "attribute " + name);
    }
    // HDF5 refuses zero-sized attributes; an empty list is a null dataspace.
    static Hid list_space(std::size_t n) {
      if (n == 0) return Hid(check(H5Screate(H5S_NULL), "null space"), H5Sclose);
      return space_for({n});
    }
    void operator()(const std::string& s) const {
      Hid t = vlen_string_type();
      const char* p = s.c_str();
      make(t, t, space_for({}), &p);
    }
    void operator()(std::int64_t i) const {
      make(H5T_STD_I64LE, H5T_NATIVE_INT64, space_for({}), &i);
    }
    void operator()(double d) const { make(H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space_for({}), &d); }
    void operator()(const std::vector<std::string>& v) const {
      Hid t = vlen_string_type();
      std::vector<const char*> ptrs;
      for (const auto& s : v) ptrs.push_back(s.c_str());
      make(t, t, list_space(v.size()), v.empty() ? nullptr : ptrs.data());
    }
    void operator()(const std::vector<std::int64_t>& v) const {
      make(H5T_STD_I64LE, H5T_NATIVE_INT64, list_space(v.size()), v.empty() ? nullptr : v.data());
    }
  };
  std::visit(W{obj, name}, value);
}

AttributeValue read_attribute(hid_t obj, const std::string& name) {
  Hid a(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "attribute " + name), H5Aclose);
  Hid type(check(H5Aget_type(a), name), H5Tclose);
  Hid space(check(H5Aget_space(a), name), H5Sclose);
  const H5S_class_t sclass = H5Sget_simple_extent_type(space);
  hssize_t n = sclass == H5S_NULL ? 0 : H5Sget_simple_extent_npoints(space);
  const int rank = sclass == H5S_SIMPLE ? H5Sget_simple_extent_ndims(space) : 0;
  const bool array = sclass == H5S_NULL || rank == 1;
  if (n < 0 || rank > 1) throw H5Failure("attribute " + name + ": unsupported shape");
  switch (H5Tget_class(type)) {
    case H5T_STRING: {
      std::vector<std::string> out;
      if (n > 0 && H5Tis_variable_str(type) > 0) {
        Hid mem = vlen_string_type();
        std::vector<char*> ptrs(static_cast<std::size_t>(n), nullptr);
        check_status(H5Aread(a, mem, ptrs.data()), "attribute " + name);
        for (char* p : ptrs) {
          out.emplace_back(p ? p : "");
          H5free_memory(p);
        }
      } else if (n > 0) {
        const std::size_t size = H5Tget_size(type);
        Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem, size);
        std::vector<char> buf(size * static_cast<std::size_t>(n));
        check_status(H5Aread(a, mem, buf.data()), "attribute " + name);
        for (hssize_t k = 0; k < n; ++k) {
          const char* p = buf.data() + k * static_cast<hssize_t>(size);
          out.emplace_back(p, strnlen(p, size));
        }
      }
      if (array) return out;
      return out.empty() ? std::string() : out[0];
    }
    case H5T_INTEGER: {
      std::vector<std::int64_t> v(static_cast<std::size_t>(n));
      if (n > 0) check_status(H5Aread(a, H5T_NATIVE_INT64, v.data()), "attribute " + name);
      if (array) return v;
      return v.at(0);
    }
    case H5T_FLOAT: {
      if (array) throw H5Failure("attribute " + name + ": float arrays are not supported");
      double d = 0.0;
      check_status(H5Aread(a, H5T_NATIVE_DOUBLE, &d), "attribute " + name);
      return d;
    }
    default:
      throw H5Failure("attribute " + name + ": unsupported type");
  }
}

std::vector<std::string> attribute_names(hid_t obj) {
  std::vector<std::string> names;
  auto cb = [](hid_t, const char* n, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(n);
    return 0;
  };
  check_status(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr, cb, &names), "attribute list");
  return names;
}

bool link_exists(hid_t file, const std::string& path) {
  // H5Lexists needs every parent to exist, so walk the path.
  std::size_t pos = 0;
  while (true) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (pos == std::string::npos) return true;
  }
}

Hid link_create_props() {
  Hid lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  check_status(H5Pset_create_intermediate_group(lcpl, 1), "link properties");
  return lcpl;
}

TypePair types_of(const Dataset& ds) {
  switch (ds.data.index()) {
    case 0:
      return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE};
    case 1:
      return {H5T_STD_I64LE, H5T_NATIVE_INT64};
    case 2:
      return {H5T_STD_U64LE, H5T_NATIVE_UINT64};
    default:
      return {H5T_STD_U32LE, H5T_NATIVE_UINT32};
  }
}

Dataset read_dataset(hid_t d, const std::string& path) {
  Hid type(check(H5Dget_type(d), path), H5Tclose);
  Hid space(check(H5Dget_space(d), path), H5Sclose);
  Dataset ds;
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw H5Failure("dataset " + path + ": bad dataspace");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  ds.shape.assign(dims.begin(), dims.end());
  std::size_t n = 1;
  for (auto x : dims) n *= x;
  const H5T_class_t cls = H5Tget_class(type);
  const std::size_t size = H5Tget_size(type);
  auto read_into = [&](auto vec, hid_t mem) {
    vec.resize(n);
    if (n > 0)
      check_status(H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, vec.data()),
                   "cannot read dataset " + path);
    ds.data = std::move(vec);
  };
  if (cls == H5T_FLOAT && size == 8) {
    read_into(std::vector<double>{}, H5T_NATIVE_DOUBLE);
  } else if (cls == H5T_INTEGER && size == 8 && H5Tget_sign(type) == H5T_SGN_2) {
    read_into(std::vector<std::int64_t>{}, H5T_NATIVE_INT64);
  } else if (cls == H5T_INTEGER && size == 8) {
    read_into(std::vector<std::uint64_t>{}, H5T_NATIVE_UINT64);
  } else if (cls == H5T_INTEGER && size == 4 && H5Tget_sign(type) == H5T_SGN_NONE) {
    read_into(std::vector<std::uint32_t>{}, H5T_NATIVE_UINT32);
  } else {
    throw H5Failure("dataset " + path + ": unsupported type");
  }
  return ds;
}

}  // namespace fj::store::hdf5
