// The promises of the figure DAG (issue 5), kept by `make` itself on the smoke preset: each test
// runs `make -C <project> <goal> PRESET=smoke PARAMS=<tmp>/smoke.yaml RESULTS=<tmp>/results
// FIGDIR=<tmp>/figures BUILD_DIR=<build> NO_BUILD=1` and looks at what it did through the event
// log, the store, the manifests and the files' bytes and times.
//
// One uninterrupted `make figures` (the suite's base root, SetUpTestSuite) is shared: tests that
// change something work on a copy of it (copy_root keeps file times, which make compares).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/DagRuns.h"

namespace {

namespace fs = std::filesystem;
using namespace fj::test_support;  // Root, make, events, content_hashes, ... (common/DagRuns.h)
using nlohmann::json;

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

// Replaces every `from` by `to` in the file; returns how many.
std::size_t replace_in_file(const fs::path& file, const std::string& from, const std::string& to) {
  std::string s = read_text(file);
  std::size_t n = 0;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
    ++n;
  }
  write_text(file, s);
  return n;
}

std::set<std::string> keys_not_in(const std::map<std::string, Job>& a,
                                  const std::map<std::string, Job>& b) {
  std::set<std::string> out;
  for (const auto& [k, j] : a)
    if (!b.count(k)) out.insert(k);
  return out;
}

std::map<std::string, std::string> manifests(const Root& r) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(r.manifests()))
    out[e.path().stem().string()] = read_text(e.path());
  return out;
}

std::set<std::string> changed(const std::map<std::string, std::string>& a,
                              const std::map<std::string, std::string>& b) {
  std::set<std::string> out;
  for (const auto& [k, v] : a)
    if (!b.count(k) || b.at(k) != v) out.insert(k);
  for (const auto& [k, v] : b)
    if (!a.count(k)) out.insert(k);
  return out;
}

// The products on disk (every figure's .png and .pdf, and the report): bytes and time.
struct FileState {
  std::string bytes;
  fs::file_time_type time;
};
std::map<std::string, FileState> products(const Root& r) {
  std::map<std::string, FileState> out;
  for (const auto& e : fs::directory_iterator(r.figures()))
    if (e.is_regular_file())
      out[e.path().filename().string()] = {read_text(e.path()), e.last_write_time()};
  out["report.md"] = {read_text(r.report()), fs::last_write_time(r.report())};
  return out;
}

std::string stem_of(const std::string& file) { return fs::path(file).stem().string(); }

// Every product not in `redone` kept its bytes and time; every product in it got a new time.
void expect_only_rerendered(const std::map<std::string, FileState>& before,
                            const std::map<std::string, FileState>& after,
                            const std::set<std::string>& redone) {
  ASSERT_EQ(before.size(), after.size());
  for (const auto& [name, b] : before) {
    ASSERT_TRUE(after.count(name)) << name;
    const FileState& a = after.at(name);
    if (redone.count(stem_of(name))) {
      EXPECT_NE(a.time, b.time) << name << " should have been re-rendered";
    } else {
      EXPECT_EQ(a.time, b.time) << name << " was re-rendered";
      EXPECT_TRUE(a.bytes == b.bytes) << name << " changed its bytes";
    }
  }
}

// The blocks of `make explain`: a target's label (up to its "  (") -> its reasons.
std::map<std::string, std::vector<std::string>> explain_blocks(const std::string& text) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(text);
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.rfind("    - ", 0) == 0) {
      out[current].push_back(line.substr(6));
    } else if (const auto at = line.find("  ("); at != std::string::npos) {
      current = line.substr(0, at);
      out[current];
    }
  }
  return out;
}

const std::set<std::string> kFig2AndReport = {"fig2", "report"};
// fig2's mu, used nowhere else in params/smoke.yaml (compress.mu and figures.fig2.mu).
const std::string kFig2Mu = "2.0e-2", kOtherMu = "2.5e-2";

class MakeDag : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_dir_ = new TempDir;
    base_ = new Root(fresh_root(*base_dir_));
    const auto t0 = std::chrono::steady_clock::now();
    base_run_ = new Cmd(make(*base_, "figures"));
    std::fprintf(stderr, "[dag_tests] base make figures: %.1f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  static void TearDownTestSuite() {
    delete base_run_;
    delete base_;
    delete base_dir_;
  }
  void SetUp() override { ASSERT_EQ(base_run_->rc, 0) << base_run_->out; }

  static TempDir* base_dir_;
  static Root* base_;
  static Cmd* base_run_;
};
TempDir* MakeDag::base_dir_ = nullptr;
Root* MakeDag::base_ = nullptr;
Cmd* MakeDag::base_run_ = nullptr;

