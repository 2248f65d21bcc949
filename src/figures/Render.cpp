#include "figures/Render.h"

#include <unistd.h>

#include <set>
#include <system_error>

#include "figures/FigureInputs.h"
#include "figures/Gnuplot.h"
#include "pipeline/files/Manifest.h"
#include "pipeline/paths/PlainPath.h"
#include "pipeline/files/ProductFiles.h"
#include "pipeline/cli/InputError.h"
#include "store/AtomicFile.h"
#include "store/StageRun.h"

namespace fj::figures {

namespace fs = std::filesystem;

namespace {

void require_plain(const fs::path& p, const char* what) {
  if (!pipeline::is_plain_path(p))
    throw pipeline::InputError(std::string(what) + " '" + p.string() +
                               "' is not a plain path [A-Za-z0-9_./-]");
}

// Removes the temporaries of this render whatever happens, unless released.
struct Temporaries {
  std::vector<fs::path> files;
  ~Temporaries() {
    std::error_code ec;
    for (const auto& f : files) fs::remove(f, ec);
  }
};

}  // namespace

RenderResult render(const RenderOptions& o, const TablesFor& tables_for) {
  require_plain(o.script, "--script");
  require_plain(o.out_dir, "--out-dir");
  if (!fs::is_regular_file(o.script))
    throw pipeline::InputError("no gnuplot script " + o.script.string());
  pipeline::Manifest manifest;
  try {
    manifest = pipeline::Manifest::read(o.manifest);
  } catch (const std::exception& e) {
    throw pipeline::InputError(std::string("unreadable manifest: ") + e.what());
  }
  // What the product declares is checked before its artifacts are read.
  const TableBuilder tables_of = tables_for(manifest, o.manifest.string());
  const FigureInputs inputs(o.root, manifest, o.manifest.string());
  const std::vector<DataTable> tables = tables_of(inputs);

  RenderResult result;
  // Only files this render wrote before are replaced or removed (pipeline/files/ProductFiles.h):
  // everything is checked before anything is written.
  const fs::path datadir = o.out_dir / "data" / manifest.product;
  fs::create_directories(datadir);
  pipeline::ProductFiles products(datadir / ".sha256");
  for (const char* terminal : {"pdf", "png"})
    products.check_writable(o.out_dir / (manifest.product + "." + terminal), "--out-dir");
  for (const DataTable& t : tables) products.check_writable(datadir / (t.name() + ".dat"), "--out-dir");
  std::set<fs::path> written;
  for (const DataTable& t : tables) {
    const fs::path file = datadir / (t.name() + ".dat");
    products.write(file, t.text(), "--out-dir");
    written.insert(file);
    result.tables.push_back(file);
  }
  // Stale tables of an earlier render (a series no longer there) would mislead a reader; a file
  // this render did not write is left alone.
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(datadir))
    if (entry.path().extension() == ".dat" && !written.count(entry.path()))
      stale.push_back(entry.path());
  for (const auto& f : stale)
    if (!products.remove_if_owned(f))
      result.warnings += "left alone: " + f.string() + " (not a table this render wrote)\n";

  Temporaries tmp;
  const std::string stem = manifest.product + ".tmp-" + std::to_string(getpid());
  for (const char* terminal : {"pdf", "png"}) {
    const fs::path out = o.out_dir / (stem + "." + terminal);
    tmp.files.push_back(out);
    fs::remove(out);
    result.warnings += run_gnuplot({o.script, datadir, out, terminal});
    if (!fs::is_regular_file(out) || fs::file_size(out) == 0)
      throw GnuplotError("gnuplot " + o.script.string() + " exited 0 but wrote no " + terminal +
                         " (does the script set output to outfile?)");
  }
  for (const auto& t : tmp.files) {
    const fs::path figure = o.out_dir / (manifest.product + t.extension().string());
    products.install(t, figure, "--out-dir");
    result.figures.push_back(figure);
  }
  tmp.files.clear();
  // The audit walks from a figure to its inputs through these events.
  for (const auto& f : result.figures) store::record_rendered(o.root, f, manifest.all_keys());
  return result;
}

}  // namespace fj::figures
