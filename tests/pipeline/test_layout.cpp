// Every artifact says its layout (pipeline/artifacts/Layout.h, docs/store.md "Layouts"): each writer stamps
// its kind and version, each reader refuses another naming the file and both layouts, and a file
// written before layouts were recorded reads as version 1 of its kind.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "pipeline/artifacts/CompressArtifact.h"
#include "pipeline/paths/CompressCheckpoint.h"
#include "pipeline/artifacts/GenerateArtifact.h"
#include "pipeline/cli/InputError.h"
#include "pipeline/artifacts/Layout.h"
#include "pipeline/artifacts/PhicArtifact.h"
#include "pipeline/artifacts/ShearArtifact.h"
#include "store/FitResult.h"
#include "store/Table.h"

namespace fj::pipeline {
namespace {

dem::SystemState one_disk() {
  dem::SystemState s;
  s.particles.add(0.5, 0.5, 1.0);
  s.box.L = 4.0;
  return s;
}

store::Artifact artifact(const std::string& stage, store::Content content,
                         const std::string& params = "{}") {
  store::Artifact a;
  a.file = "store/" + stage + "/k.h5";
  a.provenance.stage = stage;
  a.provenance.key = "k";
  a.provenance.parameters = params;
  a.provenance.input_keys = {"input-key"};
  a.content = std::move(content);
  return a;
}

std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(Layout, EachWriterStampsItsKindAndVersion) {
  store::Content generated, compressed;
  put_generated(generated, one_disk());
  EXPECT_EQ(generated.layout(), "generate 1");
  put_compress_state(compressed, 0, one_disk());
  put_compress_index(compressed, {{0.8, 3.0, 3.2, 1e-4}});
  EXPECT_EQ(compressed.layout(), "compress 1");
  store::Content converted;
  put_converted(converted, one_disk());
  EXPECT_EQ(converted.layout(), "convert 1");
  PhicResult r;
  r.trials = {{0, 0.84, 1e-2, 0.0, PhicPhase::kStatic, 4.0, 4.1}};
  store::Content phic;
  put_phic(phic, r);
  EXPECT_EQ(phic.layout(), "find_phic 2");
}

TEST(Layout, AReaderRefusesAnotherVersionOrKindNamingTheFileAndBothLayouts) {
  store::Content c;
  put_compress_state(c, 0, one_disk());
  put_compress_index(c, {{0.8, 3.0, 3.2, 1e-4}});
  c.set_layout("compress 2");  // a newer writer's
  const std::string newer = refusal([&] { compress_input(artifact("compress", c, "{compress: {mu: 0.1}}")); });
  EXPECT_NE(newer.find("store/compress/k.h5"), std::string::npos) << newer;
  EXPECT_NE(newer.find("'compress 2'"), std::string::npos) << newer;
  EXPECT_NE(newer.find("'compress 1'"), std::string::npos) << newer;
  c.set_layout("shear 1");  // the stage says compress, the data another kind
  EXPECT_NE(refusal([&] { compress_input(artifact("compress", c, "{compress: {mu: 0.1}}")); })
                .find("'shear 1'"),
            std::string::npos);
  c.set_layout("compress one");
  EXPECT_NE(refusal([&] { compress_input(artifact("compress", c, "{compress: {mu: 0.1}}")); })
                .find("'compress one'"),
            std::string::npos);
  // Issue 40: "compress 01" was read as "compress 1". A layout has one spelling.
  for (const std::string other : {"compress 01", "compress +1", "compress 1 ", "compress  1"}) {
    c.set_layout(other);
    EXPECT_NE(refusal([&] { compress_input(artifact("compress", c, "{compress: {mu: 0.1}}")); })
                  .find("'" + other + "'"),
              std::string::npos)
        << other;
  }
}

// find_phic and shear artifacts are made from one compression: another stage, no input or more
// than two inputs is refused naming the file, its stage and its input count, before the layout.
TEST(Layout, AKindMadeFromACompressionNeedsItsCompressArtifactAsFirstInput) {
  store::Content c;
  for (const char* stage : {"find_phic", "shear"}) {
    const auto read = [&](const store::Artifact& a) {
      return refusal([&] {
        if (std::string(stage) == "shear") (void)shear_input(a);
        else (void)phic_input(a);
      });
    };
    store::Artifact other = artifact("linear", c);
    other.file = std::string("store/") + stage + "/k.h5";
    EXPECT_EQ(read(other), other.file.string() + " is not a " + stage +
                               " artifact with its compress artifact as first input (stage linear, 1 inputs)");
    store::Artifact none = artifact(stage, c);
    none.provenance.input_keys.clear();
    EXPECT_NE(read(none).find("(stage " + std::string(stage) + ", 0 inputs)"), std::string::npos) << read(none);
    store::Artifact three = artifact(stage, c);
    three.provenance.input_keys = {"a", "b", "c"};
    EXPECT_NE(read(three).find(", 3 inputs)"), std::string::npos) << read(three);
  }
}

// A compress checkpoint of layout 1 (or none) holds a cursor whose state dropped the springs
// of pairs just come apart: it cannot go on bitwise, so it is refused, saying what to do.
TEST(Layout, ACompressCheckpointOfAnOlderCursorIsRefused) {
  protocol::CompressCursor cursor;
  cursor.k = 3;
  cursor.state = one_disk();
  cursor.state.particles.add(1.6, 0.5, 1.0);
  cursor.state.contacts.push_back({0, 1, 0.25});  // apart (1.1 > 1), with its spring
  store::Content checkpoint = compress_checkpoint(store::Content{}, {}, cursor);
  EXPECT_EQ(checkpoint.layout(), "compress-checkpoint 2");
  const CompressSoFar read = read_compress_checkpoint(checkpoint);
  EXPECT_EQ(read.cursor.k, 3);
  ASSERT_EQ(read.cursor.state.contacts.size(), 1u) << "the spring of a pair apart is kept";
  EXPECT_EQ(read.cursor.state.contacts[0].delta, 0.25);
  for (const std::string old : {"compress-checkpoint 1", ""}) {
    checkpoint.set_layout(old);
    try {
      read_compress_checkpoint(checkpoint);
      ADD_FAILURE() << "read a checkpoint of layout '" << old << "'";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("remove the checkpoint"), std::string::npos) << e.what();
    }
  }
}

TEST(Layout, AFileWithoutALayoutReadsAsVersionOneOfItsKind) {
  // find_phic 1: before layouts, with G_th among its scalars (now the key's find_phic.G_th).
  PhicResult r;
  r.phi_c = 0.84;
  r.trials = {{0, 0.84, 1e-2, 0.0, PhicPhase::kStatic, 4.0, 4.1}};
  store::Content c;
  put_phic(c, r);
  c.set_layout("");
  store::FitResult scalars = store::get_fit(c, "fit/scalars");
  scalars.add("G_th", 2e-3, 0.0);
  store::Units units;
  for (const auto& v : scalars.values) units[v.name] = "1";
  store::put_fit(c, "fit/scalars", scalars, units);
  const store::Artifact old = artifact("find_phic", c);
  EXPECT_EQ(phic_input(old).g_th, 2e-3) << "layout 1's own G_th";
  EXPECT_EQ(phic_result(old).g_th, 2e-3);
  EXPECT_EQ(require_layout(old, kPhicLayout), 1);

  // A kind whose reader no longer reads version 1 refuses a file without a layout.
  const Layout only_three{"find_phic", 3, 3};
  EXPECT_NE(refusal([&] { require_layout(old, only_three); }).find("not recorded"),
            std::string::npos);
  store::Content two = c;
  two.set_layout("find_phic 2");
  EXPECT_EQ(require_layout(artifact("find_phic", two), kPhicLayout), 2);
}

}  // namespace
}  // namespace fj::pipeline