TEST_F(MakeDag, FirstRunMakesEveryArtifactAndProduct) {
  const auto jobs = plan_list(*base_);
  const auto evs = events(*base_);
  std::set<std::string> finished;
  for (const auto& k : field_of(evs, "finished", "key")) finished.insert(k);
  for (const auto& [k, j] : jobs) EXPECT_TRUE(finished.count(k)) << j.stage << " " << j.label;
  EXPECT_EQ(finished.size(), jobs.size());
  EXPECT_EQ(rendered_products(evs).size(), 15u);  // 14 figures and the report
  EXPECT_EQ(manifests(*base_).size(), 15u);
}

// Promise 1: a second `make figures` runs no stage and renders no figure.
TEST_F(MakeDag, SecondRunDoesNothing) {
  const std::size_t n = events(*base_).size();
  const auto before = products(*base_);
  const Cmd c = make(*base_, "figures");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_EQ(events(*base_).size(), n) << c.out;
  EXPECT_EQ(c.out.find("[dag]"), std::string::npos) << c.out;
  expect_only_rerendered(before, products(*base_), {});
}

// Promise 4: touching the params file, or an input artifact in the store, reruns nothing.
TEST_F(MakeDag, TouchingParamsOrAnInputArtifactRerunsNothing) {
  TempDir tmp;
  const Root r = copy_root(*base_, tmp);
  {  // the copy itself is up to date
    const Cmd c = make(r, "figures");
    ASSERT_EQ(c.rc, 0) << c.out;
  }
  const std::size_t n = events(r).size();
  const auto before = products(r);
  const auto now = fs::file_time_type::clock::now() + std::chrono::seconds(2);
  fs::last_write_time(r.params(), now);
  std::size_t touched = 0;
  for (const auto& f : files_under(r.results() / "store"))
    if (f.parent_path().filename() == "compress" || f.parent_path().filename() == "find_phic") {
      fs::last_write_time(f, now);  // inputs of shears, fits and figures
      ++touched;
    }
  ASSERT_GT(touched, 0u);
  const Cmd c = make(r, "figures");
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_EQ(events(r).size(), n) << c.out;
  expect_only_rerendered(before, products(r), {});
}

