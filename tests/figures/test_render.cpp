// The render stage on real smoke artifacts, through the executables: the stages run by hand
// into a temporary results folder once for the suite (two samples at mu = 0.01, one at 0.1 and
// 0, shears at fixed phi and at phi_c + dphi, both fits), then manifests written by hand.
// Checks what render promises: the figure files, the data table's rows, the `rendered` events
// and the audit; exit 2 for bad manifests and exit 1 for a failing gnuplot, with no figure
// left; and that every one of the 14 scripts runs on these (tiny, noisy) data.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "common/RunExecutable.h"
#include "common/TempDir.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/artifacts/G0Artifact.h"
#include "pipeline/artifacts/GLinTable.h"
#include "pipeline/artifacts/LinearArtifact.h"
#include "pipeline/files/Manifest.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ScalingArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "report/Rows.h"
#include "store/Artifact.h"
#include "store/StorePaths.h"

namespace fj::figures::test {
namespace {

namespace fs = std::filesystem;
using fj::test_support::quote;
using fj::test_support::TempDir;

using fj::test_support::run;
using fj::test_support::RunResult;

std::string key_of(const std::string& artifact_path) { return fs::path(artifact_path).stem().string(); }

std::string read_bytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A data table as render wrote it (figures/DataTable.h): its columns, and its rows per series
// (one series when the table has none). Read here, not through the writer's code.
struct DatFile {
  std::vector<std::string> columns;
  std::vector<std::string> titles;
  std::vector<std::vector<std::vector<std::string>>> series;  // series -> rows -> cells

  std::size_t col(const std::string& name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - columns.begin());
  }
  std::vector<std::vector<std::string>> rows() const {
    std::vector<std::vector<std::string>> all;
    for (const auto& s : series) all.insert(all.end(), s.begin(), s.end());
    return all;
  }
};

DatFile read_dat(const fs::path& f) {
  DatFile d;
  std::ifstream in(f);
  if (!in) throw std::runtime_error("no table " + f.string());
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::istringstream h(line.substr(1));
      for (std::string c; h >> c;) d.columns.push_back(c);
    } else if (line.front() == '"') {
      d.titles.push_back(line.substr(1, line.size() - 2));
      d.series.emplace_back();
    } else {
      if (d.series.empty()) d.series.emplace_back();
      std::istringstream r(line);
      std::vector<std::string> cells;
      for (std::string c; r >> c;) cells.push_back(c);
      d.series.back().push_back(cells);
    }
  }
  return d;
}

// A cell as a number: "NaN" is NaN; %.17g round-trips, so a stored double comes back bit for bit.
double number(const std::string& cell) { return std::strtod(cell.c_str(), nullptr); }

// Equal bit for bit, or both NaN (a value the artifact does not have).
::testing::AssertionResult same_value(double table, double expected) {
  if ((std::isnan(table) && std::isnan(expected)) || table == expected)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << num(table) << " in the table, " << num(expected)
                                       << " expected";
}

// The smoke artifacts every test renders from, made once.
struct Smoke {
  TempDir dir;
  fs::path root;
  std::string error;  // set when building them failed
  std::map<std::string, std::string> compress, phic;  // "mu/seed" -> key
  std::map<std::string, std::string> linear;          // "0.01/seed" -> key (S4's samples)
  std::map<std::string, double> phi_c;                // "mu/seed" -> phi_c
  std::vector<std::string> fixed_phi;    // mu 0.01 and 0, seed 1, phi 0.86, gamma0 1e-6 and 1e-4
  std::vector<std::string> fig3_shears;  // mu 0.01, seed 1, phi 0.85 and 0.86, gamma0 1e-4
  std::vector<std::string> s4_shears;    // mu 0.01, seeds 1 and 2, phi 0.85 and 0.86, 1e-4
  std::vector<std::string> ladder;       // mu 0.01 and 0.1, seed 1, phi_c + dphi, 4 gamma0
  std::vector<std::string> omega_shears; // mu 0.01, seed 1, phi_c + 0.004, gamma0 1e-4, 2 omega
  std::string scaling, g0;
  std::map<std::string, std::string> phi_text;  // shear key -> its phi, for the checks

  RunResult stage(const char* exe, std::vector<std::string> args) {
    args.insert(args.begin(), {"--params", FJ_SMOKE_PARAMS, "--root", root.string(), "--threads", "1"});
    return run(exe, args, dir.path());
  }
  bool ok(const RunResult& r, const std::string& what) {
    if (r.rc == 0) return true;
    error = what + " exited " + std::to_string(r.rc) + ": " + r.err;
    return false;
  }
  std::string shear(const std::string& comp, const std::string& phi, const std::string& gamma0,
                    std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"--in", comp, "--phi", phi, "--gamma0", gamma0};
    a.insert(a.end(), extra.begin(), extra.end());
    const RunResult r = stage(FJ_SHEAR_EXE, a);
    if (!ok(r, "shear " + phi + " " + gamma0)) return "";
    return key_of(r.path());
  }

  Smoke() {
    root = dir.root();
    for (const char* seed : {"1", "2"}) {
      const RunResult gen = stage(FJ_GENERATE_EXE, {"--seed", seed});
      if (!ok(gen, "generate")) return;
      for (const char* mu : {"0.01", "0.1", "0"}) {
        if (std::string(seed) == "2" && std::string(mu) != "0.01") continue;
        const std::string id = std::string(mu) + "/" + seed;
        const RunResult comp = stage(FJ_COMPRESS_EXE, {"--in", gen.path(), "--mu", mu});
        if (!ok(comp, "compress " + id)) return;
        compress[id] = key_of(comp.path());
        if (std::string(mu) == "0") continue;  // its find_phic is not needed
        const RunResult fp = stage(FJ_FIND_PHIC_EXE, {"--in", comp.path()});
        if (!ok(fp, "find_phic " + id)) return;
        phic[id] = key_of(fp.path());
        phi_c[id] = pipeline::phic_input(store::read_artifact(fp.path())).phi_c;
        if (std::string(mu) != "0.01") continue;
        const RunResult lin = stage(FJ_LINEAR_EXE, {"--in", comp.path()});
        if (!ok(lin, "linear " + id)) return;
        linear[id] = key_of(lin.path());
      }
    }
    for (const char* mu : {"0.01/1", "0/1"})
      for (const char* g : {"1e-6", "1e-4"}) fixed_phi.push_back(shear(compress[mu], "0.86", g));
    for (const char* phi : {"0.85", "0.86"}) {
      fig3_shears.push_back(shear(compress["0.01/1"], phi, "1e-4"));
      s4_shears.push_back(fig3_shears.back());
      s4_shears.push_back(shear(compress["0.01/2"], phi, "1e-4"));
    }
    // The phi_c + dphi ladder of the fits, as tests/stages/test_smoke_chain.cpp.
    for (const char* mu : {"0.01/1", "0.1/1"}) {
      for (double dphi : {0.002, 0.004, 0.008, 0.016})
        for (const char* g : {"1e-7", "2e-7", "5e-7", "1e-4"})
          ladder.push_back(shear(compress[mu], num(phi_c[mu] + dphi), g));
    }
    for (const char* omega : {"1e-2", "2e-2"})
      omega_shears.push_back(shear(compress["0.01/1"], num(phi_c["0.01/1"] + 0.004), "1e-4",
                                   {"--set", std::string("shear.omega=") + omega}));
    if (!error.empty()) return;
    std::vector<std::string> fit_args = {"--in"};
    fit_args.insert(fit_args.end(), ladder.begin(), ladder.end());
    fit_args.push_back("--phic");
    fit_args.push_back(phic["0.01/1"]);
    fit_args.push_back(phic["0.1/1"]);
    const RunResult fs_run = stage(FJ_FIT_SCALING_EXE, fit_args);
    if (!ok(fs_run, "fit_scaling")) return;
    scaling = key_of(fs_run.path());
    const RunResult g0_run = stage(FJ_FIT_G0_DZ_EXE, fit_args);
    if (!ok(g0_run, "fit_g0_dz")) return;
    g0 = key_of(g0_run.path());
  }
};

