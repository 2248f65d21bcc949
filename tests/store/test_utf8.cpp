// Paths and host names that are not UTF-8 (issue 24): one encoding in the log and the artifact,
// so that the audit does not call an untouched artifact edited.

#include <gtest/gtest.h>

#include "TestUtil.h"
#include "store/StageRun.h"
#include "store/Utf8.h"

namespace fj::store {
namespace {

using test::TempDir;

TEST(Utf8, ValidTextPassesAndEveryOtherByteIsEscaped) {
  EXPECT_EQ(utf8_escaped("results/quick"), "results/quick");
  EXPECT_EQ(utf8_escaped("r\xc3\xa9sultats \xe2\x82\xac \xf0\x9f\x98\x80"),
            "r\xc3\xa9sultats \xe2\x82\xac \xf0\x9f\x98\x80");  // é, €, an emoji
  EXPECT_EQ(utf8_escaped("r\xe9sults"), "r\\xE9sults");            // Latin-1 é
  EXPECT_EQ(utf8_escaped("\xff"), "\\xFF");
  EXPECT_EQ(utf8_escaped("\xc0\xaf"), "\\xC0\\xAF");                 // an overlong '/'
  EXPECT_EQ(utf8_escaped("\xed\xa0\x80"), "\\xED\\xA0\\x80");        // a surrogate
  EXPECT_EQ(utf8_escaped("\xe2\x82"), "\\xE2\\x82");                 // cut short
  EXPECT_EQ(utf8_escaped(utf8_escaped("a\xe9")), utf8_escaped("a\xe9")) << "escaped text is UTF-8";
}

TEST(Utf8, ARootThatIsNotUtf8AuditsClean) {
  // The execution settings name the params file and the root: with a byte that is not UTF-8 the
  // log used to hold U+FFFD where the artifact kept the byte.
  for (const char* odd : {"r\xe9sults", "x\xff/params.yaml"}) {
    TempDir root;
    ExecutionSettings e;
    e.extra = YAML::Node(YAML::NodeType::Map);
    e.extra["root"] = std::string(odd);
    e.extra["params_file"] = std::string(odd);
    StageRun run(root.path(), "generate", 1, YAML::Load("{seed: 1}"), {}, e);
    run.finish(test::state_content(16, 4, 1));
    int rc = -1;
    const auto report = test::audit_json(root.path(), "--all", &rc);
    EXPECT_EQ(rc, 0) << report.dump(2);
    EXPECT_EQ(report["errors"], 0) << report.dump(2);
  }
}

}  // namespace
}  // namespace fj::store
