#include "pipeline/paths/OutPath.h"

#include "pipeline/cli/InputError.h"
#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/FileKind.h"
#include "store/StorePaths.h"

namespace fj::pipeline {

namespace fs = std::filesystem;

using store::kind_of;

namespace {

// Whether the folder `dir` is `folder` or below it (links resolved; `folder` need not exist).
bool inside(const fs::path& dir, const fs::path& folder) {
  std::error_code ec;
  const fs::path d = fs::weakly_canonical(dir, ec), f = fs::weakly_canonical(folder, ec);
  if (d.empty() || f.empty()) return false;
  auto di = d.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++di) {
    if (fi->empty()) continue;  // a trailing separator
    if (di == d.end() || *di != *fi) return false;
  }
  return true;
}

}  // namespace

void check_out_path(const std::string& out, const std::string& key, const fs::path& root) {
  if (out.empty()) return;
  const fs::path p(out);
  const std::string at = "--out " + out + ": ";
  if (!p.has_filename()) throw InputError(at + "names a folder, not a file");
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(at + "no folder " + dir.string());
  if (inside(dir, store::store_dir(root)))
    throw InputError(at + "is inside the store " + store::store_dir(root).string() +
                     ", which holds only what the stages write under their keys; --out is a "
                     "copy elsewhere");
  const fs::file_status link = fs::symlink_status(p, ec);
  if (link.type() == fs::file_type::not_found) return;  // a new file
  const fs::file_status target = fs::status(p, ec);
  const std::string link_text =
      fs::is_symlink(link) ? "a symbolic link to " + fs::read_symlink(p, ec).string() + ", " : "";
  if (!fs::is_regular_file(target))
    throw InputError(at + link_text + kind_of(target.type()) +
                     "; --out writes regular files only, and replaces only an artifact of the "
                     "same key");
  const auto its_key = store::stored_key(p);
  if (its_key != key)
    throw InputError(at + link_text + "exists and is " +
                     (its_key ? "an artifact of another key (" + *its_key + ")"
                              : std::string("not an artifact")) +
                     "; refusing to overwrite it (this run's key is " + key +
                     "): remove it or choose another path");
}

void copy_to_out(const fs::path& artifact, const std::string& out, const std::string& key,
                 const fs::path& root) {
  check_out_path(out, key, root);
  try {
    store::publish_atomically(out, [&](const fs::path& tmp) {
      fs::copy_file(artifact, tmp, fs::copy_options::none);  // fails if tmp exists
    });
  } catch (const std::exception& e) {
    throw std::runtime_error("--out " + out + ": cannot copy " + artifact.string() + ": " +
                             e.what());
  }
}

}  // namespace fj::pipeline