class Render : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { smoke_ = new Smoke(); }
  static void TearDownTestSuite() {
    delete smoke_;
    smoke_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(smoke_->error.empty()) << smoke_->error; }

  Smoke& s() { return *smoke_; }
  fs::path out_dir() { return s().dir / ("figures-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())); }

  fs::path write_manifest(const pipeline::Manifest& m) {
    const fs::path f = s().dir / ("manifest-" + m.product + ".txt");
    fs::remove(f);
    m.write_if_changed(f);
    return f;
  }
  RunResult render(const fs::path& manifest, const std::string& product,
                   const fs::path& script = {}) {
    const fs::path sc = script.empty() ? fs::path(FJ_FIGURES_DIR) / (product + ".gp") : script;
    return run(FJ_RENDER_EXE,
               {"--manifest", manifest.string(), "--script", sc.string(), "--out-dir",
                out_dir().string(), "--root", s().root.string()},
               s().dir.path());
  }
  pipeline::Manifest fig1_manifest() {
    pipeline::Manifest m;
    m.product = "fig1";
    m.preset = "smoke";
    m.param("phi", 0.86);
    for (const auto& k : s().fixed_phi) m.add("shear", "shear", k);
    return m;
  }
  // No finished-looking figure and no temporary left in the out dir.
  void expect_no_figure(const std::string& product) {
    EXPECT_FALSE(fs::exists(out_dir() / (product + ".png")));
    EXPECT_FALSE(fs::exists(out_dir() / (product + ".pdf")));
    if (!fs::exists(out_dir())) return;
    for (const auto& e : fs::directory_iterator(out_dir()))
      EXPECT_TRUE(e.is_directory()) << "left behind: " << e.path();
  }
  std::vector<nlohmann::json> rendered_events() {
    std::vector<nlohmann::json> ev;
    std::ifstream in(store::log_path(s().root));
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const auto j = nlohmann::json::parse(line);
      if (j.value("type", "") == "rendered") ev.push_back(j);
    }
    return ev;
  }

  // A manifest of every product on the smoke artifacts.
  std::map<std::string, pipeline::Manifest> every_manifest() {
    Smoke& S = s();
    std::map<std::string, pipeline::Manifest> ms;
    auto make = [&](const std::string& product) -> pipeline::Manifest& {
      pipeline::Manifest& m = ms[product];
      m.product = product;
      m.preset = "smoke";
      return m;
    };
    {
      auto& m = make("fig1");
      m = fig1_manifest();
    }
    {
      auto& m = make("fig2");
      m.param("phi", 0.86);
      m.param("gamma0", 1e-6);
      m.add("shear", "shear", S.fixed_phi[0]);  // mu = 0.01, gamma0 = 1e-6
      m.add("shear", "shear", S.fixed_phi[2]);  // mu = 0
    }
    {
      auto& m = make("fig3");
      m.param("mu", 0.01);
      for (const auto& k : S.fig3_shears) m.add("shear", "shear", k);
      m.add("shear", "shear", S.fixed_phi[0]);
      m.add("phic", "find_phic", S.phic["0.01/1"]);
    }
    make("fig4").add("scaling", "fit_scaling", S.scaling);
    make("fig5").add("g0", "fit_g0_dz", S.g0);
    for (const char* p : {"S1", "S2"}) {
      auto& m = make(p);
      m.param("mu", 0.01);
      m.param("gamma0", 1e-4);
      for (const auto& k : S.omega_shears) m.add("shear", "shear", k);
      for (std::size_t k = 3; k < 16; k += 4) m.add("shear", "shear", S.ladder[k]);  // 1e-4 rows
      m.add("phic", "find_phic", S.phic["0.01/1"]);
    }
    {
      auto& m = make("S3");
      m.param("mu", 0.01);
      m.param("phi", 0.86);
      m.add("shear", "shear", S.fixed_phi[0]);
      m.add("shear", "shear", S.fixed_phi[1]);
      m.add("frictionless", "shear", S.fixed_phi[3]);
    }
    {
      auto& m = make("S4");
      m.param("mu", 0.01);
      m.param("gamma0", 1e-4);
      for (const auto& k : S.s4_shears) m.add("shear", "shear", k);
      m.add("phic", "find_phic", S.phic["0.01/1"]);
      m.add("phic", "find_phic", S.phic["0.01/2"]);
      m.add("linear", "linear", S.linear["0.01/1"]);
      m.add("linear", "linear", S.linear["0.01/2"]);
    }
    for (const char* p : {"S5", "S7"}) {
      auto& m = make(p);
      for (const auto& [id, k] : S.phic) m.add("phic", "find_phic", k);
    }
    make("S6").add("g0", "fit_g0_dz", S.g0);
    {  // smoke's own chains only: the cold rule at one t_relax_min, a point per mu
      auto& m = make("protocol");
      for (const auto& [id, k] : S.phic) {
        m.add("phic", "find_phic", k);
        m.add("compress", "compress", S.compress.at(id));
      }
    }
    {
      auto& m = make("S8");
      m.param("mu", 0.01);
      m.param("mu", 0.1);
      m.add("g0", "fit_g0_dz", S.g0);
    }
    return ms;
  }

  static Smoke* smoke_;
};

Smoke* Render::smoke_ = nullptr;

