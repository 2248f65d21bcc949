// report: our numbers beside the paper's, one row per claim of SPEC §6 and per number the paper
// quotes, each with a verdict (src/report/, docs/report.md). Reads a report manifest (written by
// `plan`), verifies every input artifact, writes Markdown atomically and records a `rendered`
// event so that `audit <report.md>` walks back to the inputs. What it read goes out as text
// tables (--tables-dir, report/ReportTables.h) and the Markdown is rendered from those tables
// read back, so that `report --from-tables` gives the same page from a gallery alone.
//
//   build/bin/report --manifest results/<preset>/manifests/report.txt --out results/<preset>/report.md \
//                    [--tables-dir figures/<preset>/data/report]
//   build/bin/report --from-tables figures/gallery/data/report --out /tmp/report.md

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "pipeline/cli/StageCli.h"
#include "pipeline/files/Manifest.h"
#include "pipeline/files/ProductFiles.h"
#include "products/Registry.h"
#include "products/ReportReader.h"
#include "report/Report.h"
#include "report/ReportTables.h"
#include "store/StageRun.h"

using namespace fj;

namespace {

// The report's tables read from a folder (--from-tables): every table report::to_tables writes.
report::ReportTables read_tables(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir))
    throw pipeline::InputError("--from-tables " + dir.string() + " is not a folder");
  report::ReportTables tables;
  for (const std::string& name : report::table_names()) {
    const std::filesystem::path file = dir / (name + ".tsv");
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw pipeline::InputError("--from-tables " + dir.string() + ": no table " + file.filename().string() +
                                 " (a gallery rendered before its report tables: render it again)");
    std::ostringstream s;
    s << in.rdbuf();
    tables[name] = s.str();
  }
  return tables;
}

// The Markdown of the report, from its tables read back: what --from-tables gives from them.
std::string text_of(const report::ReportTables& tables) {
  try {
    report::ReportInput in = report::from_tables(tables);
    in.data.sources = products::report_sources();  // the groups' names, for the rows' "how"
    return report::report_text(in);
  } catch (const report::TableError& e) {
    throw pipeline::InputError(e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string read_groups = products::report_groups_read();
  CLI::App app{
      "report: the paper's claims (SPEC §6) and numbers beside ours, with verdicts (reproduced, "
      "deviates, not resolved at this size; rules in docs/report.md). Reads a report manifest "
      "(its sections read the groups " + read_groups + " and the params their products route "
      "to them; every other group a product declares, src/products/, is verified), "
      "verifies every input artifact, writes the Markdown to --out atomically and records a "
      "`rendered` event; with --tables-dir, also what it read as text tables (<table>.tsv), "
      "from which --from-tables renders the same Markdown without the store (a gallery's "
      "report under today's rules). Exit 0 ok, 1 runtime failure, 2 bad manifest, missing "
      "artifact, a group or param the report does not declare, a group holding the wrong stage, "
      "or a table that is missing or not of today's layout.",
      "report"};
  std::string manifest_file, out, tables_dir, from_tables;
  std::string root = "results";
  auto* manifest_option =
      app.add_option("--manifest", manifest_file, "the report manifest (plan writes it)");
  app.add_option("--out", out, "the Markdown file to write")->required();
  app.add_option("--root", root, "results folder holding the store and the event log")->capture_default_str();
  auto* tables_option = app.add_option(
      "--tables-dir", tables_dir, "also write what the report read as text tables into this folder");
  auto* from_option = app.add_option(
      "--from-tables", from_tables,
      "render from the tables of this folder (a gallery's data/report) instead of a manifest: "
      "no store is read and no event recorded");
  from_option->excludes(manifest_option)->excludes(tables_option);
  manifest_option->excludes(from_option);

  return pipeline::stage_main(app, argc, argv, [&] {
    // Never over a file report did not write (a params file, an artifact, a device): checked
    // first, before the work, and again when written.
    pipeline::ProductFiles products = pipeline::ProductFiles::beside(out);
    products.check_writable(out, "--out");
    if (!from_tables.empty()) {
      products.write(out, text_of(read_tables(from_tables)), "--out");
      std::cout << out << "\n";
      return 0;
    }
    if (manifest_file.empty()) throw pipeline::InputError("--manifest or --from-tables is required");
    std::optional<pipeline::ProductFiles> table_files;
    if (!tables_dir.empty()) {
      std::filesystem::create_directories(tables_dir);
      table_files.emplace(std::filesystem::path(tables_dir) / ".sha256");
      for (const std::string& name : report::table_names())
        table_files->check_writable(std::filesystem::path(tables_dir) / (name + ".tsv"), "--tables-dir");
    }
    pipeline::Manifest m;
    try {
      m = pipeline::Manifest::read(manifest_file);
    } catch (const std::exception& e) {
      throw pipeline::InputError(std::string("bad manifest: ") + e.what());
    }
    // Every input verified before anything is written: a bad input writes nothing.
    products::ReportRead read = products::read_report_input(root, m, manifest_file);
    if (!read.unused_groups.empty()) {
      std::string unused;
      for (const auto& g : read.unused_groups) unused += (unused.empty() ? "" : ", ") + g;
      std::cerr << "report: verified, not used by any claim: " << unused << "\n";
    }
    // Rendered from the tables read back, so that the tables hold all the page rests on.
    const report::ReportTables tables = report::to_tables(read.input);
    const std::string text = text_of(tables);
    if (table_files)
      for (const auto& [name, table] : tables)
        table_files->write(std::filesystem::path(tables_dir) / (name + ".tsv"), table, "--tables-dir");
    products.write(out, text, "--out");
    store::record_rendered(root, out, m.all_keys());
    std::cout << out << "\n";
    return 0;
  });
}
