// The report stage end to end on real smoke artifacts, made by running the stages by hand:
// generate -> compress (mu = 0, 0.01; and mu = 0.01 at another t_relax_min) -> find_phic ->
// shears for Fig 1, 2, 3 -> fit_scaling; then a report manifest by hand, the report, its
// `rendered` event and its audit; and a manifest with a missing key (exit 2, nothing written).

#include <regex>
#include <sstream>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "../stages/StageTestUtil.h"
#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/files/Manifest.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/RelaxationPerStep.h"
#include "report/Verdict.h"
#include "store/Artifact.h"

namespace fj::stages::test {
namespace {

std::string key_of(const std::string& path) { return fs::path(path).stem().string(); }

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The columns of a claims-table row: claim, paper, ours, verdict, differences.
std::vector<std::string> columns_of(const std::string& row) {
  std::vector<std::string> cols;
  std::size_t start = row.find('|') + 1;
  for (std::size_t bar; (bar = row.find(" | ", start)) != std::string::npos; start = bar + 3)
    cols.push_back(row.substr(start, bar - start));
  cols.push_back(row.substr(start, row.rfind(" |") - start));
  for (std::string& c : cols)
    while (!c.empty() && c.front() == ' ') c.erase(c.begin());
  return cols;
}

std::string verdict_of(const std::string& md, const std::string& row_start) {
  const std::size_t at = md.find(row_start);
  if (at == std::string::npos) return "(no row " + row_start + ")";
  const std::vector<std::string> cols = columns_of(md.substr(at, md.find('\n', at) - at));
  return cols.size() >= 4 ? cols[3] : "(short row)";
}

// Every "reproduced" and "deviates" of the claims table, checked against its own row by a rule
// written here: reproduced needs ours +- 2 sigma inside the paper's band, deviates needs it
// outside (the report's Student-t interval is at least that wide, so both must hold).
void expect_verdicts_follow_from_the_numbers(const std::string& md) {
  const std::regex pm(R"((-?[0-9][0-9.eE+-]*) ± ([0-9][0-9.eE+-]*))");
  const std::regex read_as(R"(read as (-?[0-9][0-9.eE+-]*) ± ([0-9][0-9.eE+-]*))");
  const std::regex above(R"(^> (-?[0-9][0-9.eE+-]*))");
  std::istringstream lines(md);
  std::size_t judged = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| [", 0) != 0) continue;
    const std::vector<std::string> c = columns_of(line);
    if (c.size() < 4) continue;
    const bool reproduced = c[3].rfind("reproduced", 0) == 0, deviates = c[3].rfind("deviates", 0) == 0;
    if (!reproduced && !deviates) continue;
    std::smatch ours, paper;
    ASSERT_TRUE(std::regex_search(c[2], ours, pm)) << line;
    const double v = std::stod(ours[1]), e = std::stod(ours[2]);
    double lo = -INFINITY, hi = INFINITY;
    if (std::regex_search(c[1], paper, above)) {
      lo = std::stod(paper[1]);
    } else {
      ASSERT_TRUE(std::regex_search(c[1], paper, read_as) || std::regex_search(c[1], paper, pm)) << line;
      lo = std::stod(paper[1]) - std::stod(paper[2]), hi = std::stod(paper[1]) + std::stod(paper[2]);
    }
    if (reproduced) {
      EXPECT_TRUE(v - 2 * e >= lo && v + 2 * e <= hi) << line;
    } else {
      EXPECT_TRUE(v + 2 * e < lo || v - 2 * e > hi) << line;
    }
    ++judged;
  }
  EXPECT_GE(judged, 2u) << "the smoke report decides at least two claims";
}

TEST(ReportStage, RealSmokeArtifactsGiveARowPerClaimAndAnAuditableReport) {
  TempDir dir;
  const fs::path root = dir.root();
  const RunResult gen = stage(FJ_GENERATE_EXE, root, {"--seed", "1"});
  ASSERT_EQ(gen.rc, 0) << gen.err;
  const RunResult c0 = stage(FJ_COMPRESS_EXE, root, {"--in", gen.path(), "--mu", "0"});
  const RunResult c1 = stage(FJ_COMPRESS_EXE, root, {"--in", gen.path(), "--mu", "0.01"});
  const RunResult c2 = stage(FJ_COMPRESS_EXE, root,
                             {"--in", gen.path(), "--mu", "0.01", "--set", "relax.t_relax_min=10"});
  ASSERT_EQ(c0.rc, 0) << c0.err;
  ASSERT_EQ(c1.rc, 0) << c1.err;
  ASSERT_EQ(c2.rc, 0) << c2.err;
  const RunResult f1 = stage(FJ_FIND_PHIC_EXE, root, {"--in", c1.path()});
  const RunResult f2 = stage(FJ_FIND_PHIC_EXE, root, {"--in", c2.path()});
  ASSERT_EQ(f1.rc, 0) << f1.err;
  ASSERT_EQ(f2.rc, 0) << f2.err;

  pipeline::Manifest m;
  m.product = "report";
  m.preset = "smoke";
  m.param("fig1.phi", 0.86);
  m.param("fig3.mu", 0.01);
  for (const auto* c : {&c0, &c1})
    for (const char* g : {"1e-6", "1e-4"}) {
      // Three cycles: the error of G is the change over the last, never against the start-up.
      const RunResult s = stage(FJ_SHEAR_EXE, root, {"--in", c->path(), "--phi", "0.86", "--gamma0", g,
                                                     "--set", "shear.cycles=3"});
      ASSERT_EQ(s.rc, 0) << s.err;
      m.add("fig1.shear", "shear", key_of(s.path()));
      if (std::string(g) == "1e-6") m.add("fig2.shear", "shear", key_of(s.path()));
    }
  const double phi_c = pipeline::phic_input(store::read_artifact(f1.path())).phi_c;
  const auto grid = pipeline::compress_input(store::read_artifact(c1.path())).phis();
  std::vector<std::string> fit_in = {"--in"};
  for (double dphi : {0.002, 0.004, 0.008, 0.016}) {
    const auto it = std::find_if(grid.begin(), grid.end(), [&](double p) { return std::fabs(p - phi_c - dphi) < 1e-9; });
    if (it == grid.end()) continue;
    for (const char* g : {"1e-7", "2e-7", "5e-7", "1e-4"}) {
      const RunResult s = stage(FJ_SHEAR_EXE, root, {"--in", c1.path(), "--phi", text(*it), "--gamma0", g});
      ASSERT_EQ(s.rc, 0) << s.err;
      m.add("fig3.shear", "shear", key_of(s.path()));
      fit_in.push_back(s.path());
    }
  }
  fit_in.insert(fit_in.end(), {"--phic", f1.path()});
  const RunResult fs_run = stage(FJ_FIT_SCALING_EXE, root, fit_in);
  ASSERT_EQ(fs_run.rc, 0) << fs_run.err;
  m.add("fig3.phic", "find_phic", key_of(f1.path()));
  m.add("fig4.scaling", "fit_scaling", key_of(fs_run.path()));
  m.add("S5.phic", "find_phic", key_of(f1.path()));
  m.add("trelax.phic", "find_phic", key_of(f2.path()));
  // The protocol table at another N (report.t_relax_N): a row of its own, and not the N the
  // claims and the header name.
  const std::vector<std::string> n32 = {"--set", "generate.N=32"};
  auto with32 = [&](std::vector<std::string> args) {
    args.insert(args.end(), n32.begin(), n32.end());
    return args;
  };
  const RunResult g32 = stage(FJ_GENERATE_EXE, root, with32({"--seed", "1"}));
  ASSERT_EQ(g32.rc, 0) << g32.err;
  const RunResult c32 = stage(FJ_COMPRESS_EXE, root,
                              with32({"--in", g32.path(), "--mu", "0.01", "--set", "relax.t_relax_min=10"}));
  ASSERT_EQ(c32.rc, 0) << c32.err;
  const RunResult f32 = stage(FJ_FIND_PHIC_EXE, root, with32({"--in", c32.path()}));
  ASSERT_EQ(f32.rc, 0) << f32.err;
  m.add("trelax.phic", "find_phic", key_of(f32.path()));
  // The protocol figure's groups, as plan carries them: verified, and its chains at N = 32 are
  // no more the preset's N here than in trelax.phic.
  m.add("protocol.phic", "find_phic", key_of(f1.path()));
  m.add("protocol.trelax.phic", "find_phic", key_of(f32.path()));
  for (const auto* c : {&c1, &c32}) m.add("protocol.compress", "compress", key_of(c->path()));
  const fs::path manifest = dir / "report.txt";
  m.write_if_changed(manifest);

  const fs::path out = root / "smoke" / "report.md";
  const RunResult r = run(FJ_REPORT_EXE, {"--manifest", manifest.string(), "--out", out.string(),
                                          "--root", root.string()}, dir.path());
  ASSERT_EQ(r.rc, 0) << r.err;
  ASSERT_TRUE(fs::exists(out));
  std::ifstream in(out);
  const std::string md((std::istreambuf_iterator<char>(in)), {});
  // To read the page a smoke run gives: FJ_KEEP_REPORT=<file>.
  if (const char* keep = std::getenv("FJ_KEEP_REPORT")) std::ofstream(keep) << md;
  for (const char* claim : {"| [1] ", "| [2] ", "| [3] ", "| [4] scaling exponent b1", "| [4] scaling exponent b2",
                            "| [4] scaling exponent c", "| [4] scaling exponent A0", "| [5] ", "| [6] ", "| [7] ",
                            "| [3,5] phi_c(mu = 0.01)", "preset: smoke", "N: 64", "t_relax_min"})
    EXPECT_NE(md.find(claim), std::string::npos) << claim << "\n" << md;
  expect_verdicts_follow_from_the_numbers(md);
  // On these smoke data: phi_c(0.01) = 0.842 +- 0.0006 inside 0.84 +- 0.005; the linear-regime
  // ratio 4.8 with the error of its last two cycles (three cycles: the start-up is not counted);
  // the large-amplitude ratio at 1e-4 is not the paper's 1e-2, so not tested; an unconverged fit.
  EXPECT_EQ(verdict_of(md, "| [3,5] phi_c(mu = 0.01)").rfind("reproduced", 0), 0u) << md;
  EXPECT_EQ(verdict_of(md, "| [1] G(mu>0)/G(mu=0), linear regime").rfind("reproduced", 0), 0u) << md;
  EXPECT_EQ(verdict_of(md, "| [1] G(mu>0)/G(mu=0) falls toward 1").rfind("not resolved (not tested at this preset", 0), 0u)
      << verdict_of(md, "| [1] G(mu>0)/G(mu=0) falls toward 1");
  EXPECT_EQ(verdict_of(md, "| [4] scaling exponent b1"), "not resolved (fit not converged)");
  EXPECT_NE(md.find("not run in this preset: no fig5.g0"), std::string::npos);
  EXPECT_NE(md.find("not run in this preset: no S1.shear"), std::string::npos);
  EXPECT_NE(md.find("`" + key_of(fs_run.path()).substr(0, 12) + "`"), std::string::npos);
  // Both t_relax_min values (5 from the preset, 10 by --set) in the protocol table.
  EXPECT_NE(md.find("| 0.01 | cold | 5 | 1 |"), std::string::npos) << md;
  // Each row's tau per step below phi_c: its compression's mean relax_time there (one sample).
  {
    const auto c = pipeline::compress_input(store::read_artifact(c1.path()));
    const double relax = pipeline::relaxation_per_step(c.index, phi_c);
    ASSERT_TRUE(std::isfinite(relax)) << "smoke's phi_c is above its first saved state";
    EXPECT_GE(relax, 5.0) << "at least t_relax_min at every step";
    const std::string row = "| 64 | 0.01 | cold | 5 | 1 |";
    const auto at = md.find(row);
    ASSERT_NE(at, std::string::npos) << md;
    const std::string line = md.substr(at, md.find('\n', at) - at);
    EXPECT_NE(line.find("| " + report::fmt(relax) + " |"), std::string::npos) << line;
  }
  EXPECT_NE(md.find("tau per step below phi_c"), std::string::npos) << md;
  EXPECT_NE(md.find("The figure `protocol`"), std::string::npos) << md;
  EXPECT_NE(md.find("| 64 | 0.01 | cold | 10 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 32 | 0.01 | cold | 10 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- N: 64\n"), std::string::npos) << "the protocol table's N is not the preset's";
  EXPECT_EQ(md.find("N = 32 ("), std::string::npos) << md;

  bool rendered = false;
  for (const auto& line : read_lines(root / "events.jsonl"))
    if (line.find("\"rendered\"") != std::string::npos && line.find("report.md") != std::string::npos &&
        line.find(key_of(fs_run.path())) != std::string::npos)
      rendered = true;
  EXPECT_TRUE(rendered);
  const RunResult audit = run(FJ_AUDIT_EXE, {out.string(), "--root", root.string()}, dir.path());
  EXPECT_EQ(audit.rc, 0) << audit.out << audit.err;

  // The tables: the same page from the manifest with --tables-dir, and from the tables alone;
  // a table of another layout or a missing one is refused, naming it (issue 37).
  {
    const fs::path tables = dir / "gallery" / "data" / "report";
    const fs::path again = root / "smoke" / "report-again.md", from = dir / "from-tables.md";
    const RunResult rt = run(FJ_REPORT_EXE, {"--manifest", manifest.string(), "--out", again.string(),
                                             "--root", root.string(), "--tables-dir", tables.string()},
                             dir.path());
    ASSERT_EQ(rt.rc, 0) << rt.err;
    EXPECT_EQ(read_text(again), md);
    for (const char* t : {"header", "shears", "linear_regime_shears", "statics", "mu_phic", "scaling", "g0_per_mu"})
      EXPECT_TRUE(fs::is_regular_file(tables / (std::string(t) + ".tsv"))) << t;
    const RunResult rf = run(FJ_REPORT_EXE, {"--from-tables", tables.string(), "--out", from.string()},
                             dir.path());
    ASSERT_EQ(rf.rc, 0) << rf.err;
    EXPECT_EQ(read_text(from), md) << "the page from the tables is not the page from the store";
    // Both sources at once are refused by the command line.
    EXPECT_NE(run(FJ_REPORT_EXE, {"--from-tables", tables.string(), "--manifest", manifest.string(),
                                  "--out", from.string()}, dir.path()).rc, 0);
    // A column renamed (an older layout): exit 2, naming the table and line, nothing written.
    const fs::path old = dir / "old-tables";
    fs::copy(tables, old);
    std::string shears = read_text(old / "shears.tsv");
    shears.replace(shears.find("G_per_cycle"), 11, "cycles");
    std::ofstream(old / "shears.tsv") << shears;
    const fs::path old_out = dir / "old.md";
    const RunResult ro = run(FJ_REPORT_EXE, {"--from-tables", old.string(), "--out", old_out.string()},
                             dir.path());
    EXPECT_EQ(ro.rc, 2) << ro.err;
    EXPECT_NE(ro.err.find("report table shears.tsv, line 1"), std::string::npos) << ro.err;
    EXPECT_FALSE(fs::exists(old_out));
    fs::remove(old / "scaling.tsv");
    const RunResult rm = run(FJ_REPORT_EXE, {"--from-tables", old.string(), "--out", old_out.string()},
                             dir.path());
    EXPECT_EQ(rm.rc, 2) << rm.err;
    EXPECT_NE(rm.err.find("no table scaling.tsv"), std::string::npos) << rm.err;
  }

  // A missing key: exit 2, nothing written.
  pipeline::Manifest bad = m;
  bad.add("fig1.shear", "shear", std::string(64, '0'));
  bad.write_if_changed(dir / "bad.txt");
  const fs::path bad_out = root / "smoke" / "bad.md";
  const RunResult rb = run(FJ_REPORT_EXE, {"--manifest", (dir / "bad.txt").string(), "--out",
                                           bad_out.string(), "--root", root.string()}, dir.path());
  EXPECT_EQ(rb.rc, 2) << rb.err;
  EXPECT_FALSE(fs::exists(bad_out));
  // A group holding the wrong stage: exit 2.
  pipeline::Manifest wrong = m;
  wrong.add("fig5.g0", "fit_scaling", key_of(fs_run.path()));
  wrong.write_if_changed(dir / "wrong.txt");
  const RunResult rw = run(FJ_REPORT_EXE, {"--manifest", (dir / "wrong.txt").string(), "--out",
                                           bad_out.string(), "--root", root.string()}, dir.path());
  EXPECT_EQ(rw.rc, 2) << rw.err;
  EXPECT_FALSE(fs::exists(bad_out));
  // A group the report does not declare (src/products/Report.cpp), of a real artifact: exit 2,
  // naming the product and the group, before any input is read.
  pipeline::Manifest undeclared = m;
  undeclared.add("fig3.scaling", "fit_scaling", key_of(fs_run.path()));
  undeclared.write_if_changed(dir / "undeclared.txt");
  const RunResult ru = run(FJ_REPORT_EXE, {"--manifest", (dir / "undeclared.txt").string(), "--out",
                                           bad_out.string(), "--root", root.string()}, dir.path());
  EXPECT_EQ(ru.rc, 2) << ru.err;
  EXPECT_NE(ru.err.find("product report declares no group 'fig3.scaling'"), std::string::npos)
      << ru.err;
  EXPECT_FALSE(fs::exists(bad_out));
  // Not a manifest: exit 2.
  { std::ofstream(dir / "junk.txt") << "hello\n"; }
  const RunResult rj = run(FJ_REPORT_EXE, {"--manifest", (dir / "junk.txt").string(), "--out",
                                           bad_out.string(), "--root", root.string()}, dir.path());
  EXPECT_EQ(rj.rc, 2) << rj.err;
  EXPECT_EQ(run(FJ_REPORT_EXE, {"--help"}, dir.path()).rc, 0);
}

}  // namespace
}  // namespace fj::stages::test