TEST_F(Render, Fig1WritesFiguresTableEventsAndPassesTheAudit) {
  const pipeline::Manifest m = fig1_manifest();
  const std::size_t events_before = rendered_events().size();
  const RunResult r = render(write_manifest(m), "fig1");
  ASSERT_EQ(r.rc, 0) << r.err;

  const fs::path png = out_dir() / "fig1.png", pdf = out_dir() / "fig1.pdf";
  const std::string png_bytes = read_bytes(png), pdf_bytes = read_bytes(pdf);
  ASSERT_GT(png_bytes.size(), 1000u);
  EXPECT_EQ(png_bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  ASSERT_GT(pdf_bytes.size(), 1000u);
  EXPECT_EQ(pdf_bytes.substr(0, 5), "%PDF-");
  EXPECT_NE(r.out.find(png.string()), std::string::npos) << r.out;

  // One row per input shear, with exactly the G of its artifact (the key is the last column).
  std::ifstream table(out_dir() / "data" / "fig1" / "G.dat");
  std::string line;
  ASSERT_TRUE(std::getline(table, line));
  EXPECT_EQ(line, "# gamma0 G G_error G_loss mu phi key");
  std::map<std::string, double> g_of, error_of;
  std::size_t titles = 0;
  while (std::getline(table, line)) {
    if (line.empty()) continue;
    if (line.front() == '"') {
      ++titles;
      continue;
    }
    std::istringstream row(line);
    double gamma0, g, g_loss, mu, phi;
    std::string key, g_error;  // G_error may be NaN, which >> does not read as a double
    ASSERT_TRUE(row >> gamma0 >> g >> g_error >> g_loss >> mu >> phi >> key) << line;
    EXPECT_TRUE(g_of.emplace(key, g).second) << "two rows for " << key;
    error_of[key] = std::strtod(g_error.c_str(), nullptr);
  }
  EXPECT_EQ(titles, 2u);  // mu = 0.01 and mu = 0
  ASSERT_EQ(g_of.size(), s().fixed_phi.size());
  for (const auto& k : s().fixed_phi) {
    const auto f = store::find_artifact(s().root, k);
    ASSERT_TRUE(f);
    const double g = pipeline::shear_input(store::read_artifact(*f)).g;
    ASSERT_TRUE(g_of.count(k)) << k;
    EXPECT_EQ(g_of[k], g) << k;  // bit for bit: %.17g round-trips
    // G_error: the shear's last-cycle change of its per-cycle G (NaN with fewer than 3 cycles)
    const double e = report::last_cycle_change(pipeline::shear_cycle_g(store::read_artifact(*f)));
    if (std::isnan(e))
      EXPECT_TRUE(std::isnan(error_of[k])) << k;
    else
      EXPECT_EQ(error_of[k], e) << k;
  }

  // Two `rendered` events, one per file, each with the manifest's keys.
  const auto ev = rendered_events();
  ASSERT_EQ(ev.size(), events_before + 2);
  std::vector<std::string> figures;
  for (std::size_t e = events_before; e < ev.size(); ++e) {
    figures.push_back(ev[e]["figure"].get<std::string>());
    EXPECT_EQ(ev[e]["input_keys"].get<std::vector<std::string>>(), m.all_keys());
  }
  std::sort(figures.begin(), figures.end());
  EXPECT_NE(figures[0].find("fig1.pdf"), std::string::npos);
  EXPECT_NE(figures[1].find("fig1.png"), std::string::npos);

  const RunResult audit = run(FJ_AUDIT_EXE, {png.string(), "--root", s().root.string()}, s().dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out << audit.err;
  EXPECT_NE(audit.out.find(s().fixed_phi.front()), std::string::npos) << audit.out;
}

// Issue 24: render replaced a user's fig1.pdf, deleted user files under data/fig1/ and replaced
// a device node. It replaces or removes only what it wrote (the ledger data/<product>/.sha256).
TEST_F(Render, NeverReplacesOrRemovesAFileItDidNotWrite) {
  const fs::path manifest = write_manifest(fig1_manifest());
  const fs::path pdf = out_dir() / "fig1.pdf", png = out_dir() / "fig1.png";
  fs::create_directories(out_dir() / "data" / "fig1");
  { std::ofstream(pdf) << "a user's own figure"; }
  const std::size_t events = rendered_events().size();
  const RunResult mine = render(manifest, "fig1");
  EXPECT_EQ(mine.rc, 2) << mine.err;
  EXPECT_NE(mine.err.find(pdf.string() + ": exists and is not a file this tool wrote"),
            std::string::npos) << mine.err;
  EXPECT_EQ(read_bytes(pdf), "a user's own figure");
  EXPECT_FALSE(fs::exists(png)) << "refused before anything was written";
  EXPECT_EQ(rendered_events().size(), events);

  fs::remove(pdf);
  const fs::path notes = out_dir() / "data" / "fig1" / "notes.dat";
  { std::ofstream(notes) << "my notes"; }
  ASSERT_EQ(render(manifest, "fig1").rc, 0);
  const RunResult again = render(manifest, "fig1");  // its own files: replaced
  ASSERT_EQ(again.rc, 0) << again.err;
  EXPECT_EQ(read_bytes(notes), "my notes") << "a file render did not write is not removed";
  EXPECT_NE(again.err.find("left alone: " + notes.string()), std::string::npos) << again.err;

  { std::ofstream(png, std::ios::app) << "edited"; }  // its own file, changed since
  const RunResult edited = render(manifest, "fig1");
  EXPECT_EQ(edited.rc, 2) << edited.err;
  EXPECT_NE(edited.err.find("or it was changed since"), std::string::npos) << edited.err;
  fs::remove(png);
  fs::create_symlink("/dev/null", png);
  const RunResult device = render(manifest, "fig1");
  EXPECT_EQ(device.rc, 2) << device.err;
  EXPECT_NE(device.err.find(png.string() + ": is a symbolic link"), std::string::npos) << device.err;
  EXPECT_TRUE(fs::is_symlink(png));
  fs::remove(png);
}

// Issue 40: two renders of one figure at once (two users, two Slurm jobs on one store) failed
// one side in 6 of 12 trials: each read the ledger before the other wrote it, and then refused
// the other's figure as "not a file this tool wrote". They take turns on the ledger's lock now.
TEST_F(Render, TwoRendersOfOneFigureAtOnceBothSucceed) {
  const fs::path manifest = write_manifest(fig1_manifest());
  std::string cmd = quote(FJ_RENDER_EXE);
  for (const std::string& a : {std::string("--manifest"), manifest.string(), std::string("--script"),
                               (fs::path(FJ_FIGURES_DIR) / "fig1.gp").string(),
                               std::string("--out-dir"), out_dir().string(), std::string("--root"),
                               s().root.string()}) {
    cmd += ' ';
    cmd += quote(a);
  }
  const fs::path err1 = s().dir / "render-1.err", err2 = s().dir / "render-2.err";
  const std::string both = cmd + " >/dev/null 2>" + quote(err1.string()) + " & a=$!; " + cmd +
                           " >/dev/null 2>" + quote(err2.string()) +
                           " & b=$!; wait $a; ra=$?; wait $b; rb=$?; echo $ra $rb";
  const std::size_t events = rendered_events().size();
  constexpr int kTrials = 8;
  for (int trial = 0; trial < kTrials; ++trial) {
    const RunResult r = fj::test_support::run_shell(both);
    EXPECT_EQ(r.out, "0 0\n") << "trial " << trial << ":\n" << read_bytes(err1) << read_bytes(err2);
  }
  EXPECT_EQ(rendered_events().size(), events + 2 * 2 * kTrials) << "pdf and png, by each render";
  EXPECT_TRUE(fs::is_regular_file(out_dir() / "fig1.pdf"));
  const RunResult again = render(manifest, "fig1");  // the last writer's files are its own
  EXPECT_EQ(again.rc, 0) << again.err;
}

TEST_F(Render, MissingKeyExitsTwoAndWritesNoFigure) {
  pipeline::Manifest m = fig1_manifest();
  m.add("shear", "shear", std::string(64, 'a'));
  const RunResult r = render(write_manifest(m), "fig1");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find(std::string(64, 'a')), std::string::npos) << r.err;
  expect_no_figure("fig1");
}

TEST_F(Render, WrongStageInAGroupExitsTwoNamingManifestGroupAndKey) {
  // A find_phic artifact listed (truthfully) in fig1's shear group.
  pipeline::Manifest m = fig1_manifest();
  const std::string bad = s().phic.at("0.01/1");
  m.add("shear", "find_phic", bad);
  const fs::path file = write_manifest(m);
  const RunResult r = render(file, "fig1");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'shear'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
  expect_no_figure("fig1");

  // A compress artifact listed as a shear: the artifact's own stage is checked too.
  pipeline::Manifest lying = fig1_manifest();
  lying.add("shear", "shear", s().compress.at("0.01/1"));
  const RunResult r2 = render(write_manifest(lying), "fig1");
  EXPECT_EQ(r2.rc, 2) << r2.err;
  EXPECT_NE(r2.err.find("compress"), std::string::npos) << r2.err;
  expect_no_figure("fig1");
}

TEST_F(Render, UnknownProductAndUnreadableManifestExitTwo) {
  pipeline::Manifest m = fig1_manifest();
  m.product = "fig9";
  const RunResult r = render(write_manifest(m), "fig1");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("fig9"), std::string::npos) << r.err;
  const fs::path junk = s().dir / "junk.txt";
  std::ofstream(junk) << "not a manifest\n";
  EXPECT_EQ(render(junk, "fig1").rc, 2);
  EXPECT_EQ(render(s().dir / "absent.txt", "fig1").rc, 2);
  expect_no_figure("fig1");
}

