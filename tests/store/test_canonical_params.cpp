// Test 1: key canonicalisation. The same values give the same key whatever the YAML order,
// spacing or number spelling; each single changed value gives a different key.

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <functional>
#include <random>
#include <set>

#include "TestUtil.h"
#include "store/CanonicalParams.h"
#include "store/EventLog.h"
#include "store/Sha256.h"
#include "store/StorePaths.h"

namespace fj::store {
namespace {

namespace fs = std::filesystem;

const char* kBase = R"(
stage_label: shear
n: 4000
mu: 0.01
phi: 0.84
gamma0: 1.0e-7
omega: 1e-4
seed: 7
frictionless: false
note: null
protocol:
  t_relax_min: 1000.0
  t_threshold: 1e-8
  steps: [100, 200, 0.5]
gammas: [1e-8, 1e-7, 1e-6]
samples:
  - {seed: 1, label: a}
  - {seed: 2, label: b}
)";

std::string key_of(const std::string& yaml) {
  return compute_key("shear", 3, YAML::Load(yaml), {});
}

bool is_float_text(const std::string& s) {
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && s.find_first_of(".eE") != std::string::npos;
}

TEST(CanonicalParams, ReorderedReformattedRespelledGiveTheSameKey) {
  const std::string base = key_of(kBase);
  const std::vector<std::string> variants = {
      // Keys in another order, nested ones too; flow style; other spacing and comments.
      R"(samples: [{label: a, seed: 1}, {label: "b", seed: 2}]
gammas: [0.00000001, 1.0E-7, 0.000001]   # respelled
protocol: {steps: [100, 200, 5e-1], t_threshold: 0.00000001, t_relax_min: 1e3}
omega:    0.0001
note: ~
frictionless: False
seed: +7
gamma0: 1e-07
phi: .84
mu: 1.0e-2
n: 04000
stage_label: 'shear'
)",
      R"({"n": 4000, "mu": 0.010, "phi": 0.840, "gamma0": 100e-9, "omega": 10e-5, "seed": 7,
"frictionless": FALSE, "note": null, "stage_label": "shear",
"protocol": {"t_relax_min": 1000., "t_threshold": 1E-8, "steps": [+100, 200, 0.50]},
"gammas": [1e-8, 1e-7, 1e-6], "samples": [{"seed": 1, "label": "a"}, {"seed": 2, "label": "b"}]})",
  };
  for (const auto& v : variants) EXPECT_EQ(key_of(v), base) << v;
}

// Every scalar leaf of the base, changed one at a time, gives its own new key.
TEST(CanonicalParams, EachSingleChangedValueGivesANewKey) {
  const std::string base = key_of(kBase);
  std::set<std::string> keys{base};
  std::size_t leaves = 0;
  // Visits the leaves of a fresh copy of the base, calling mutate on the idx-th one.
  std::function<bool(YAML::Node, std::size_t&, std::size_t)> mutate_leaf =
      [&](YAML::Node node, std::size_t& count, std::size_t idx) -> bool {
    if (node.IsMap()) {
      for (auto kv : node)
        if (mutate_leaf(kv.second, count, idx)) return true;
      return false;
    }
    if (node.IsSequence()) {
      for (std::size_t k = 0; k < node.size(); ++k)
        if (mutate_leaf(node[k], count, idx)) return true;
      return false;
    }
    if (count++ != idx) return false;
    const std::string s = node.IsNull() ? "" : node.Scalar();
    if (node.IsNull()) {
      node = 0;
    } else if (s == "false") {
      node = "true";
    } else if (is_float_text(s)) {
      // The smallest change there is: one ulp.
      char buf[64];
      auto r = std::to_chars(buf, buf + 64, std::nextafter(std::stod(s), 1e300),
                             std::chars_format::scientific);
      node = std::string(buf, r.ptr);
    } else if (!s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])))) {
      node = std::stoll(s) + 1;
    } else {
      node = s + "x";
    }
    return true;
  };
  for (std::size_t idx = 0;; ++idx) {
    YAML::Node copy = YAML::Load(kBase);
    std::size_t count = 0;
    if (!mutate_leaf(copy, count, idx)) break;
    ++leaves;
    const std::string k = compute_key("shear", 3, copy, {});
    EXPECT_TRUE(keys.insert(k).second) << "leaf " << idx << " did not change the key:\n"
                                       << canonical_params(copy);
  }
  EXPECT_EQ(leaves, 21u);  // every leaf of kBase was visited
  // Structure changes too: a removed key, an added key, a list in another order.
  YAML::Node removed = YAML::Load(kBase);
  removed.remove("seed");
  YAML::Node added = YAML::Load(kBase);
  added["extra"] = 1;
  YAML::Node swapped = YAML::Load(kBase);
  swapped["gammas"] = YAML::Load("[1e-7, 1e-8, 1e-6]");
  for (const auto& n : {removed, added, swapped})
    EXPECT_TRUE(keys.insert(compute_key("shear", 3, n, {})).second) << canonical_params(n);
}

TEST(CanonicalParams, StageVersionAndInputsEnterTheKey) {
  const YAML::Node p = YAML::Load(kBase);
  const std::string a = Sha256::of("a"), b = Sha256::of("b");
  std::set<std::string> keys = {
      compute_key("shear", 3, p, {}),     compute_key("compress", 3, p, {}),
      compute_key("shear", 4, p, {}),     compute_key("shear", 3, p, {a}),
      compute_key("shear", 3, p, {a, b}), compute_key("shear", 3, p, {b, a}),
  };
  EXPECT_EQ(keys.size(), 6u);
}