// Promises 6 (explain after a change), 2, 3 and 9, in one history: fig2's mu changes, explain
// says why; make reruns exactly the new keys and re-renders exactly the products whose manifest
// changed; back again reruns nothing; forward again, then gc collects the old mu's artifacts.
TEST_F(MakeDag, ChangingOneMuRerunsOnlyWhatDependsOnIt) {
  TempDir tmp;
  const Root r = copy_root(*base_, tmp);
  const auto jobs_before = plan_list(r);
  const auto manifests_before = manifests(r);
  const auto products_before = products(r);
  const std::size_t n0 = events(r).size();

  ASSERT_EQ(replace_in_file(r.params(), kFig2Mu, kOtherMu), 2u);  // compress.mu and fig2.mu
  const auto jobs_after = plan_list(r);
  const std::set<std::string> new_keys = keys_not_in(jobs_after, jobs_before);
  const std::set<std::string> old_keys = keys_not_in(jobs_before, jobs_after);
  // fig2 alone uses the mu: its compress (sample 0), its one shear, and the compression's linear
  // artifact (the report sets G_static beside each sheared state).
  ASSERT_EQ(new_keys.size(), 3u);
  EXPECT_EQ(old_keys.size(), 3u);
  std::multiset<std::string> new_stages;
  for (const auto& k : new_keys) new_stages.insert(jobs_after.at(k).stage);
  EXPECT_EQ(new_stages, (std::multiset<std::string>{"compress", "linear", "shear"}));

  {  // Promise 6, second half: explain names the new artifacts and why, and writes nothing.
    SCOPED_TRACE("make explain after the change");
    const Cmd c = make(r, "explain");
    ASSERT_EQ(c.rc, 0) << c.out;
    const auto blocks = explain_blocks(c.out);
    std::set<std::string> stale_products;
    for (const auto& [label, reasons] : blocks)
      if (manifests_before.count(label)) stale_products.insert(label);
    EXPECT_EQ(stale_products, kFig2AndReport) << c.out;
    EXPECT_EQ(blocks.size(), new_keys.size() + kFig2AndReport.size()) << c.out;
    for (const auto& k : new_keys) {
      const Job& j = jobs_after.at(k);
      ASSERT_TRUE(blocks.count(j.label)) << j.label << " not explained:\n" << c.out;
      std::string reasons;
      for (const auto& x : blocks.at(j.label)) reasons += x + "\n";
      if (j.stage == "compress") {
        EXPECT_NE(reasons.find("not in the store"), std::string::npos) << reasons;
        EXPECT_TRUE(std::regex_search(reasons, std::regex("compress\\.mu = 2\\.5e-02 here, [0-9.e+-]+ there")))
            << reasons;
      } else {
        EXPECT_NE(reasons.find("its input is stale: compress mu=0.025"), std::string::npos) << reasons;
      }
    }
    ASSERT_TRUE(blocks.count("fig2")) << c.out;
    std::string fig2;
    for (const auto& x : blocks.at("fig2")) fig2 += x + "\n";
    EXPECT_NE(fig2.find("its inputs changed"), std::string::npos) << fig2;
    EXPECT_NE(fig2.find("inputs are stale"), std::string::npos) << fig2;
    EXPECT_EQ(events(r).size(), n0);
    EXPECT_EQ(manifests(r), manifests_before) << "explain rewrote a manifest";
  }

  std::map<std::string, FileState> products_changed;
  {  // Promise 2.
    SCOPED_TRACE("make figures after the change");
    const Cmd c = make(r, "figures");
    ASSERT_EQ(c.rc, 0) << c.out;
    const auto evs = since(events(r), n0);
    std::set<std::string> started;
    for (const auto& k : field_of(evs, "started", "key")) started.insert(k);
    EXPECT_EQ(started, new_keys);
    EXPECT_EQ(field_of(evs, "started", "key").size(), new_keys.size()) << "a key ran twice";
    std::set<std::string> finished;
    for (const auto& k : field_of(evs, "finished", "key")) finished.insert(k);
    EXPECT_EQ(finished, new_keys);
    const auto redone = changed(manifests_before, manifests(r));
    EXPECT_EQ(redone, kFig2AndReport);
    EXPECT_EQ(rendered_products(evs), redone);
    products_changed = products(r);
    expect_only_rerendered(products_before, products_changed, redone);
  }

  {  // Promise 3: back to the old value reruns no stage, re-renders fig2 and the report only.
    SCOPED_TRACE("make figures after changing it back");
    const auto manifests_now = manifests(r);
    const std::size_t n1 = events(r).size();
    ASSERT_EQ(replace_in_file(r.params(), kOtherMu, kFig2Mu), 2u);
    const Cmd c = make(r, "figures");
    ASSERT_EQ(c.rc, 0) << c.out;
    const auto evs = since(events(r), n1);
    EXPECT_EQ(field_of(evs, "started", "key").size(), 0u) << c.out;
    EXPECT_EQ(manifests(r), manifests_before);
    const auto redone = changed(manifests_now, manifests(r));
    EXPECT_EQ(redone, kFig2AndReport);
    EXPECT_EQ(rendered_products(evs), redone);
    const auto products_back = products(r);
    expect_only_rerendered(products_changed, products_back, redone);
  }

  {  // Forward again (nothing runs), so that the old mu's artifacts are garbage.
    SCOPED_TRACE("make figures after changing it again");
    const std::size_t n2 = events(r).size();
    ASSERT_EQ(replace_in_file(r.params(), kFig2Mu, kOtherMu), 2u);
    const Cmd c = make(r, "figures");
    ASSERT_EQ(c.rc, 0) << c.out;
    const auto evs = since(events(r), n2);
    EXPECT_EQ(field_of(evs, "started", "key").size(), 0u) << c.out;
    EXPECT_EQ(rendered_products(evs), kFig2AndReport);
  }

  // Promise 9: gc.
  std::vector<fs::path> old_files;
  for (const auto& f : files_under(r.results() / "store"))
    if (old_keys.count(f.stem().string())) old_files.push_back(f);
  ASSERT_EQ(old_files.size(), old_keys.size());
  // Issue 40: gc said nothing of checkpoints/. One whose artifact is published and one of a key
  // no plan references are garbage; a file that is not a checkpoint is left alone.
  std::string published_compress;
  for (const auto& [k, j] : jobs_after)
    if (j.stage == "compress") published_compress = k;
  ASSERT_FALSE(published_compress.empty());
  const fs::path stale_checkpoint =
      r.results() / "checkpoints" / "compress" / (published_compress + ".h5");
  const fs::path orphan_checkpoint =
      r.results() / "checkpoints" / "compress" / (std::string(64, 'b') + ".h5");
  const fs::path user_notes = r.results() / "checkpoints" / "compress" / "notes.txt";
  fs::create_directories(stale_checkpoint.parent_path());
  for (const auto& f : {stale_checkpoint, orphan_checkpoint, user_notes}) write_text(f, "x");
  {
    SCOPED_TRACE("make gc DRY_RUN=1");
    const std::size_t n3 = events(r).size();
    const Cmd c = make(r, "gc", "DRY_RUN=1");
    ASSERT_EQ(c.rc, 0) << c.out;
    for (const auto& k : old_keys) EXPECT_NE(c.out.find(k.substr(0, 16)), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("would remove " + std::to_string(old_keys.size()) +
                         " artifact(s) and 2 checkpoint(s)"),
              std::string::npos)
        << c.out;
    EXPECT_NE(c.out.find("left alone: " + user_notes.string()), std::string::npos) << c.out;
    for (const auto& f : old_files) EXPECT_TRUE(fs::exists(f)) << f;
    EXPECT_TRUE(fs::exists(stale_checkpoint) && fs::exists(orphan_checkpoint));
    EXPECT_EQ(events(r).size(), n3);
  }
  {
    SCOPED_TRACE("make gc");
    const std::size_t n4 = events(r).size();
    const Cmd c = make(r, "gc");
    ASSERT_EQ(c.rc, 0) << c.out;
    EXPECT_NE(c.out.find("removed " + std::to_string(old_keys.size()) +
                         " artifact(s) and 2 checkpoint(s), "),
              std::string::npos)
        << c.out;
    EXPECT_TRUE(std::regex_search(c.out, std::regex("checkpoint\\(s\\), [0-9.]+ MB"))) << c.out;
    for (const auto& f : old_files) EXPECT_FALSE(fs::exists(f)) << f;
    EXPECT_FALSE(fs::exists(stale_checkpoint));
    EXPECT_FALSE(fs::exists(orphan_checkpoint));
    EXPECT_EQ(read_text(user_notes), "x") << "a file that is not a checkpoint is left alone";
    const auto evs = since(events(r), n4);
    std::set<std::string> collected;
    for (const auto& k : field_of(evs, "collected", "key")) collected.insert(k);
    EXPECT_EQ(collected, old_keys);
    EXPECT_EQ(evs.size(), old_keys.size());
    for (const auto& [k, j] : jobs_after)
      EXPECT_TRUE(fs::exists(r.results() / "store" / j.stage / (k + ".h5"))) << j.label;
  }
  {
    const Cmd c = make(r, "audit");
    EXPECT_EQ(c.rc, 0) << c.out;
    const Cmd all = shell(quote(FJ_AUDIT_EXE) + " --all --root " + quote(r.results().string()));
    EXPECT_EQ(all.rc, 0) << all.out;
  }
}

