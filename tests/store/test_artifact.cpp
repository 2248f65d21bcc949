// Test 3: tampering. A byte flipped inside any dataset of an artifact (found through
// H5Dget_offset, so the data itself and not only the header) makes reading fail and the audit
// exit non-zero naming the file; the same for a figure. Plus the other reading checks.

#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "store/Artifact.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

fs::path make_state_artifact(const fs::path& root) {
  StageRun run(root, "compress", 1, YAML::Load("{mu: 0.01, phi: 0.84}"), {});
  run.finish(test::state_content(64, 40, 9));
  return run.output_path();
}

TEST(Artifact, AnInfiniteNumberIsNeverPublishedAndTheRunFails) {
  for (const bool in_attribute : {false, true}) {
    TempDir root;
    Content c = test::state_content(64, 40, 9);
    c.put("fit/scalars/G", std::vector<double>{0.5, std::nan(""), 2.0});  // NaN: not measured
    EXPECT_NO_THROW(require_finite(c));
    if (in_attribute) c.set_attribute("fit/scalars/G", "error", -HUGE_VAL);
    else c.put("fit/scalars/G", std::vector<double>{0.5, std::nan(""), HUGE_VAL});
    StageRun run(root.path(), "shear", 1, YAML::Load("{gamma0: 4.9e-324}"), {});
    const fs::path out = run.output_path();
    try {
      run.finish(c);
      FAIL() << "an infinity was published";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(in_attribute ? "fit/scalars/G attribute error[0] = -inf"
                                       : "fit/scalars/G[2] = inf"), std::string::npos)
          << what;
    }
    EXPECT_FALSE(fs::exists(out)) << "nothing under the artifact's name";
  }
}

TEST(Artifact, ReadVerifiesAnUntouchedFile) {
  TempDir root;
  const fs::path file = make_state_artifact(root.path());
  EXPECT_NO_THROW(read_artifact(file));
  EXPECT_TRUE(verify_artifact(load_artifact(file)).empty());
  const auto r = test::audit(root.path(), "--all");
  EXPECT_EQ(r.rc, 0) << r.out;
}

TEST(Artifact, AByteFlippedInsideAnyDatasetIsRefusedAndAudited) {
  TempDir root;
  const fs::path file = make_state_artifact(root.path());
  const Content content = read_artifact(file).content;
  const fs::path pristine = root / "pristine.h5";
  fs::copy_file(file, pristine);
  std::size_t tampered = 0;
  for (const auto& [path, ds] : content.datasets()) {
    if (ds.byte_size() == 0) continue;
    fs::copy_file(pristine, file, fs::copy_options::overwrite_existing);
    const haddr_t offset = test::dataset_offset(file, path);
    ASSERT_NE(offset, HADDR_UNDEF) << path;
    test::flip_byte(file, offset + ds.byte_size() / 2);  // the middle of the data
    try {
      read_artifact(file);
      ADD_FAILURE() << "a flipped byte in " << path << " was not detected";
    } catch (const ArtifactError& e) {
      EXPECT_EQ(e.file(), file);
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("content hash mismatch"), std::string::npos);
    }
    ++tampered;
  }
  EXPECT_GE(tampered, 15u);
  // The audit, on the last tampered file: exit 1, the file named, in both outputs.
  fs::remove(pristine);
  const auto all = test::audit(root.path(), "--all");
  EXPECT_EQ(all.rc, 1) << all.out;
  EXPECT_NE(all.out.find(file.string()), std::string::npos) << all.out;
  EXPECT_NE(all.out.find("artifact_modified"), std::string::npos) << all.out;
  const auto one = test::audit(root.path(), test::quote(file.string()));
  EXPECT_EQ(one.rc, 1) << one.out;
  EXPECT_NE(one.out.find(file.filename().string()), std::string::npos) << one.out;
  int rc = 0;
  const auto report = test::audit_json(root.path(), "--all", &rc);
  EXPECT_EQ(rc, 1);
  const auto f = test::findings(report, "artifact_modified");
  ASSERT_EQ(f.size(), 1u) << report.dump(2);
  EXPECT_EQ(f[0]["subject"], file.string());
  EXPECT_EQ(f[0]["severity"], "error");
}

TEST(Artifact, AByteFlippedInAFigureIsAudited) {
  TempDir dir;
  const fs::path root = dir / "results";
  const fs::path file = make_state_artifact(root);
  const fs::path figure = dir / "figures" / "fig1.png";
  test::write_file(figure, std::string(4096, '\x42'));
  record_rendered(root, figure, {file.stem().string()});
  const auto ok = test::audit(root, test::quote(figure.string()));
  EXPECT_EQ(ok.rc, 0) << ok.out;
  test::flip_byte(figure, 2000);
  const auto all = test::audit(root, "--all");
  EXPECT_EQ(all.rc, 1) << all.out;
  EXPECT_NE(all.out.find("figure_modified"), std::string::npos) << all.out;
  EXPECT_NE(all.out.find(figure.string()), std::string::npos) << all.out;
  const auto one = test::audit(root, test::quote(figure.string()));
  EXPECT_EQ(one.rc, 1) << one.out;
  EXPECT_NE(one.out.find("fig1.png"), std::string::npos) << one.out;
  // The figure is recorded relative to the project folder, not as an absolute path.
  EXPECT_NE(test::read_lines(log_path(root)).back().find("\"figure\":\"figures/fig1.png\""),
            std::string::npos);
}

TEST(Artifact, AFileUnderAnotherKeysNameIsRefused) {
  TempDir root;
  const fs::path file = make_state_artifact(root.path());
  const fs::path other = file.parent_path() / (std::string(64, 'a') + ".h5");
  fs::copy_file(file, other);
  try {
    read_artifact(other);
    ADD_FAILURE() << "a file under another key's name was read";
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("does not match its key"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(other.string()), std::string::npos);
  }
}

TEST(Artifact, EditedParametersAttributeIsRefused) {
  TempDir root;
  const fs::path file = make_state_artifact(root.path());
  {  // Rewrite the `parameters` attribute in place, as a hand edit with h5py would.
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t g = H5Gopen2(f, "/", H5P_DEFAULT);
    H5Adelete(g, "parameters");
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(g, "parameters", t, s, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "mu: 0.02\nphi: 0.84\n";
    H5Awrite(a, t, &text);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    H5Gclose(g);
    H5Fclose(f);
  }
  try {
    read_artifact(file);
    ADD_FAILURE() << "edited parameters were not detected";
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("does not follow"), std::string::npos) << e.what();
  }
}

TEST(Artifact, GarbageIsRefusedNamingTheFile) {
  TempDir root;
  const fs::path file = artifact_path(root.path(), "compress", std::string(64, 'b'));
  test::write_file(file, "not hdf5");
  try {
    read_artifact(file);
    ADD_FAILURE();
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(Artifact, WriteReplacesAtomicallyAndLeavesNoTemporary) {
  TempDir root;
  const fs::path file = make_state_artifact(root.path());
  const fs::path again = make_state_artifact(root.path());  // same key: rewritten
  EXPECT_EQ(file, again);
  for (const auto& e : fs::directory_iterator(file.parent_path()))
    EXPECT_FALSE(is_temporary_name(e.path())) << e.path();
  EXPECT_NO_THROW(read_artifact(file));
}

}  // namespace
}  // namespace fj::store
