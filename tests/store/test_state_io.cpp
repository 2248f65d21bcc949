// Test 2: a state with contacts round-trips bitwise through an artifact, as do tables and fit
// results; h5dump and h5ls read the files; every provenance attribute is recorded.

#include "common/Skip.h"
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <regex>

#include "TestUtil.h"
#include "store/Artifact.h"
#include "store/BuildInfo.h"
#include "store/CanonicalParams.h"
#include "store/FitResult.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"
#include "store/Table.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expect_same_content(const Content& a, const Content& b) {
  ASSERT_EQ(a.datasets().size(), b.datasets().size());
  for (const auto& [path, ds] : a.datasets()) {
    ASSERT_TRUE(b.has(path)) << path;
    const Dataset& other = b.at(path);
    EXPECT_EQ(ds.shape, other.shape) << path;
    EXPECT_STREQ(ds.dtype(), other.dtype()) << path;
    ASSERT_EQ(ds.byte_size(), other.byte_size()) << path;
    EXPECT_EQ(std::memcmp(ds.bytes(), other.bytes(), ds.byte_size()), 0) << path;
  }
  EXPECT_EQ(a.attributes(), b.attributes());
}

TEST(StateIO, StateWithContactsRoundTripsBitwise) {
  test::TempDir root;
  const dem::SystemState s = test::random_state(257, 500, 3);
  Content written;
  put_state(written, s);
  StageRun run(root.path(), "compress", 1, YAML::Load("{mu: 0.01, phi: 0.84}"), {});
  run.finish(written);

  const Artifact art = read_artifact(run.output_path());
  expect_same_content(written, art.content);
  const dem::SystemState r = get_state(art.content);
  const auto& p = s.particles;
  const auto& q = r.particles;
  EXPECT_TRUE(same_bits(p.x, q.x));
  EXPECT_TRUE(same_bits(p.y, q.y));
  EXPECT_TRUE(same_bits(p.px, q.px));
  EXPECT_TRUE(same_bits(p.py, q.py));
  EXPECT_TRUE(same_bits(p.spin, q.spin));
  EXPECT_TRUE(same_bits(p.diameter, q.diameter));
  EXPECT_TRUE(same_bits(p.mass, q.mass));
  EXPECT_TRUE(same_bits(p.inertia, q.inertia));
  EXPECT_TRUE(std::signbit(q.px[0]));  // -0.0 kept
  EXPECT_EQ(q.px[1], 4.9e-324);        // a subnormal kept
  EXPECT_EQ(std::memcmp(&s.box, &r.box, sizeof s.box), 0);
  EXPECT_EQ(std::memcmp(&s.dt, &r.dt, sizeof s.dt), 0);
  EXPECT_EQ(std::memcmp(&s.time_origin, &r.time_origin, sizeof s.dt), 0);
  EXPECT_EQ(s.step, r.step);
  ASSERT_EQ(s.contacts.size(), r.contacts.size());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    EXPECT_EQ(s.contacts[k].i, r.contacts[k].i);
    EXPECT_EQ(s.contacts[k].j, r.contacts[k].j);
    EXPECT_EQ(std::memcmp(&s.contacts[k].delta, &r.contacts[k].delta, sizeof(double)), 0);
  }
  EXPECT_EQ(art.content.get_scalar_double("observables/phi"), s.packing_fraction());
  EXPECT_EQ(content_hash(art.content), art.provenance.content_hash);
}

TEST(StateIO, EmptyContactListRoundTrips) {
  test::TempDir root;
  dem::SystemState s = test::random_state(4, 0, 5);
  Content c;
  put_state(c, s);
  StageRun run(root.path(), "generate", 1, YAML::Load("{n: 4}"), {});
  run.finish(c);
  const auto r = get_state(read_artifact(run.output_path()).content);
  EXPECT_TRUE(r.contacts.empty());
  EXPECT_EQ(r.particles.size(), 4u);
}

