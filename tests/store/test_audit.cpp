// The audit: the lineage of a figure back to its params and commits; test 7 (an artifact copied
// in by hand, and an event whose artifact was deleted); interrupted runs; missing inputs; the
// three warnings; the index as a projection of the log; exit codes.

#include <gtest/gtest.h>
#include <set>
#include <sys/wait.h>
#include <unistd.h>

#include "TestUtil.h"
#include "store/Artifact.h"
#include "store/AtomicFile.h"
#include "store/Audit.h"
#include "store/Checkpoint.h"
#include "store/BuildInfo.h"
#include "store/EventLog.h"
#include "store/ProvenanceHash.h"
#include "store/Sha256.h"
#include "store/StoreIndex.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

// generate -> compress -> shear (+ a second shear) -> one figure.
struct Pipeline {
  fs::path root, figure;
  std::string generate, compress, shear1, shear2;
};

Pipeline make_pipeline(const fs::path& dir) {
  Pipeline p;
  p.root = dir / "results";
  p.generate = test::make_artifact(p.root, "generate", "{n: 16, seed: 1, phi_initial: 0.75}");
  p.compress = test::make_artifact(p.root, "compress", "{mu: 0.01, dphi: 1e-4}", {p.generate});
  p.shear1 = test::make_artifact(p.root, "shear", "{gamma0: 1e-7, omega: 1e-4}", {p.compress});
  p.shear2 = test::make_artifact(p.root, "shear", "{gamma0: 1e-6, omega: 1e-4}", {p.compress});
  p.figure = dir / "figures" / "fig1.pdf";
  test::write_file(p.figure, "%PDF-1.4 a figure");
  record_rendered(p.root, p.figure, {p.shear1, p.shear2});
  return p;
}

