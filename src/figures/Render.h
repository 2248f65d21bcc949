#pragma once
// Rendering one product: its manifest's artifacts -> data tables under
// <out-dir>/data/<product>/ -> gnuplot -> <out-dir>/<product>.pdf and .png, each written under a
// temporary name and renamed only when both exist -> one `rendered` event per figure file.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "figures/TableBuilder.h"
#include "pipeline/files/Manifest.h"

namespace fj::figures {

struct RenderOptions {
  std::filesystem::path manifest;
  std::filesystem::path script;
  std::filesystem::path out_dir;
  std::filesystem::path root = "results";
};

struct RenderResult {
  std::vector<std::filesystem::path> figures;  // the pdf, then the png
  std::vector<std::filesystem::path> tables;
  std::string warnings;  // gnuplot's stderr of runs that succeeded; stale files left alone
};

// The table builder of a manifest's product, the manifest checked against the product's
// declaration first (InputError for an unknown product or an undeclared group). The stage
// passes products::tables_for (src/products/ManifestCheck.h): the registry sits above figures/.
using TablesFor =
    std::function<TableBuilder(const pipeline::Manifest& manifest, const std::string& manifest_name)>;

// InputError (exit 2) for bad input (the manifest, its artifacts, a path that is not plain, a
// missing script); GnuplotError / std::runtime_error (exit 1) when gnuplot fails, which leaves
// no figure file of this render behind.
RenderResult render(const RenderOptions& options, const TablesFor& tables_for);

}  // namespace fj::figures