TEST(StateIO, TablesAndFitsRoundTrip) {
  test::TempDir root;
  Table series({"time", "strain", "shear_stress", "pressure", "Z", "sliding_fraction"});
  for (int k = 0; k < 100; ++k) {
    const double t = 0.05 * k;
    series.add_row({t, 1e-7 * (1 - std::cos(1e-4 * t)), 1e-9 * std::sin(t), 0.01 + 1e-3 * t,
                    3.1 + 1e-3 * k, 0.01 * (k % 7)});
  }
  FitResult fit;
  fit.add("b1", 1.0, 0.02);
  fit.add("b2", 0.9, 0.02);
  fit.add("chi2", 12.5, std::nan(""));
  Content c;
  put_table(c, "observables/shear", series,
            {{"time", "tau"}, {"strain", "1"}, {"shear_stress", "k_n"}, {"pressure", "k_n"},
             {"Z", "1"}, {"sliding_fraction", "1"}});
  put_fit(c, "fits/scaling", fit, {{"b1", "1"}, {"b2", "1"}, {"chi2", "1"}});
  StageRun run(root.path(), "fit_scaling", 1, YAML::Load("{x: 1}"), {});
  run.finish(c);
  const Artifact art = read_artifact(run.output_path());
  expect_same_content(c, art.content);
  const Table t = get_table(art.content, "observables/shear");
  EXPECT_EQ(t.names(), series.names());
  for (const auto& name : t.names()) EXPECT_TRUE(same_bits(t.column(name), series.column(name)));
  const FitResult f = get_fit(art.content, "fits/scaling");
  ASSERT_EQ(f.values.size(), 3u);
  EXPECT_EQ(f.at("b2").value, 0.9);
  EXPECT_EQ(f.at("b2").error, 0.02);
  EXPECT_TRUE(std::isnan(f.at("chi2").error));
}

TEST(StateIO, H5dumpAndH5lsReadTheFile) {
  if (test::run("command -v h5dump && command -v h5ls").rc != 0) FJ_SKIP_UNLESS_CI("no hdf5-tools (h5dump, h5ls): install Debian's hdf5-tools");
  test::TempDir root;
  Content c;
  put_state(c, test::random_state(10, 5, 1));
  put_table(c, "observables/shear", Table({"time", "strain"}), {{"time", "tau"}, {"strain", "1"}});
  StageRun run(root.path(), "compress", 1, YAML::Load("{mu: 0.1}"), {});
  run.finish(c);
  const std::string f = test::quote(run.output_path().string());
  const auto dump = test::run("h5dump " + f);
  EXPECT_EQ(dump.rc, 0) << dump.out;
  EXPECT_NE(dump.out.find("ATTRIBUTE \"content_hash\""), std::string::npos);
  EXPECT_NE(dump.out.find("ATTRIBUTE \"parameters\""), std::string::npos);
  const auto ls = test::run("h5ls -r " + f);
  EXPECT_EQ(ls.rc, 0) << ls.out;
  EXPECT_TRUE(
      std::regex_search(ls.out, std::regex(R"(/particles/all/position +Dataset \{10, 2\})")))
      << ls.out;
  EXPECT_TRUE(
      std::regex_search(ls.out, std::regex(R"(/connectivity/contacts/delta +Dataset \{5\})")))
      << ls.out;
  EXPECT_NE(ls.out.find("/h5md"), std::string::npos) << ls.out;
}

TEST(StateIO, EveryProvenanceAttributeIsRecorded) {
  test::TempDir root;
  ExecutionSettings exec;
  exec.threads = 2;
  const std::string input = Sha256::of("some input");
  StageRun run(root.path(), "shear", 5, YAML::Load("{mu: 1e-2, n: 16}"), {input}, exec);
  run.finish(test::state_content(16, 4, 2));
  const Provenance p = read_artifact(run.output_path()).provenance;
  EXPECT_EQ(p.key, run.key());
  EXPECT_TRUE(is_sha256_hex(p.content_hash));
  EXPECT_EQ(p.stage, "shear");
  EXPECT_EQ(p.algorithm_version, 5);
  EXPECT_EQ(canonical_params(YAML::Load(p.parameters)), R"({"mu":1e-02,"n":16})");
  EXPECT_EQ(Sha256::of(p.key_text), p.key);
  EXPECT_EQ(p.input_keys, std::vector<std::string>{input});
  EXPECT_EQ(p.run, run.run_id());
  EXPECT_EQ(p.git_commit, build_info().git_commit);
  EXPECT_EQ(p.git_dirty, build_info().git_dirty);
  EXPECT_FALSE(p.compiler.empty());
  EXPECT_NE(p.flags.find("-ffp-contract=off"), std::string::npos) << p.flags;
  EXPECT_EQ(p.threads, 2);
  EXPECT_NE(p.execution.find("threads: 2"), std::string::npos);
  EXPECT_EQ(p.host, host_name());
  EXPECT_LE(p.start_time, p.end_time);
  EXPECT_GE(p.wall_seconds, 0.0);
  EXPECT_EQ(p.executable, executable_path().string());
  EXPECT_EQ(p.executable_sha256, Sha256::of_file(executable_path()));
  EXPECT_EQ(run.output_path(), artifact_path(root.path(), "shear", run.key()));
}

}  // namespace
}  // namespace fj::store