// Promise 6, first half: on a fresh root every target is stale, each with its reason.
TEST_F(MakeDag, ExplainOnAFreshRootListsEveryTargetWithReasons) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  const auto jobs = plan_list(r);
  const Cmd c = make(r, "explain");
  ASSERT_EQ(c.rc, 0) << c.out;
  const auto blocks = explain_blocks(c.out);
  EXPECT_NE(c.out.find(std::to_string(jobs.size() + 15) + " stale target(s)"), std::string::npos)
      << c.out;
  std::size_t not_in_store = 0, input_stale = 0, not_rendered = 0;
  for (const auto& [label, reasons] : blocks) {
    EXPECT_FALSE(reasons.empty()) << label;
    for (const auto& x : reasons) {
      not_in_store += x.find("not in the store") != std::string::npos;
      input_stale += x.find("its input is stale") != std::string::npos;
      not_rendered += x.find("not rendered yet") != std::string::npos;
    }
  }
  EXPECT_GT(not_in_store, 0u);  // the generate runs at least
  EXPECT_GT(input_stale, 0u);
  EXPECT_EQ(not_rendered, 15u);
  for (const auto& [k, j] : jobs) EXPECT_TRUE(blocks.count(j.label)) << j.label;
  EXPECT_FALSE(fs::exists(r.results())) << "explain wrote something";
}