TEST(Audit, LineageOfAFigureGoesBackToParamsAndCommits) {
  TempDir dir;
  const Pipeline p = make_pipeline(dir.path());
  const auto all = test::audit(p.root, "--all");
  EXPECT_EQ(all.rc, 0) << all.out;
  const auto text = test::audit(p.root, test::quote(p.figure.string()));
  EXPECT_EQ(text.rc, 0) << text.out;
  for (const auto& s : {p.generate, p.compress, p.shear1, p.shear2, std::string("\"gamma0\":1e-07"),
                        std::string("\"dphi\":1e-04"), std::string("\"phi_initial\":7.5e-01"),
                        std::string("commit"), std::string("algorithm 1"), build_info().git_commit})
    EXPECT_NE(text.out.find(s), std::string::npos) << s << "\n" << text.out;
  EXPECT_NE(text.out.find("(shown above)"), std::string::npos);  // compress, reached twice

  int rc = 0;
  const auto j = test::audit_json(p.root, test::quote(p.figure.string()), &rc);
  EXPECT_EQ(rc, 0);
  const auto& fig = j["lineage"];
  EXPECT_EQ(fig["kind"], "figure");
  ASSERT_EQ(fig["inputs"].size(), 2u);
  const auto& shear = fig["inputs"][0];
  EXPECT_EQ(shear["stage"], "shear");
  EXPECT_EQ(shear["key"], p.shear1);
  EXPECT_EQ(shear["parameters"], R"({"gamma0":1e-07,"omega":1e-04})");
  EXPECT_EQ(shear["inputs"][0]["stage"], "compress");
  EXPECT_EQ(shear["inputs"][0]["inputs"][0]["stage"], "generate");
  EXPECT_EQ(shear["inputs"][0]["inputs"][0]["inputs"].size(), 0u);
  EXPECT_TRUE(shear["ok"]);
  // The same from an artifact file and from a bare key.
  const fs::path shear_file = artifact_path(p.root, "shear", p.shear1);
  const auto from_file = test::audit_json(p.root, test::quote(shear_file.string()), &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(from_file["lineage"]["inputs"][0]["key"], p.compress);
  const auto from_key = test::audit_json(p.root, p.shear1, &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(from_key["lineage"]["file"], shear_file.string());
}

// Test 7a: an artifact copied in by hand is reported.
TEST(Audit, AnArtifactCopiedInByHandIsReported) {
  TempDir a, b;
  test::make_artifact(a.path(), "generate", "{seed: 1}");
  const std::string foreign = test::make_artifact(b.path(), "generate", "{seed: 2}");
  const fs::path copied = artifact_path(a.path(), "generate", foreign);
  fs::copy_file(artifact_path(b.path(), "generate", foreign), copied);
  int rc = 0;
  const auto report = test::audit_json(a.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  const auto f = test::findings(report, "artifact_unlogged");
  ASSERT_EQ(f.size(), 1u) << report.dump(2);
  EXPECT_EQ(f[0]["subject"], copied.string());
  EXPECT_EQ(report["errors"], 1) << report.dump(2);  // and nothing else is wrong
  const auto text = test::audit(a.path(), "--all");
  EXPECT_NE(text.out.find(copied.string()), std::string::npos) << text.out;
}

TEST(Audit, TemporariesLeftOutsideTheStoreAreReported) {
  TempDir a;
  test::make_artifact(a.path(), "generate", "{seed: 1}");
  const fs::path index_tmp = a.path() / "index.json.tmp-4242";
  const fs::path manifest_tmp = a.path() / "quick" / "manifests" / "fig1.txt.tmp-17";
  fs::create_directories(manifest_tmp.parent_path());
  test::write_file(index_tmp, "{");
  test::write_file(manifest_tmp, "half");
  int rc = 0;
  const auto report = test::audit_json(a.path(), "--all", &rc);
  EXPECT_EQ(rc, 0) << "a stray temporary is a warning: nothing reads it";
  std::set<std::string> subjects;
  for (const auto& f : test::findings(report, "temporary_file")) subjects.insert(f["subject"]);
  EXPECT_EQ(subjects, (std::set<std::string>{index_tmp.string(), manifest_tmp.string()}))
      << report.dump(2);
}

// Issue 40: the audit said nothing about what lies in checkpoints/. A checkpoint whose artifact
// is published (nothing will resume from it) and a file that is not a checkpoint are reported;
// a checkpoint of a run not yet finished is not; a checkpoints/ that is a file is.
TEST(Audit, StaleAndForeignFilesInCheckpointsAreReported) {
  TempDir a;
  const std::string done = test::make_artifact(a.path(), "generate", "{seed: 1}");
  const std::string paused(64, 'a');  // a key with no artifact yet: a run that stopped
  const fs::path stale = checkpoint_path(a.path(), "compress", done);
  const fs::path waiting = checkpoint_path(a.path(), "compress", paused);
  const fs::path notes = a.path() / "checkpoints" / "compress" / "notes.txt";
  const fs::path stray = a.path() / "checkpoints" / "readme";
  write_checkpoint(stale, "compress", done, test::state_content(4, 4, 1));
  write_checkpoint(waiting, "compress", paused, test::state_content(4, 4, 2));
  test::write_file(notes, "mine");
  test::write_file(stray, "mine too");
  int rc = 0;
  auto report = test::audit_json(a.path(), "--all", &rc);
  EXPECT_EQ(rc, 0) << "warnings: nothing in the store is wrong";
  std::set<std::string> stale_subjects, foreign;
  for (const auto& f : test::findings(report, "stale_checkpoint")) stale_subjects.insert(f["subject"]);
  for (const auto& f : test::findings(report, "unexpected_file")) foreign.insert(f["subject"]);
  EXPECT_EQ(stale_subjects, (std::set<std::string>{stale.string()})) << report.dump(2);
  EXPECT_EQ(foreign, (std::set<std::string>{notes.string(), stray.string()})) << report.dump(2);

  fs::remove_all(a.path() / "checkpoints");
  test::write_file(a.path() / "checkpoints", "x");
  report = test::audit_json(a.path(), "--all", &rc);
  foreign.clear();
  for (const auto& f : test::findings(report, "unexpected_file")) foreign.insert(f["subject"]);
  EXPECT_EQ(foreign, (std::set<std::string>{(a.path() / "checkpoints").string()})) << report.dump(2);
}

TEST(Audit, AFailedSmallFileWriteLeavesNoTemporary) {
  // The index, manifests, dag.mk and the report go through write_file_atomically; a target it
  // cannot replace (here a folder, as a full disk would fail it) leaves nothing behind.
  TempDir a;
  const fs::path target = a.path() / "index.json";
  fs::create_directory(target);
  EXPECT_THROW(write_file_atomically(target, "{}"), std::runtime_error);
  for (const auto& e : fs::directory_iterator(a.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  EXPECT_TRUE(fs::is_directory(target));
}

// Test 7b: a finished event whose artifact was deleted is reported, and the lineage still shows
// what the log knows about it.
TEST(Audit, AFinishedEventWhoseArtifactWasDeletedIsReported) {
  TempDir dir;
  const Pipeline p = make_pipeline(dir.path());
  const fs::path gone = artifact_path(p.root, "compress", p.compress);
  fs::remove(gone);
  int rc = 0;
  const auto report = test::audit_json(p.root, "--all", &rc);
  EXPECT_EQ(rc, 1);
  const auto f = test::findings(report, "artifact_missing");
  ASSERT_EQ(f.size(), 1u) << report.dump(2);
  EXPECT_EQ(f[0]["subject"], gone.string());
  EXPECT_NE(f[0]["message"].get<std::string>().find("line 4"), std::string::npos);
  EXPECT_EQ(test::findings(report, "input_missing").size(), 2u);  // both shears lost an input
  const auto lineage = test::audit_json(p.root, test::quote(p.figure.string()), &rc);
  EXPECT_EQ(rc, 1);
  const auto& compress = lineage["lineage"]["inputs"][0]["inputs"][0];
  EXPECT_FALSE(compress["ok"]);
  EXPECT_EQ(compress["stage"], "compress");
  EXPECT_EQ(compress["parameters"], R"({"dphi":1e-04,"mu":1e-02})");
  EXPECT_EQ(compress["inputs"][0]["stage"], "generate");  // walked on from the log
}

TEST(Audit, AStartedEventWithNoEndIsAnInterruptedRun) {
  TempDir root;
  test::make_artifact(root.path(), "generate", "{seed: 1}");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a pid that no longer runs
  auto e = events::started("deadbeef", "shear", Sha256::of("x"), 1, {}, "{}\n", "{}\n");
  e["pid"] = child;
  EventLog(log_path(root.path())).append(e);
  int rc = 0;
  auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  ASSERT_EQ(test::findings(report, "interrupted_run").size(), 1u) << report.dump(2);
  EXPECT_NE(test::findings(report, "interrupted_run")[0]["subject"].get<std::string>().find(
                "events.jsonl:3"),
            std::string::npos);
  // A run of a live process on this host is only a warning.
  EventLog(log_path(root.path()))
      .append(events::failed("deadbeef", "shear", Sha256::of("x"), "killed"));
  StageRun live(root.path(), "shear", 1, YAML::Load("{a: 1}"), {});
  report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 0) << report.dump(2);
  EXPECT_EQ(test::findings(report, "running").size(), 1u);
  live.fail("done");
}

TEST(Audit, AMissingInputIsReported) {
  TempDir root;
  const std::string ghost = Sha256::of("never made");
  test::make_artifact(root.path(), "compress", "{mu: 0.1}", {ghost});
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  const auto f = test::findings(report, "input_missing");
  ASSERT_EQ(f.size(), 1u) << report.dump(2);
  EXPECT_NE(f[0]["message"].get<std::string>().find(ghost), std::string::npos);
}

// Another commit, a dirty tree, another executable: warnings, exit 0, printed.
TEST(Audit, CodeVersionDifferencesAreWarnings) {
  TempDir root;
  StageRun run(root.path(), "generate", 1, YAML::Load("{seed: 3}"), {});
  const std::string key = run.key();
  run.finish(test::state_content(8, 2, 1));
  // Rewrite the artifact as if an older, dirty build of another executable had made it.
  Artifact art = read_artifact(run.output_path());
  art.provenance.git_commit = std::string(40, 'f');
  art.provenance.git_dirty = true;
  art.provenance.executable_sha256 = std::string(64, '0');
  write_artifact(run.output_path(), art.content, art.provenance);
  // ... and its log says so (else the audit reports the provenance as edited).
  test::rewrite_log(log_path(root.path()), [&](nlohmann::json& e) {
    if (e["run"] != art.provenance.run) return;
    if (e["type"] == "started") {
      e["git_commit"] = art.provenance.git_commit;
      e["git_dirty"] = true;
      e["executable_sha256"] = art.provenance.executable_sha256;
    }
    if (e["type"] == "finished") e["provenance_sha256"] = provenance_hash(art.provenance);
  });
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all --head " + std::string(40, 'e'), &rc);
  EXPECT_EQ(rc, 0) << report.dump(2);
  EXPECT_EQ(report["errors"], 0);
  for (const char* check : {"other_commit", "dirty_tree", "executable_changed"}) {
    const auto f = test::findings(report, check);
    ASSERT_EQ(f.size(), 1u) << check << report.dump(2);
    EXPECT_EQ(f[0]["severity"], "warning");
  }
  const auto text = test::audit(root.path(), "--all --head " + std::string(40, 'e'));
  EXPECT_EQ(text.rc, 0);
  EXPECT_NE(text.out.find("warning other_commit"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("warning executable_changed"), std::string::npos) << text.out;
  // The current build and HEAD: no executable or commit warning.
  StageRun fresh(root.path(), "generate", 1, YAML::Load("{seed: 4}"), {});
  fresh.finish(test::state_content(8, 2, 1));
  const auto clean = test::audit_json(
      root.path(), "--all --head " + build_info().git_commit + " " + fresh.key(), &rc);
  for (const auto& f : clean["lineage"]["findings"]) {
    EXPECT_NE(f["check"], "other_commit");
    EXPECT_NE(f["check"], "executable_changed");
  }
}

TEST(Audit, TheIndexIsAProjectionOfTheLog) {
  TempDir dir;
  const Pipeline p = make_pipeline(dir.path());
  const StoreIndex index = rebuild_index(p.root);
  ASSERT_EQ(index.entries().size(), 4u);
  const auto* e = index.find(p.compress);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->stage, "compress");
  EXPECT_EQ(e->line, 4u);  // started at 3, finished at 4
  EXPECT_EQ(e->path, "store/compress/" + p.compress + ".h5");
  EXPECT_EQ(e->content_hash, read_artifact(p.root / e->path).provenance.content_hash);
  EXPECT_EQ(index.log_lines(), 9u);
  // From the log alone: the same file again after removing it and the whole store.
  const std::string before = test::read_lines(index_path(p.root)).empty()
                                 ? ""
                                 : StoreIndex::load_json(index_path(p.root)).dump();
  fs::remove(index_path(p.root));
  fs::remove_all(store_dir(p.root));
  const auto r = test::audit(p.root, "--rebuild-index");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(StoreIndex::load_json(index_path(p.root)).dump(), before);
  // An index that no longer matches the log is flagged (a warning).
  test::make_artifact(p.root, "generate", "{n: 16, seed: 2, phi_initial: 0.75}");
  int rc = 0;
  const auto report = test::audit_json(p.root, "--all", &rc);
  EXPECT_EQ(test::findings(report, "index_stale").size(), 1u) << report.dump(2);
  // A broken chain is not projected.
  auto lines = test::read_lines(log_path(p.root));
  lines.erase(lines.begin() + 1);
  test::write_lines(log_path(p.root), lines);
  EXPECT_THROW(rebuild_index(p.root), std::runtime_error);
  EXPECT_EQ(test::audit(p.root, "--rebuild-index").rc, 1);
}

TEST(Audit, ExitCodes) {
  TempDir root;
  test::make_artifact(root.path(), "generate", "{seed: 1}");
  EXPECT_EQ(test::audit(root.path(), "--all").rc, 0);
  EXPECT_EQ(test::audit(root.path(), "--help").rc, 0);
  EXPECT_EQ(test::audit(root.path(), "").rc, 2);
  EXPECT_EQ(test::audit(root.path(), "--no-such-flag").rc, 2);
  EXPECT_EQ(test::audit(root.path(), "no/such/figure.png").rc, 2);
  EXPECT_EQ(test::audit(root / "missing", "--all").rc, 2);
  // A key that is in no store: something wrong, not bad input.
  EXPECT_EQ(test::audit(root.path(), std::string(64, 'c')).rc, 1);
  // A figure that no `rendered` event records.
  test::write_file(root / "stray.png", "x");
  EXPECT_EQ(test::audit(root.path(), test::quote((root / "stray.png").string())).rc, 1);
}

// The library gives the same answer as the executable.
TEST(Audit, LibraryAndExecutableAgree) {
  TempDir dir;
  const Pipeline p = make_pipeline(dir.path());
  fs::remove(artifact_path(p.root, "generate", p.generate));
  AuditOptions o;
  o.root = p.root;
  o.bin_dir = fs::path(FJ_AUDIT_EXE).parent_path();
  const AuditReport lib = audit_all(o);
  int rc = 0;
  const auto exe = test::audit_json(p.root, "--all", &rc);
  EXPECT_EQ(lib.errors(), exe["errors"].get<std::size_t>());
  EXPECT_FALSE(lib.ok());
  EXPECT_EQ(rc, 1);
}

}  // namespace
}  // namespace fj::store
