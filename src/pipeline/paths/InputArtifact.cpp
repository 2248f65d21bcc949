#include "pipeline/paths/InputArtifact.h"

#include "pipeline/cli/InputError.h"
#include "store/StorePaths.h"

namespace fj::pipeline {
namespace fs = std::filesystem;

store::Artifact read_input(const fs::path& root, const std::string& path_or_key,
                           bool to_the_store) {
  fs::path file = path_or_key;
  if (!fs::exists(file)) {
    const auto found = store::find_artifact(root, path_or_key);
    if (!found) throw InputError("no input artifact '" + path_or_key + "' (neither a file nor a key in " + (root / "store").string() + ")");
    file = *found;
  }
  store::Artifact art = store::read_artifact(file);
  if (!to_the_store || store::is_in_store(root, file)) return art;
  // A file from elsewhere: what the output's lineage names must be in this store, or its audit
  // fails (input_missing). The store's own artifact of that key is used when there is one.
  const auto stored = store::find_artifact(root, art.provenance.key);
  if (!stored)
    throw InputError("input " + file.string() + " is outside the store " +
                     store::store_dir(root).string() + ", which holds no artifact of its key " +
                     art.provenance.key + ": an output made from it could not be audited. Make " +
                     "it with --root " + root.string() + " (or give its key once it is there)");
  return store::read_artifact(*stored);
}

}  // namespace fj::pipeline
