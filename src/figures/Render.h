#pragma once
// Rendering one product: its manifest's artifacts -> data tables under
// <out-dir>/data/<product>/ -> gnuplot -> <out-dir>/<product>.pdf and .png, each written under a
// temporary name and renamed only when both exist -> one `rendered` event per figure file.

#include <filesystem>
#include <string>
#include <vector>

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

// InputError (exit 2) for bad input (the manifest, its artifacts, a path that is not plain, a
// missing script); GnuplotError / std::runtime_error (exit 1) when gnuplot fails, which leaves
// no figure file of this render behind.
RenderResult render(const RenderOptions& options);

}  // namespace fj::figures