// The documented decisions: integers stay integers, quoted scalars are strings.
TEST(CanonicalParams, TypesFollowTheYamlSpelling) {
  EXPECT_NE(key_of("n: 4000"), key_of("n: 4000.0"));
  EXPECT_EQ(key_of("n: 4000.0"), key_of("n: 4e3"));
  EXPECT_EQ(key_of("n: 4000"), key_of("n: +04000"));
  EXPECT_NE(key_of("x: 0.1"), key_of("x: '0.1'"));
  EXPECT_EQ(key_of("x: '0.1'"), key_of("x: \"0.1\""));
  EXPECT_NE(key_of("x: true"), key_of("x: 'true'"));
  EXPECT_NE(key_of("x: null"), key_of("x: 'null'"));
  EXPECT_NE(key_of("x: 0.0"), key_of("x: -0.0"));
  EXPECT_EQ(key_of("x: !!float 1"), key_of("x: 1.0"));
  EXPECT_THROW(key_of("{1: a, '1': b}"), std::invalid_argument);
  EXPECT_THROW(key_of("n: 99999999999999999999"), std::invalid_argument);
  EXPECT_THROW(key_of("x: !custom 1"), std::invalid_argument);
}

// A number reads as params/Number.h reads it, the one rule: the YAML numbers that no params file
// or --set can hold (hexadecimal, octal, infinite, not a number) are refused, not keyed as
// something else (a string "0x1f", or 31 beside a params file that refuses it).
TEST(CanonicalParams, ANumberThatTheParamsCannotReadIsRefused) {
  for (const char* text : {"x: 0x1f", "x: 0o17", "x: .inf", "x: -.inf", "x: +.INF", "x: .nan",
                           "x: !!int 0x1f", "x: !!float .nan", "x: 1e999"}) {
    try {
      key_of(text);
      ADD_FAILURE() << text << " was keyed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("params/Number.h"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(key_of("x: 1e8"), key_of("x: 100000000.0")) << "a whole real stays a real";
  EXPECT_NE(key_of("x: 1e8"), key_of("x: 100000000"));
}

TEST(CanonicalParams, CanonicalTextIsExactAndVersioned) {
  const YAML::Node p = YAML::Load("{b: [1, 0.5, x, 'y z'], a: {d: ~, c: true}, e: 1e-300}");
  EXPECT_EQ(canonical_params(p), R"({"a":{"c":true,"d":null},"b":[1,5e-01,"x","y z"],"e":1e-300})");
  const std::string text = key_text("shear", 2, p, {std::string(64, 'a')});
  EXPECT_EQ(text.rfind("fricjam-key-scheme 1\n", 0), 0u);
  EXPECT_EQ(text, std::string("fricjam-key-scheme 1\nstage \"shear\"\nalgorithm_version 2\n") +
                      "params " + canonical_params(p) + "\ninputs [\"" + std::string(64, 'a') +
                      "\"]\n");
  EXPECT_EQ(compute_key("shear", 2, p, {std::string(64, 'a')}), Sha256::of(text));
}

// The canonical text and the readable YAML parse back to the same canonical text.
TEST(CanonicalParams, CanonicalTextAndReadableYamlAreFixedPoints) {
  const std::vector<std::string> inputs = {
      kBase,
      "{}",
      "[]",
      "x: {}",
      "x: []",
      R"({s: "with \"quotes\", a colon: and\na newline", u: "ünïcode", t: "true", n: "1e5",
          e: "", z: [~, .5, -1., 31, 15, -9223372036854775808]})"};
  for (const auto& in : inputs) {
    const YAML::Node p = YAML::Load(in);
    const std::string c = canonical_params(p);
    EXPECT_EQ(canonical_params(YAML::Load(c)), c) << in;
    EXPECT_EQ(canonical_params(YAML::Load(params_yaml(p))), c) << params_yaml(p);
  }
}

// Shortest round-trip: the printed double reads back to the same bits.
TEST(CanonicalParams, DoublesRoundTripBitwise) {
  std::mt19937_64 rng(42);
  for (int k = 0; k < 2000; ++k) {
    const double d = std::bit_cast<double>(rng());
    if (!std::isfinite(d)) continue;
    const std::string c = canonical_params(YAML::Load(std::string("x: ") + [&] {
      char buf[64];
      auto r = std::to_chars(buf, buf + 64, d, std::chars_format::scientific, 16);
      return std::string(buf, r.ptr);
    }()));
    const std::string num = c.substr(5, c.size() - 6);  // {"x":NUM}
    double back = 0;
    std::from_chars(num.data(), num.data() + num.size(), back);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(d)) << num;
    EXPECT_NE(num.find('e'), std::string::npos) << "a double must not read like an integer";
  }
}

// Execution settings are recorded but never enter the key.
TEST(CanonicalParams, ExecutionSettingsDoNotEnterTheKey) {
  test::TempDir root;
  ExecutionSettings one, many;
  one.threads = 1;
  many.threads = 8;
  many.verbosity = 3;
  many.extra["output"] = "/somewhere/else";
  StageRun a(root.path(), "shear", 1, YAML::Load(kBase), {}, one);
  StageRun b(root.path(), "shear", 1, YAML::Load(kBase), {}, many);
  EXPECT_EQ(a.key(), b.key());
  EXPECT_EQ(a.key(), compute_key("shear", 1, YAML::Load(kBase), {}));
  a.fail("test");
  b.fail("test");
  const auto lines = EventLog(log_path(root.path())).read();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE((*lines[1].event)["execution"].get<std::string>().find("threads: 8"),
            std::string::npos);
}

}  // namespace
}  // namespace fj::store
