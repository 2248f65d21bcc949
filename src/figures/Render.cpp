#include "figures/Render.h"

#include <unistd.h>

#include <set>
#include <system_error>

#include "figures/FigureInputs.h"
#include "figures/FigureTables.h"
#include "figures/Gnuplot.h"
#include "pipeline/Manifest.h"
#include "pipeline/StageCli.h"
#include "store/AtomicFile.h"
#include "store/StageRun.h"

namespace fj::figures {

namespace fs = std::filesystem;

namespace {

void require_plain(const fs::path& p, const char* what) {
  if (!is_plain_path(p.string()))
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

RenderResult render(const RenderOptions& o) {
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
  const FigureInputs inputs(o.root, manifest, o.manifest.string());
  const std::vector<DataTable> tables = figure_tables(inputs);

  RenderResult result;
  // Stale tables of an earlier render (a series no longer there) would mislead a reader.
  const fs::path datadir = o.out_dir / "data" / manifest.product;
  fs::create_directories(datadir);
  std::set<fs::path> written;
  for (const DataTable& t : tables) {
    const fs::path file = datadir / (t.name() + ".dat");
    store::write_file_atomically(file, t.text());
    written.insert(file);
    result.tables.push_back(file);
  }
  for (const auto& entry : fs::directory_iterator(datadir))
    if (entry.path().extension() == ".dat" && !written.count(entry.path()))
      fs::remove(entry.path());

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
    const fs::path final_name = o.out_dir / (manifest.product + t.extension().string());
    store::fsync_path(t);
    fs::rename(t, final_name);
    result.figures.push_back(final_name);
  }
  tmp.files.clear();
  // The audit walks from a figure to its inputs through these events.
  for (const auto& f : result.figures) store::record_rendered(o.root, f, manifest.all_keys());
  return result;
}

}  // namespace fj::figures
