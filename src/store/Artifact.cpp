#include "store/Artifact.h"

#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <set>
#include <type_traits>

#include "store/AtomicFile.h"
#include "store/CanonicalParams.h"
#include "store/Sha256.h"

namespace fj::store {
namespace fs = std::filesystem;
namespace {

// HDF5 prints its error stack on every failed call; we report errors ourselves. And HDF5 must
// not close what is still open at exit: a file whose close failed (a full disk) stays half
// closed, and closing it again from HDF5's atexit handler segfaults (HDF5 1.10). Every file is
// closed explicitly, so nothing is lost by skipping that handler.
void quiet_hdf5() {
  static const bool once = [] {
    H5dont_atexit();  // before the library initialises; harmless if it already has
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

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

struct TypePair {
  hid_t file_type, mem_type;
};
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

void write_provenance(hid_t root, const Provenance& p) {
  write_attribute(root, "schema", std::string(kArtifactSchema));
  for_each_field(p, [&](const std::string& name, const auto& field) {
    // The placement is stored only under Slurm: its absence reads as "not placed".
    if (name.starts_with("slurm_") && !p.placement.under_slurm()) return;
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, bool>)
      write_attribute(root, name, std::int64_t{field ? 1 : 0});
    else
      write_attribute(root, name, field);
  });
}

template <class T>
T attr_as(const std::map<std::string, AttributeValue>& attrs, const std::string& name) {
  auto it = attrs.find(name);
  if (it == attrs.end()) throw H5Failure("missing provenance attribute '" + name + "'");
  const T* v = std::get_if<T>(&it->second);
  if (v == nullptr) throw H5Failure("provenance attribute '" + name + "' has the wrong type");
  return *v;
}

Provenance parse_provenance(const std::map<std::string, AttributeValue>& a) {
  Provenance p;
  const auto schema = attr_as<std::string>(a, "schema");
  if (schema != kArtifactSchema)
    throw H5Failure("unknown artifact schema '" + schema + "' (this build reads '" +
                    kArtifactSchema + "')");
  for_each_field(p, [&](const std::string& name, auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, bool>) {
      field = attr_as<std::int64_t>(a, name) != 0;
    } else if constexpr (std::is_same_v<T, std::string>) {
      // The placement is absent outside Slurm (and in artifacts written before placements were
      // recorded): empty.
      field = name.starts_with("slurm_") && !a.count(name) ? std::string() : attr_as<T>(a, name);
    } else {
      field = attr_as<T>(a, name);
    }
  });
  return p;
}

void write_hdf5(const fs::path& file, const Content& content, const Provenance& provenance,
                const WriteOptions& options) {
  Hid f(check(H5Fcreate(file.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT), "cannot create"),
        H5Fclose);
  Hid lcpl = link_create_props();
  for (const auto& [path, ds] : content.datasets()) {
    const auto [file_type, mem_type] = types_of(ds);
    Hid space = space_for(ds.shape);
    Hid d(check(H5Dcreate2(f, path.c_str(), file_type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT),
                "cannot create dataset " + path),
          H5Dclose);
    if (ds.elements() > 0)
      check_status(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ds.bytes()),
                   "cannot write dataset " + path);
    if (options.on_dataset) options.on_dataset(path);
  }
  for (const auto& [path, attrs] : content.attributes()) {
    if (!link_exists(f, path)) {
      Hid g(check(H5Gcreate2(f, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT),
                  "cannot create group " + path),
            H5Gclose);
    }
    Hid obj(check(H5Oopen(f, path.c_str(), H5P_DEFAULT), "cannot open " + path), H5Oclose);
    for (const auto& [name, value] : attrs) write_attribute(obj, name, value);
  }
  {
    Hid root(check(H5Gopen2(f, "/", H5P_DEFAULT), "root group"), H5Gclose);
    write_provenance(root, provenance);
  }
  check_status(H5Fflush(f, H5F_SCOPE_GLOBAL), "flush");
  check_status(f.close(), "close");  // the last metadata are written here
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

}  // namespace

std::string write_artifact(const fs::path& file, const Content& content, Provenance& provenance,
                           const WriteOptions& options) {
  quiet_hdf5();
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  fs::create_directories(dir);
  remove_stale_temporaries(file);
  provenance.content_hash = content_hash(content);
  try {
    publish_atomically(file,
                       [&](const fs::path& tmp) { write_hdf5(tmp, content, provenance, options); });
  } catch (const std::exception& e) {
    throw ArtifactError(file, std::string("write failed: ") + e.what());
  }
  return provenance.content_hash;
}

Artifact load_artifact(const fs::path& file) {
  quiet_hdf5();
  Artifact art;
  art.file = file;
  try {
    if (!fs::is_regular_file(file)) throw H5Failure("no such file");
    if (H5Fis_hdf5(file.c_str()) <= 0) throw H5Failure("not an HDF5 file");
    Hid f(check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open as HDF5"),
          H5Fclose);
    haddr_t eoa = 0;
    check_status(H5Fget_eoa(f, &eoa), "cannot read the HDF5 end of file");
    art.hdf5_end = eoa;
    art.file_size = fs::file_size(file);
    std::vector<std::string> paths;
    auto cb = [](hid_t, const char* name, const H5L_info_t* info, void* data) -> herr_t {
      if (info->type != H5L_TYPE_HARD) return -1;  // we never write soft or external links
      static_cast<std::vector<std::string>*>(data)->emplace_back(name);
      return 0;
    };
    check_status(H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, cb, &paths),
                 "cannot list the objects (soft or external link?)");
    for (const auto& path : paths) {
      Hid obj(check(H5Oopen(f, path.c_str(), H5P_DEFAULT), "cannot open " + path), H5Oclose);
      if (H5Iget_type(obj) == H5I_DATASET) {
        Dataset ds = read_dataset(obj, path);
        art.content.put(path, std::move(ds.data), std::move(ds.shape));
      }
      for (const auto& name : attribute_names(obj))
        art.content.set_attribute(path, name, read_attribute(obj, name));
    }
    Hid root(check(H5Gopen2(f, "/", H5P_DEFAULT), "root group"), H5Gclose);
    std::map<std::string, AttributeValue> attrs;
    for (const auto& name : attribute_names(root)) attrs[name] = read_attribute(root, name);
    art.provenance = parse_provenance(attrs);
  } catch (const ArtifactError&) {
    throw;
  } catch (const std::exception& e) {
    throw ArtifactError(file, std::string("not a readable artifact: ") + e.what());
  }
  return art;
}

