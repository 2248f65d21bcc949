#include "store/Artifact.h"

#include <signal.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <set>
#include <type_traits>

#include "store/AtomicFile.h"
#include "store/CanonicalParams.h"
#include "store/FileKind.h"
#include "store/Hdf5.h"
#include "store/Sha256.h"

namespace fj::store {
namespace fs = std::filesystem;
namespace {

using namespace hdf5;  // the HDF5 layer (store/Hdf5.h) under the artifact's layout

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
    if (!content.layout().empty()) write_attribute(root, "layout", content.layout());
    write_provenance(root, provenance);
  }
  check_status(H5Fflush(f, H5F_SCOPE_GLOBAL), "flush");
  check_status(f.close(), "close");  // the last metadata are written here
}

}  // namespace

std::string write_artifact(const fs::path& file, const Content& content, Provenance& provenance,
                           const WriteOptions& options) {
  quiet();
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
  quiet();
  Artifact art;
  art.file = file;
  try {
    // Say what is there instead (a folder, a fifo: never opened, which could block).
    std::error_code ec;
    const fs::file_type type = fs::status(file, ec).type();
    if (type == fs::file_type::not_found) throw H5Failure("no such file");
    if (type != fs::file_type::regular) throw H5Failure("it is " + kind_of(type) + ", not a file");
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
    if (const auto it = attrs.find("layout"); it != attrs.end()) {
      const auto* layout = std::get_if<std::string>(&it->second);
      if (layout == nullptr) throw H5Failure("root attribute 'layout' is not a string");
      art.content.set_layout(*layout);
    }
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
  quiet();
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