// A manifest holds only what its product declares (src/products/): another group, or a group's
// artifacts of another stage than declared, is bad input naming the product and the group.
TEST_F(Render, AGroupTheProductDoesNotDeclareExitsTwoNamingBoth) {
  pipeline::Manifest m = fig1_manifest();
  m.add("frictionless", "shear", s().fixed_phi[3]);  // S3's group, not fig1's
  const RunResult r = render(write_manifest(m), "fig1");
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("product fig1 declares no group 'frictionless'"), std::string::npos) << r.err;
  expect_no_figure("fig1");
  pipeline::Manifest p = fig1_manifest();
  p.param("gamma0", 1e-6);
  const RunResult rp = render(write_manifest(p), "fig1");
  EXPECT_EQ(rp.rc, 2) << rp.err;
  EXPECT_NE(rp.err.find("product fig1 declares no param 'gamma0'"), std::string::npos) << rp.err;
  expect_no_figure("fig1");
}

TEST_F(Render, FailingGnuplotExitsOneAndLeavesNoFigure) {
  const fs::path manifest = write_manifest(fig1_manifest());
  const fs::path syntax = s().dir / "syntax_error.gp";
  std::ofstream(syntax) << "load scriptdir.'/style.gp'\nplot [ this is not gnuplot\n";
  // style.gp is found through scriptdir, the script's folder: copy it next to the script.
  fs::copy_file(fs::path(FJ_FIGURES_DIR) / "style.gp", s().dir / "style.gp",
                fs::copy_options::overwrite_existing);
  const RunResult r = render(manifest, "fig1", syntax);
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("syntax_error.gp"), std::string::npos) << r.err;
  expect_no_figure("fig1");

  // gnuplot killed halfway (it has begun the output file): still no figure.
  const fs::path killed = s().dir / "killed.gp";
  std::ofstream(killed) << "load scriptdir.'/style.gp'\nplot x\nsystem('kill -9 $PPID')\n";
  const RunResult k = render(manifest, "fig1", killed);
  EXPECT_EQ(k.rc, 1) << k.err;
  EXPECT_NE(k.err.find("signal 9"), std::string::npos) << k.err;
  expect_no_figure("fig1");
}