std::vector<std::string> verify_artifact(const Artifact& art, bool check_file_name) {
  std::vector<std::string> problems;
  const Provenance& p = art.provenance;
  const std::string actual = content_hash(art.content);
  if (actual != p.content_hash)
    problems.push_back("content hash mismatch: the file records " + p.content_hash +
                       " but its data hash to " + actual + " (changed bytes)");
  if (art.file_size > art.hdf5_end)
    problems.push_back(std::to_string(art.file_size - art.hdf5_end) +
                       " bytes after the HDF5 end of file at byte " +
                       std::to_string(art.hdf5_end) + " (appended to the artifact)");
  if (Sha256::of(p.key_text) != p.key)
    problems.push_back("key " + p.key + " is not the SHA-256 of its recorded key text");
  try {
    const std::string expected = key_text(p.stage, static_cast<int>(p.algorithm_version),
                                          YAML::Load(p.parameters), p.input_keys);
    if (expected != p.key_text)
      problems.push_back(
          "recorded key text does not follow from its stage, algorithm version, "
          "parameters and input keys");
  } catch (const std::exception& e) {
    problems.push_back(std::string("recorded parameters do not parse: ") + e.what());
  }
  if (check_file_name && art.file.extension() == ".h5" && art.file.stem().string() != p.key)
    problems.push_back("file name " + art.file.filename().string() + " does not match its key " +
                       p.key);
  return problems;
}

std::optional<std::string> stored_key(const fs::path& file) {
  quiet_hdf5();
  try {
    if (!fs::is_regular_file(file) || H5Fis_hdf5(file.c_str()) <= 0) return std::nullopt;
    Hid f(check(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open"), H5Fclose);
    Hid root(check(H5Gopen2(f, "/", H5P_DEFAULT), "root group"), H5Gclose);
    if (H5Aexists(root, "key") <= 0) return std::nullopt;
    const AttributeValue v = read_attribute(root, "key");
    if (const auto* key = std::get_if<std::string>(&v)) return *key;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

Artifact read_artifact(const fs::path& file, bool check_file_name) {
  Artifact art = load_artifact(file);
  const auto problems = verify_artifact(art, check_file_name);
  if (!problems.empty()) {
    std::string msg = "refusing to read a file that does not verify";
    for (const auto& p : problems) msg += "; " + p;
    throw ArtifactError(file, msg);
  }
  return art;
}

bool is_temporary_name(const fs::path& file) {
  return file.filename().string().find(".h5.tmp-") != std::string::npos;
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& file) {
  std::vector<fs::path> removed;
  const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  const std::string prefix = file.filename().string() + ".tmp-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    // A live writer's file is left alone; kill(pid, 0) fails with ESRCH when it is gone.
    if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      if (fs::remove(entry.path(), ec)) removed.push_back(entry.path());
    }
  }
  return removed;
}

}  // namespace fj::store