// Promises 5 and 7: make killed in the middle of a stage, then run again, finishes with the
// artifacts of an uninterrupted run, leaves nothing half-written, and the audit passes.
TEST_F(MakeDag, KilledMidStageThenRerunEqualsAnUninterruptedRun) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  const std::string command = make_command(r, "figures") + " >" + quote((tmp / "killed.log").string()) + " 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  setpgid(pid, pid);  // both sides, so the group exists before kill() whoever runs first
  // Wait for a find_phic (a long stage) to start.
  bool started = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!started && std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(r.log()))
      for (const auto& e : events(r))
        if (e.value("type", "") == "started" && e.value("stage", "") == "find_phic") started = true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(-pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  for (int i = 0; i < 1000 && kill(-pid, 0) == 0; ++i)  // the stage, reparented, ends too
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(started) << read_text(tmp / "killed.log");
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "make was not killed";

  // The kill fell inside a stage: a run started and neither finished nor failed.
  std::set<std::string> open;
  for (const auto& e : events(r)) {
    const std::string type = e.value("type", "");
    if (type == "started") open.insert(e.value("run", ""));
    if (type == "finished" || type == "failed") open.erase(e.value("run", ""));
  }
  EXPECT_EQ(open.size(), 1u) << "the kill did not interrupt a stage";

  const Cmd c = make(r, "figures");
  ASSERT_EQ(c.rc, 0) << c.out;

  // Every artifact equals the uninterrupted run's, by content hash.
  const auto ours = content_hashes(r), theirs = content_hashes(*base_);
  EXPECT_EQ(ours.size(), plan_list(r).size());
  EXPECT_EQ(ours, theirs);
  // The finished events say the same.
  std::map<std::string, std::string> logged;
  for (const auto& e : events(r))
    if (e.value("type", "") == "finished") logged[e.value("key", "")] = e.value("content_hash", "");
  EXPECT_EQ(logged, theirs);
  // Nothing temporary or half-written is left.
  for (const auto& f : files_under(tmp.path())) {
    const std::string name = f.filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << f;
  }
  EXPECT_EQ(products(r).size(), products(*base_).size());

  // Promise 7 after the kill: make audit passes; the audit names the killed run as a warning.
  const Cmd audit = make(r, "audit");
  EXPECT_EQ(audit.rc, 0) << audit.out;
  const Cmd all = shell(quote(FJ_AUDIT_EXE) + " --all --root " + quote(r.results().string()));
  EXPECT_EQ(all.rc, 0) << all.out;
  EXPECT_NE(all.out.find("interrupted_then_completed"), std::string::npos) << all.out;
}

// Promise 7: make audit over every figure of the preset and the report passes.
TEST_F(MakeDag, AuditOfEveryProductPasses) {
  const Cmd c = make(*base_, "audit");
  EXPECT_EQ(c.rc, 0) << c.out;
  std::size_t ok = 0;
  for (std::size_t at = c.out.find("audit ok: "); at != std::string::npos;
       at = c.out.find("audit ok: ", at + 1))
    ++ok;
  EXPECT_EQ(ok, 15u) << c.out;
  const Cmd all = shell(quote(FJ_AUDIT_EXE) + " --all --root " + quote(base_->results().string()));
  EXPECT_EQ(all.rc, 0) << all.out;
}

// Issue 37: `make gallery` copies what a session commits, whole: every figure's PNG and data,
// the report and its tables; the report rendered again from the gallery's tables alone is the
// committed one, and a second `make gallery` of an unchanged root runs no stage.
TEST_F(MakeDag, GalleryHoldsWhatRendersItAgain) {
  TempDir tmp;
  const Root r = copy_root(*base_, tmp);
  const fs::path gallery = tmp / "gallery";
  const std::size_t n = events(r).size();
  const Cmd c = make(r, "gallery", "GALLERY=" + quote(gallery.string()));
  ASSERT_EQ(c.rc, 0) << c.out;
  EXPECT_EQ(events(r).size(), n) << "a made root runs nothing for its gallery: " << c.out;
  EXPECT_EQ(read_text(gallery / "report.md"), read_text(r.report()));
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(gallery))
    if (e.path().extension() == ".png") {
      ++pngs;
      EXPECT_TRUE(fs::is_directory(gallery / "data" / e.path().stem())) << e.path();
    }
  EXPECT_EQ(pngs, 14u);
  EXPECT_FALSE(fs::exists(tmp / "gallery.tmp"));
  const fs::path again = tmp / "again.md";
  const Cmd from = shell(quote(FJ_REPORT_EXE) + " --from-tables " + quote((gallery / "data" / "report").string()) +
                         " --out " + quote(again.string()));
  ASSERT_EQ(from.rc, 0) << from.out;
  EXPECT_EQ(read_text(again), read_text(gallery / "report.md"));
}