TEST_F(Render, EveryProductRendersOnSmokeArtifacts) {
  const std::map<std::string, pipeline::Manifest> ms = every_manifest();
  ASSERT_EQ(ms.size(), 14u);
  for (const auto& [product, m] : ms) {
    const RunResult r = render(write_manifest(m), product);
    EXPECT_EQ(r.rc, 0) << product << ": " << r.err;
    for (const char* ext : {".png", ".pdf"}) {
      const fs::path f = out_dir() / (product + ext);
      EXPECT_TRUE(fs::is_regular_file(f) && fs::file_size(f) > 1000) << f;
    }
    // Keep the gallery of the test for a person to look at, when asked.
    if (const char* keep = std::getenv("FJ_KEEP_FIGURES"); keep != nullptr && *keep != '\0') {
      fs::create_directories(fs::path(keep) / "data" / product);
      for (const char* ext : {".png", ".pdf"})
        fs::copy_file(out_dir() / (product + ext), fs::path(keep) / (product + ext),
                      fs::copy_options::overwrite_existing);
      fs::copy(out_dir() / "data" / product, fs::path(keep) / "data" / product,
               fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
  }
  // S1's table: phi - phi_c from the sample's own phi_c, one series per offset.
  std::ifstream t(out_dir() / "data" / "S1" / "G.dat");
  std::string text((std::istreambuf_iterator<char>(t)), {});
  EXPECT_NE(text.find("\"φ − φ_c = 4×10^{-3}\""), std::string::npos) << text;
}

// Keys in symbols (issue 21): no series title of any table names a quantity by its identifier or
// writes a number as "1e-2"; and every script, drawn with the svg terminal on these tables, shows
// no enhanced-text markup literally (style.gp's key is enhanced).
TEST_F(Render, EveryKeyIsInSymbols) {
  const std::map<std::string, pipeline::Manifest> ms = every_manifest();
  const std::regex identifier("\\b(mu|phi|phi_c|gamma0|omega|G_loss)\\b|[0-9]e-?[0-9]|φc");
  for (const auto& [product, m] : ms) {
    const RunResult r = render(write_manifest(m), product);
    ASSERT_EQ(r.rc, 0) << product << ": " << r.err;
    const fs::path data = out_dir() / "data" / product;
    for (const auto& e : fs::directory_iterator(data)) {
      if (e.path().extension() != ".dat") continue;
      for (const std::string& title : read_dat(e.path()).titles)
        EXPECT_FALSE(std::regex_search(title, identifier)) << e.path() << ": " << title;
    }
    const fs::path svg = out_dir() / (product + ".svg");
    const RunResult g = run("gnuplot",
                            {"-e", "scriptdir='" + std::string(FJ_FIGURES_DIR) + "'; datadir='" +
                                       data.string() + "'; outfile='" + svg.string() +
                                       "'; terminal='svg'",
                             std::string(FJ_FIGURES_DIR) + "/" + product + ".gp"},
                            s().dir.path());
    ASSERT_EQ(g.rc, 0) << product << ": " << g.err;
    const std::string text = read_bytes(svg);
    for (const char* markup : {"_{", "^{"})
      EXPECT_EQ(text.find(markup), std::string::npos) << product << " prints " << markup;
  }
  // fig1's keys, from its mu (0.01 and 0)
  const DatFile fig1 = read_dat(out_dir() / "data" / "fig1" / "G.dat");
  EXPECT_EQ(fig1.titles, (std::vector<std::string>{"μ = 10^{-2}", "μ = 0 (frictionless)"}));
}

// Fig S4 draws G_static across the onset (issue 21: it showed two dots at the one phi of the
// shears): every saved state of each sample from the last one below its onset (phi_c, or a
// lower first rigid state) through its largest phi, whatever phi the shears are at.
TEST_F(Render, S4DrawsEveryStaticStateAcrossTheOnset) {
  Smoke& S = s();
  pipeline::Manifest m;
  m.product = "S4";
  m.preset = "smoke";
  m.param("mu", 0.01);
  m.param("gamma0", 1e-4);
  m.add("shear", "shear", S.s4_shears[2]);  // phi 0.86 only, seeds 1 and 2
  m.add("shear", "shear", S.s4_shears[3]);
  for (const char* id : {"0.01/1", "0.01/2"}) {
    m.add("phic", "find_phic", S.phic.at(id));
    m.add("linear", "linear", S.linear.at(id));
  }
  const RunResult r = render(write_manifest(m), "S4");
  ASSERT_EQ(r.rc, 0) << r.err;
  const DatFile t = read_dat(out_dir() / "data" / "S4" / "static.dat");
  ASSERT_EQ(t.series.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string id = i == 0 ? "0.01/1" : "0.01/2";
    const auto f = store::find_artifact(S.root, S.linear.at(id));
    ASSERT_TRUE(f);
    const pipeline::LinearInput l = pipeline::linear_input(store::read_artifact(*f));
    double onset = S.phi_c.at(id);
    for (const auto& st : l.states)
      if (st.status == linear::ResponseStatus::kRigid && !st.unjammed_by_rule) {
        onset = std::min(onset, st.phi);
        break;
      }
    std::vector<pipeline::LinearState> expected;
    for (std::size_t k = 0; k < l.states.size(); ++k)
      if (l.states[k].phi >= onset - 1e-9 ||
          (k + 1 < l.states.size() && l.states[k + 1].phi >= onset - 1e-9))
        expected.push_back(l.states[k]);
    const auto& rows = t.series[i];
    ASSERT_EQ(rows.size(), expected.size()) << id;
    ASSERT_GT(rows.size(), 2u) << id << ": more than the state of the shears";
    EXPECT_LT(number(rows.front()[t.col("phi")]), S.phi_c.at(id)) << id << ": starts below phi_c";
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_TRUE(same_value(number(rows[k][t.col("phi")]), expected[k].phi)) << id << " " << k;
      EXPECT_TRUE(same_value(number(rows[k][t.col("G_static")]), expected[k].g)) << id << " " << k;
      EXPECT_EQ(rows[k][t.col("key")], S.linear.at(id));
      EXPECT_EQ(number(rows[k][t.col("unjammed_by_rule")]), expected[k].unjammed_by_rule ? 1 : 0)
          << id << " " << k;
    }
  }
}

// Every product's data tables hold the values of its input artifacts, checked against what the
// artifacts' readers give and against values derived here (phi - phi_c from each sample's own
// find_phic, G_lin - G0, the per-mu statistics), not through the table writers.
TEST_F(Render, EveryTableHoldsTheValuesOfItsArtifacts) {
  Smoke& S = s();
  auto artifact = [&](const std::string& key) {
    const auto f = store::find_artifact(S.root, key);
    if (!f) throw std::runtime_error("no artifact " + key);
    return store::read_artifact(*f);
  };
  auto shear = [&](const std::string& key) { return pipeline::shear_input(artifact(key)); };
  // Each sample's own find_phic (every sample the manifests shear has one).
  std::map<std::string, pipeline::PhicInput> own;
  for (const auto& [id, key] : S.phic) {
    const pipeline::PhicInput p = pipeline::phic_input(artifact(key));
    own[p.sample] = p;
  }
  const std::map<std::string, pipeline::Manifest> ms = every_manifest();
  std::map<std::string, fs::path> dir;
  for (const auto& [product, m] : ms) {
    const RunResult r = render(write_manifest(m), product);
    ASSERT_EQ(r.rc, 0) << product << ": " << r.err;
    dir[product] = out_dir() / "data" / product;
  }
  auto keys_of = [&](const std::string& product, const std::string& group) {
    std::vector<std::string> k;
    for (const auto& in : ms.at(product).inputs)
      if (in.group == group) k.push_back(in.key);
    return k;
  };
  // A table with one row per shear of `group`, found by its key column: each G, G'', phi, mu
  // and gamma0 is the artifact's.
  auto expect_shear_rows = [&](const std::string& product, const std::string& group,
                               const DatFile& t) {
    const std::vector<std::string> keys = keys_of(product, group);
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), keys.size()) << product;
    for (const auto& key : keys) {
      const auto it = std::find_if(rows.begin(), rows.end(),
                                   [&](const auto& r) { return r[t.col("key")] == key; });
      ASSERT_NE(it, rows.end()) << product << ": no row of " << key;
      const pipeline::ShearInput in = shear(key);
      EXPECT_TRUE(same_value(number((*it)[t.col("G")]), in.g)) << product << " " << key;
      EXPECT_TRUE(same_value(number((*it)[t.col("G_loss")]), in.g_loss)) << product << " " << key;
      EXPECT_TRUE(same_value(number((*it)[t.col("phi")]), in.phi)) << product << " " << key;
      EXPECT_TRUE(same_value(number((*it)[t.col("mu")]), in.mu)) << product << " " << key;
      EXPECT_TRUE(same_value(number((*it)[t.col("gamma0")]), in.gamma0)) << product << " " << key;
    }
  };
  // A loop table: per series, the loops of `keys` in that order, point by point.
  auto expect_loops = [&](const std::string& product, const DatFile& t,
                          const std::vector<std::vector<std::string>>& keys_per_series) {
    ASSERT_EQ(t.series.size(), keys_per_series.size()) << product;
    for (std::size_t i = 0; i < t.series.size(); ++i) {
      std::vector<double> strain, stress, gamma0, mu;
      for (const auto& key : keys_per_series[i]) {
        const store::Artifact a = artifact(key);
        const pipeline::ShearLoop loop = pipeline::shear_loop(a);
        const pipeline::ShearInput in = pipeline::shear_input(a);
        strain.insert(strain.end(), loop.strain.begin(), loop.strain.end());
        stress.insert(stress.end(), loop.stress_change.begin(), loop.stress_change.end());
        gamma0.insert(gamma0.end(), loop.strain.size(), in.gamma0);
        mu.insert(mu.end(), loop.strain.size(), in.mu);
      }
      const auto& rows = t.series[i];
      ASSERT_EQ(rows.size(), strain.size()) << product << " series " << i;
      ASSERT_GT(rows.size(), 1u) << product << " series " << i;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        EXPECT_TRUE(same_value(number(rows[k][t.col("strain")]), strain[k])) << product << " " << k;
        EXPECT_TRUE(same_value(number(rows[k][t.col("stress_change")]), stress[k])) << product << " " << k;
        EXPECT_TRUE(same_value(number(rows[k][t.col("gamma0")]), gamma0[k])) << product << " " << k;
        EXPECT_TRUE(same_value(number(rows[k][t.col("mu")]), mu[k])) << product << " " << k;
      }
    }
  };

  // fig2: the loops at gamma0 = 1e-6, mu = 0.01 then mu = 0.
  expect_loops("fig2", read_dat(dir["fig2"] / "loop.dat"), {{S.fixed_phi[0]}, {S.fixed_phi[2]}});

  // fig3: G per shear, one gamma0 per series in ascending phi; phi_c and Z0 of the find_phic.
  {
    const DatFile t = read_dat(dir["fig3"] / "G.dat");
    expect_shear_rows("fig3", "shear", t);
    for (const auto& series : t.series)
      for (std::size_t k = 0; k < series.size(); ++k) {
        EXPECT_EQ(series[k][t.col("gamma0")], series.front()[t.col("gamma0")]);
        if (k > 0) {
          EXPECT_LT(number(series[k - 1][t.col("phi")]), number(series[k][t.col("phi")]));
        }
      }
    const DatFile pc = read_dat(dir["fig3"] / "phic.dat");
    ASSERT_EQ(pc.rows().size(), 1u);
    const pipeline::PhicInput p = pipeline::phic_input(artifact(S.phic.at("0.01/1")));
    EXPECT_TRUE(same_value(number(pc.rows()[0][pc.col("phi_c")]), p.phi_c));
    EXPECT_TRUE(same_value(number(pc.rows()[0][pc.col("Z0")]), p.z0));
    EXPECT_EQ(pc.rows()[0][pc.col("key")], p.key);
  }

  // fig4: every point of the fit, with dphi = phi - (its sample's own phi_c) and G/G_lin = G of
  // its shear over the G_lin of its state (the g_lin table); the fitted parameters as stored.
  {
    const store::Artifact a = artifact(S.scaling);
    const pipeline::ScalingOutput f = pipeline::scaling_output(a);
    const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
    const DatFile t = read_dat(dir["fig4"] / "points.dat");
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), f.rows.size());
    ASSERT_EQ(rows.size(), S.ladder.size());  // every ladder shear has mu > 0
    std::size_t checked = 0;
    for (const auto& key : S.ladder) {
      const pipeline::ShearInput in = shear(key);
      const double sample = static_cast<double>(
          std::find(gl.samples.begin(), gl.samples.end(), in.sample) - gl.samples.begin());
      const auto it = std::find_if(rows.begin(), rows.end(), [&](const auto& r) {
        return number(r[t.col("sample")]) == sample && number(r[t.col("phi")]) == in.phi &&
               number(r[t.col("gamma0")]) == in.gamma0;
      });
      ASSERT_NE(it, rows.end()) << "no point of " << key;
      const auto& r = *it;
      EXPECT_TRUE(same_value(number(r[t.col("mu")]), in.mu)) << key;
      EXPECT_TRUE(same_value(number(r[t.col("dphi")]), in.phi - own.at(in.sample).phi_c)) << key;
      double g_lin = NAN;
      for (const auto& row : gl.rows)
        if (row.sample == sample && row.phi == in.phi) g_lin = row.g_lin;
      EXPECT_TRUE(same_value(number(r[t.col("G_over_G_lin")]), in.g / g_lin)) << key;
      ++checked;
    }
    EXPECT_EQ(checked, S.ladder.size());
    // one colour per mu and one symbol per gamma0: each point's ranks among the distinct values
    std::set<double> mus, g0s;
    for (const auto& r : rows) mus.insert(number(r[t.col("mu")])), g0s.insert(number(r[t.col("gamma0")]));
    auto rank = [](const std::set<double>& v, double x) {
      return static_cast<double>(std::distance(v.begin(), v.find(x)) + 1);
    };
    for (const auto& r : rows) {
      EXPECT_EQ(number(r[t.col("mu_index")]), rank(mus, number(r[t.col("mu")])));
      EXPECT_EQ(number(r[t.col("gamma0_index")]), rank(g0s, number(r[t.col("gamma0")])));
    }
    const DatFile mk = read_dat(dir["fig4"] / "mu_key.dat");
    const DatFile gk = read_dat(dir["fig4"] / "gamma0_key.dat");
    ASSERT_EQ(mk.series.size(), mus.size());
    ASSERT_EQ(gk.series.size(), g0s.size());
    std::size_t k = 0;
    for (double mu : mus) {
      EXPECT_TRUE(same_value(number(mk.series[k][0][mk.col("mu")]), mu));
      EXPECT_EQ(mk.titles[k++].substr(0, 5), "μ = ");
    }
    k = 0;
    for (double g : g0s) {
      EXPECT_TRUE(same_value(number(gk.series[k][0][gk.col("gamma0")]), g));
      EXPECT_EQ(gk.titles[k++].substr(0, 7), "γ_0 = ");
    }
    const DatFile fit = read_dat(dir["fig4"] / "fit.dat");
    const auto fit_rows = fit.rows();
    ASSERT_EQ(fit_rows.size(), 1u);
    const auto& v = fit_rows[0];
    EXPECT_TRUE(same_value(number(v[fit.col("b1")]), f.b1.value));
    EXPECT_TRUE(same_value(number(v[fit.col("b1_error")]), f.b1.error));
    EXPECT_TRUE(same_value(number(v[fit.col("b2")]), f.b2.value));
    EXPECT_TRUE(same_value(number(v[fit.col("b2_error")]), f.b2.error));
    EXPECT_TRUE(same_value(number(v[fit.col("A0")]), f.a0.value));
    EXPECT_TRUE(same_value(number(v[fit.col("A1")]), f.a1.value));
    EXPECT_TRUE(same_value(number(v[fit.col("c")]), f.c.value));
    EXPECT_TRUE(same_value(number(v[fit.col("c_error")]), f.c.error));
    EXPECT_TRUE(same_value(number(v[fit.col("used")]), f.used));
    EXPECT_TRUE(same_value(number(v[fit.col("points")]), f.points));
  }

  // fig5, S6, S8's inset: the per_mu rows of the fit_g0_dz artifact, in order.
  const pipeline::G0Output g0 = pipeline::g0_output(artifact(S.g0));
  ASSERT_FALSE(g0.per_mu.empty());
  {
    const DatFile t = read_dat(dir["fig5"] / "G0.dat");
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), g0.per_mu.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_TRUE(same_value(number(rows[k][t.col("mu")]), g0.per_mu[k].mu));
      EXPECT_TRUE(same_value(number(rows[k][t.col("G0")]), g0.per_mu[k].g0));
      EXPECT_TRUE(same_value(number(rows[k][t.col("G0_error")]), g0.per_mu[k].g0_error));
      EXPECT_TRUE(same_value(number(rows[k][t.col("converged")]), g0.per_mu[k].converged));
      EXPECT_TRUE(same_value(number(rows[k][t.col("states")]), g0.per_mu[k].states));
    }
  }
  {
    // S6: dZ = Z0 - 3, Z0 that of the (one) find_phic of each mu of the fit.
    const DatFile t = read_dat(dir["S6"] / "G0.dat");
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), g0.per_mu.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double mu = g0.per_mu[k].mu;
      EXPECT_TRUE(same_value(number(rows[k][t.col("mu")]), mu));
      const auto p = std::find_if(own.begin(), own.end(), [&](const auto& o) {
        return o.second.mu == mu && (o.first == S.compress.at("0.01/1") ||
                                     o.first == S.compress.at("0.1/1"));
      });
      ASSERT_NE(p, own.end()) << mu;
      EXPECT_TRUE(same_value(number(rows[k][t.col("dZ")]), p->second.z0 - 3.0)) << mu;
      EXPECT_TRUE(same_value(number(rows[k][t.col("G0")]), g0.per_mu[k].g0));
      EXPECT_TRUE(same_value(number(rows[k][t.col("G0_error")]), g0.per_mu[k].g0_error));
      EXPECT_TRUE(same_value(number(rows[k][t.col("in_line")]), g0.per_mu[k].in_line));
    }
    const DatFile line = read_dat(dir["S6"] / "line.dat");
    ASSERT_EQ(line.rows().size(), 1u);
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("slope")]), g0.line.slope));
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("slope_error")]), g0.line.slope_error));
    // The line with its intercept, the one the report judges (issue 21).
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("intercept")]), g0.line.intercept));
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("intercept_error")]), g0.line.intercept_error));
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("r_squared")]), g0.line.r_squared));
    EXPECT_TRUE(same_value(number(line.rows()[0][line.col("n")]), static_cast<double>(g0.line.n)));
  }
  {
    // S8: per listed mu every state of the g_lin table, dphi = phi - its own phi_c and
    // dG = G_lin - G0 of its mu.
    const store::Artifact a = artifact(S.g0);
    const pipeline::GLinTable gl = pipeline::g_lin_table_of(a);
    const DatFile t = read_dat(dir["S8"] / "dG.dat");
    ASSERT_EQ(t.series.size(), 2u);
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), gl.rows.size());
    for (const auto& r : rows) {
      const double mu = number(r[t.col("mu")]), phi = number(r[t.col("phi")]);
      const std::string& sample = gl.samples.at(static_cast<std::size_t>(number(r[t.col("sample")])));
      double g_lin = NAN, g0_of_mu = NAN;
      for (const auto& row : gl.rows)
        if (gl.samples.at(static_cast<std::size_t>(row.sample)) == sample && row.phi == phi)
          g_lin = row.g_lin;
      for (const auto& m : g0.per_mu)
        if (m.mu == mu && m.converged == 1.0) g0_of_mu = m.g0;
      EXPECT_TRUE(same_value(number(r[t.col("dphi")]), phi - own.at(sample).phi_c)) << phi;
      EXPECT_TRUE(same_value(number(r[t.col("G_lin")]), g_lin)) << phi;
      EXPECT_TRUE(same_value(number(r[t.col("G0")]), g0_of_mu)) << phi;
      EXPECT_TRUE(same_value(number(r[t.col("dG")]), g_lin - g0_of_mu)) << phi;
    }
    const DatFile inset = read_dat(dir["S8"] / "a.dat");
    ASSERT_EQ(inset.rows().size(), g0.per_mu.size());
    for (std::size_t k = 0; k < g0.per_mu.size(); ++k) {
      EXPECT_TRUE(same_value(number(inset.rows()[k][inset.col("a")]), g0.per_mu[k].a));
      EXPECT_TRUE(same_value(number(inset.rows()[k][inset.col("a_error")]), g0.per_mu[k].a_error));
    }
  }

  // S1, S2: G and G'' per shear at its recorded omega, dphi = phi - its sample's own phi_c.
  for (const char* product : {"S1", "S2"}) {
    const DatFile t = read_dat(dir[product] / "G.dat");
    expect_shear_rows(product, "shear", t);
    for (const auto& r : t.rows()) {
      const pipeline::ShearInput in = shear(r[t.col("key")]);
      const double phi_c = own.at(in.sample).phi_c;
      EXPECT_TRUE(same_value(number(r[t.col("omega")]), in.omega)) << product;
      EXPECT_TRUE(same_value(number(r[t.col("dphi")]), in.phi - phi_c)) << product;
      EXPECT_NEAR(number(r[t.col("phi_c")]), phi_c, 1e-15) << product;  // phi - (phi - phi_c)
    }
    // No linear group: one empty (NaN) static series per offset.
    const DatFile st = read_dat(dir[product] / "static.dat");
    EXPECT_EQ(st.series.size(), t.series.size()) << product;
  }

  // S3: the loops at mu = 0.01, gamma0 descending; the frictionless one.
  expect_loops("S3", read_dat(dir["S3"] / "loop.dat"), {{S.fixed_phi[1]}, {S.fixed_phi[0]}});
  expect_loops("S3", read_dat(dir["S3"] / "frictionless.dat"), {{S.fixed_phi[3]}});

  // S4: G per shear, a series per sample; each sample's own phi_c and Z0.
  {
    const DatFile t = read_dat(dir["S4"] / "G.dat");
    expect_shear_rows("S4", "shear", t);
    const std::vector<std::string> samples = {S.compress.at("0.01/1"), S.compress.at("0.01/2")};
    for (const auto& r : t.rows())
      EXPECT_EQ(samples.at(static_cast<std::size_t>(number(r[t.col("sample")])) - 1),
                shear(r[t.col("key")]).sample);
    const DatFile pc = read_dat(dir["S4"] / "phic.dat");
    ASSERT_EQ(pc.rows().size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_TRUE(same_value(number(pc.rows()[i][pc.col("phi_c")]), own.at(samples[i]).phi_c));
      EXPECT_TRUE(same_value(number(pc.rows()[i][pc.col("Z0")]), own.at(samples[i]).z0));
      EXPECT_EQ(pc.rows()[i][pc.col("key")], own.at(samples[i]).key);
    }
  }

  // S5, S7: per mu the mean, min, max and standard error over the find_phic artifacts, computed
  // here; and every sample's value.
  for (const auto& [product, name] : std::vector<std::pair<std::string, std::string>>{
           {"S5", "phi_c"}, {"S7", "Z0"}}) {
    std::map<double, std::vector<double>> by_mu;
    for (const auto& [sample, p] : own) by_mu[p.mu].push_back(name == "phi_c" ? p.phi_c : p.z0);
    const DatFile t = read_dat(dir[product] / (name + ".dat"));
    const auto rows = t.rows();
    ASSERT_EQ(rows.size(), by_mu.size()) << product;
    std::size_t k = 0;
    for (const auto& [mu, v] : by_mu) {
      const double n = static_cast<double>(v.size());
      double sum = 0.0;
      for (double x : v) sum += x;
      const double mean = sum / n;
      double ss = 0.0;
      for (double x : v) ss += (x - mean) * (x - mean);
      const auto& r = rows[k++];
      EXPECT_TRUE(same_value(number(r[t.col("mu")]), mu)) << product;
      EXPECT_NEAR(number(r[t.col("mean")]), mean, 1e-15 * std::fabs(mean)) << product << " " << mu;
      EXPECT_TRUE(same_value(number(r[t.col("min")]), *std::min_element(v.begin(), v.end())));
      EXPECT_TRUE(same_value(number(r[t.col("max")]), *std::max_element(v.begin(), v.end())));
      EXPECT_TRUE(same_value(number(r[t.col("samples")]), n)) << product;
      if (v.size() > 1)
        EXPECT_NEAR(number(r[t.col("std_error")]), std::sqrt(ss / (n - 1.0) / n), 1e-12 * mean);
      else
        EXPECT_TRUE(std::isnan(number(r[t.col("std_error")]))) << product;
    }
    const DatFile each = read_dat(dir[product] / "samples.dat");
    ASSERT_EQ(each.rows().size(), own.size()) << product;
    for (const auto& r : each.rows()) {
      const auto p = std::find_if(own.begin(), own.end(),
                                  [&](const auto& o) { return o.second.key == r[each.col("key")]; });
      ASSERT_NE(p, own.end()) << product;
      EXPECT_TRUE(same_value(number(r[each.col(name)]),
                             name == "phi_c" ? p->second.phi_c : p->second.z0)) << product;
      EXPECT_TRUE(same_value(number(r[each.col("mu")]), p->second.mu)) << product;
    }
  }

  // protocol: per find_phic its phi_c and the mean relax_time of its compression's saved states
  // in [phi_c - 0.005, phi_c) (every state below phi_c when none is there), computed here from
  // the index; one point per mu (smoke's one rule), its mean over the samples.
  {
    const DatFile each = read_dat(dir["protocol"] / "samples.dat");
    ASSERT_EQ(each.rows().size(), own.size());
    std::map<double, std::vector<double>> relax_of_mu, phi_c_of_mu;
    for (const auto& r : each.rows()) {
      const auto p = std::find_if(own.begin(), own.end(),
                                  [&](const auto& o) { return o.second.key == r[each.col("key")]; });
      ASSERT_NE(p, own.end());
      const pipeline::PhicInput& f = p->second;
      EXPECT_EQ(r[each.col("compress")], f.sample);
      const pipeline::CompressInput c = pipeline::compress_input(artifact(f.sample));
      double near = 0, below = 0;
      std::size_t n_near = 0, n_below = 0;
      for (const auto& row : c.index) {
        if (row.phi >= f.phi_c - 1e-9) continue;
        below += row.relax_time, ++n_below;
        if (row.phi >= f.phi_c - 0.005 - 1e-9) near += row.relax_time, ++n_near;
      }
      ASSERT_GT(n_below, 0u) << "smoke's phi_c is above its first saved state";
      const double relax = n_near > 0 ? near / n_near : below / n_below;
      EXPECT_GT(relax, 0.0);
      EXPECT_NEAR(number(r[each.col("relax_per_step")]), relax, 1e-12 * relax) << f.key;
      EXPECT_TRUE(same_value(number(r[each.col("phi_c")]), f.phi_c));
      EXPECT_TRUE(same_value(number(r[each.col("family")]), 0.0)) << "smoke is the cold rule";
      EXPECT_TRUE(same_value(number(r[each.col("t_relax_min")]), c.t_relax_min));
      relax_of_mu[f.mu].push_back(relax);
      phi_c_of_mu[f.mu].push_back(f.phi_c);
    }
    const DatFile t = read_dat(dir["protocol"] / "protocol.dat");
    ASSERT_EQ(t.series.size(), relax_of_mu.size());
    std::size_t k = 0;
    for (const auto& [mu, relax] : relax_of_mu) {
      ASSERT_EQ(t.series[k].size(), 1u) << mu;
      const auto& r = t.series[k][0];
      EXPECT_EQ(t.titles[k], mu == 0.01 ? "μ = 10^{-2}" : "μ = 0.1");
      double sum = 0;
      for (double x : relax) sum += x;
      EXPECT_NEAR(number(r[t.col("relax_per_step")]), sum / relax.size(), 1e-12 * sum) << mu;
      const auto& pc = phi_c_of_mu.at(mu);
      double pc_sum = 0;
      for (double x : pc) pc_sum += x;
      EXPECT_NEAR(number(r[t.col("phi_c")]), pc_sum / pc.size(), 1e-15) << mu;
      EXPECT_TRUE(same_value(number(r[t.col("samples")]), static_cast<double>(pc.size())));
      if (pc.size() == 2) {
        EXPECT_NEAR(number(r[t.col("phi_c_spread")]), std::fabs(pc[0] - pc[1]) / std::sqrt(2.0), 1e-15);
      }
      EXPECT_TRUE(same_value(number(r[t.col("mu_index")]), static_cast<double>(k + 1)));
      ++k;
    }
  }
}

}  // namespace
}  // namespace fj::figures::test
