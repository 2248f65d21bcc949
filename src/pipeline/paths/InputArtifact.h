#pragma once
// How a stage, a fit, render or report opens an artifact it was given. Apart from StageCli.h, so
// that the readers need not include the command line (CLI11) and the engine.

#include <filesystem>
#include <string>

#include "store/Artifact.h"

namespace fj::pipeline {

// An input artifact named by its file or by its key (looked up in the store); verified. A file
// outside <root>/store is refused (InputError) unless the store holds its key, whose artifact is
// then used: an artifact made from it must be auditable. `to_the_store` = false (convert
// to-lammps, which writes nothing into the store) reads any file.
store::Artifact read_input(const std::filesystem::path& root, const std::string& path_or_key,
                           bool to_the_store = true);

}  // namespace fj::pipeline