// The static method (issue 10) chosen by the preset: find_phic reads each compression's linear
// artifact instead of running shears, fit_g0_dz takes no shear at all, every product is made,
// the audit passes, and a second make runs nothing.
TEST_F(MakeDag, StaticMethodsRunTheWholeDagFromTheLinearArtifacts) {
  TempDir tmp;
  const Root r = copy_root(*base_, tmp);
  ASSERT_EQ(replace_in_file(r.params(), "\nfind_phic:\n", "\nfind_phic:\n  method: static\n"), 1u);
  ASSERT_EQ(replace_in_file(r.params(), "\nfit:\n", "\nfit:\n  g_lin_method: static\n"), 1u);
  const Cmd c = make(r, "figures");
  ASSERT_EQ(c.rc, 0) << c.out;
  std::size_t find_phic = 0, fits = 0;
  for (const auto& [key, job] : plan_list(r)) {
    if (job.stage != "find_phic" && job.stage != "fit_g0_dz") continue;
    const auto a = fj::store::read_artifact(r.results() / "store" / job.stage / (key + ".h5"));
    std::set<std::string> stages;
    for (const auto& in : a.provenance.input_keys)
      for (const char* stage : {"compress", "linear", "shear", "find_phic"})
        if (fs::exists(r.results() / "store" / stage / (in + ".h5"))) stages.insert(stage);
    if (job.stage == "find_phic") {
      ++find_phic;
      EXPECT_EQ(stages, (std::set<std::string>{"compress", "linear"})) << job.label;
    } else {
      ++fits;
      EXPECT_EQ(stages, (std::set<std::string>{"find_phic", "linear"})) << "no shear: " << job.label;
    }
  }
  EXPECT_GT(find_phic, 0u);
  EXPECT_EQ(fits, 1u);
  const Cmd audit = make(r, "audit");
  EXPECT_EQ(audit.rc, 0) << audit.out;
  const std::size_t n = events(r).size();
  ASSERT_EQ(make(r, "figures").rc, 0);
  EXPECT_EQ(events(r).size(), n) << "a second make ran something";
}

// Promise 8: values that would become make or shell syntax are refused before anything runs.
void expect_nothing_ran(const Root& r) {
  EXPECT_FALSE(fs::exists(r.log()));
  EXPECT_FALSE(fs::exists(r.results() / "smoke" / "dag.mk"));
  EXPECT_TRUE(files_under(r.results()).empty());
  for (const auto& f : files_under(r.dir)) EXPECT_NE(f.filename(), "pwned") << f;
  EXPECT_FALSE(fs::exists(fs::path(FJ_PROJECT_DIR) / "pwned"));
  EXPECT_FALSE(fs::exists(fs::path(FJ_BUILD_DIR) / "pwned"));
  EXPECT_FALSE(fs::exists(fs::current_path() / "pwned"));
}

TEST_F(MakeDag, ParamsValueThatIsShellIsRefused) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  ASSERT_EQ(replace_in_file(r.params(), "mu: [0.0, 0.01, " + kFig2Mu + "]",
                            "mu: [0.0, 0.01, $(shell touch pwned)]"),
            1u);
  const Cmd c = make(r, "figures");
  EXPECT_NE(c.rc, 0) << c.out;
  EXPECT_NE(c.out.find("compress.mu"), std::string::npos) << c.out;
  expect_nothing_ran(r);
}

TEST_F(MakeDag, PresetNameThatIsShellIsRefused) {
  const bool had_results = fs::exists(fs::path(FJ_PROJECT_DIR) / "results");
  for (const std::string preset : {"x; rm -rf results", "$(shell touch pwned)", "x`touch pwned`"}) {
    SCOPED_TRACE(preset);
    TempDir tmp;
    const Root r = fresh_root(tmp);
    const Cmd c = shell(make_command(r, "figures", "", preset));
    EXPECT_NE(c.rc, 0) << c.out;
    EXPECT_NE(c.out.find("PRESET"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("refused"), std::string::npos) << c.out;
    expect_nothing_ran(r);
  }
  EXPECT_EQ(fs::exists(fs::path(FJ_PROJECT_DIR) / "results"), had_results);
}

TEST_F(MakeDag, APresetWithoutAParamsFileListsThePresets) {
  TempDir tmp;
  const Root r = fresh_root(tmp);
  std::string c = make_command(r, "figures", "", "nope");
  const auto at = c.find(" PARAMS=");  // the default: params/nope.yaml, which does not exist
  c.erase(at, c.find(" RESULTS=") - at);
  const Cmd out = shell(c);
  EXPECT_NE(out.rc, 0) << out.out;
  EXPECT_NE(out.out.find("PRESET=nope: there is no params file params/nope.yaml; the presets are:"),
            std::string::npos) << out.out;
  EXPECT_NE(out.out.find(" quick "), std::string::npos) << out.out;
  EXPECT_EQ(out.out.find("No rule to make target"), std::string::npos) << out.out;
  expect_nothing_ran(r);
}

// Promise 10: make cost prints a line per stage and a total in CPU hours.
TEST_F(MakeDag, CostHasALinePerStageAndATotal) {
  const Cmd c = make(*base_, "cost");
  ASSERT_EQ(c.rc, 0) << c.out;
  for (const char* stage :
       {"generate", "compress", "linear", "shear", "find_phic", "fit_scaling", "fit_g0_dz"})
    EXPECT_TRUE(std::regex_search(c.out, std::regex(std::string("\\n  ") + stage + " +[0-9]+ +0 ")))
        << stage << " (nothing stale after the run):\n" << c.out;
  EXPECT_TRUE(std::regex_search(
      c.out, std::regex("total [0-9.e+]+ particle-steps and [0-9.e+-]+ s of static solves = "
                        "[0-9.e+-]+ CPU hours")))
      << c.out;
}

// make cost CORES=n: the wall clock on n cores lies between max(longest chain, work / n) and
// Graham's bound for make -jn, all from the same job durations: on one core both bounds are the
// CPU hours; on very many the lower bound is the longest chain.
TEST_F(MakeDag, CostBoundsTheWallClockAtACoreCount) {
  const std::regex cpu("= ([0-9.e+-]+) CPU hours"),
      wall("wall clock on ([0-9]+) core\\(s\\), one job per core: at least ([0-9.e+-]+) h "
           "\\(longest chain ([0-9.e+-]+) h, work / cores ([0-9.e+-]+) h\\), at most "
           "([0-9.e+-]+) h with make -j([0-9]+)"),
      chain("longest chain \\(([0-9]+) jobs\\): generate seed=[0-9]+ \\([0-9.e+-]+ h\\) -> ");
  for (const std::string cores : {"1", "2", "100000"}) {
    SCOPED_TRACE("CORES=" + cores);
    TempDir tmp;
    const Root r = fresh_root(tmp);  // nothing done: no "still to run" line
    const Cmd c = make(r, "cost", "CORES=" + cores + " THROUGHPUT=1e6");
    ASSERT_EQ(c.rc, 0) << c.out;
    std::smatch m, w;
    ASSERT_TRUE(std::regex_search(c.out, m, cpu)) << c.out;
    ASSERT_TRUE(std::regex_search(c.out, w, wall)) << c.out;
    EXPECT_TRUE(std::regex_search(c.out, chain)) << c.out;
    EXPECT_EQ(c.out.find("still to run on"), std::string::npos) << c.out;
    EXPECT_EQ(w[1], cores);
    EXPECT_EQ(w[6], cores);
    const double hours = std::stod(m[1]), lower = std::stod(w[2]), path = std::stod(w[3]),
                 per_core = std::stod(w[4]), upper = std::stod(w[5]);
    EXPECT_GT(path, 0.0);
    EXPECT_EQ(lower, std::max(path, per_core));
    EXPECT_LE(lower, upper);
    if (cores == "1") {
      EXPECT_EQ(lower, hours);
      EXPECT_EQ(upper, hours);
      EXPECT_GT(hours, path);  // smoke has work beside its longest chain
    }
    if (cores == "100000") {
      EXPECT_EQ(lower, path);
    }
  }
}

}  // namespace
