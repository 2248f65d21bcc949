// Bad numbers and bad params files are refused by the stage executables before any work: exit
// code 2, a message naming the option (or file:line:key) and the allowed range, and nothing in
// the store or the event log (issue 12, points 1, 2 and 6; docs/faults.md, "Input validation").
// The refusals are tried against real inputs (a smoke generate and compress artifact), so that
// a value that slipped through would run and log, not fail for want of an input.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "StageTestUtil.h"
#include "store/StorePaths.h"

namespace fj::stages::test {
namespace {

// Every file under the store, and the event log's bytes: what a refusal must leave as it was.
struct StoreSnapshot {
  std::vector<std::string> files;
  std::string log;
  bool operator==(const StoreSnapshot&) const = default;
};

StoreSnapshot snapshot(const fs::path& root) {
  StoreSnapshot s;
  if (fs::exists(store::store_dir(root)))
    for (const auto& e : fs::recursive_directory_iterator(store::store_dir(root)))
      s.files.push_back(e.path().string());
  std::sort(s.files.begin(), s.files.end());
  std::ifstream in(store::log_path(root), std::ios::binary);
  s.log.assign(std::istreambuf_iterator<char>(in), {});
  return s;
}

// One smoke generate and compress artifact, made once per test process.
struct Inputs {
  TempDir dir;
  std::string generated, compressed;
  fs::path root() const { return dir.root(); }
};

const Inputs& inputs() {
  static Inputs* in = [] {
    auto* made = new Inputs;
    const RunResult gen = stage(FJ_GENERATE_EXE, made->root(), {"--seed", "1"});
    EXPECT_EQ(gen.rc, 0) << gen.err;
    made->generated = gen.path();
    const RunResult comp = stage(FJ_COMPRESS_EXE, made->root(), {"--in", gen.path(), "--mu", "0.01"});
    EXPECT_EQ(comp.rc, 0) << comp.err;
    made->compressed = comp.path();
    return made;
  }();
  return *in;
}

struct BadOption {
  std::string exe;
  std::vector<std::string> args;  // after --params, --root, --threads
  std::string option;             // named in the message
  std::string why;                // and this, e.g. the allowed range
};

// Runs `bad` on the shared inputs: exit 2, the option and the reason on stderr, nothing stored.
void expect_refused(const BadOption& bad, bool with_threads = true) {
  const Inputs& in = inputs();
  const StoreSnapshot before = snapshot(in.root());
  std::vector<std::string> args = {"--params", FJ_SMOKE_PARAMS, "--root", in.root().string()};
  if (with_threads) args.insert(args.end(), {"--threads", "1"});
  args.insert(args.end(), bad.args.begin(), bad.args.end());
  const RunResult r = run(bad.exe, args, in.dir.path());
  std::string shown = fs::path(bad.exe).filename().string();
  for (const auto& a : bad.args) shown += " " + a;
  EXPECT_EQ(r.rc, 2) << shown << "\n" << r.err;
  EXPECT_NE(r.err.find(bad.option), std::string::npos) << shown << "\n" << r.err;
  EXPECT_NE(r.err.find(bad.why), std::string::npos) << shown << "\n" << r.err;
  EXPECT_TRUE(snapshot(in.root()) == before) << shown << ": the store or the log changed";
}

TEST(InputValidation, NanAndInfinityAreRefusedByEveryNumericOption) {
  const Inputs& in = inputs();
  for (const char* v : {"nan", "NaN", "inf", "-inf", "infinity", "1e400"}) {
    const std::string value = v;
    const std::string why = "'" + value + "' is not a finite number";
    expect_refused({FJ_COMPRESS_EXE, {"--in", in.generated, "--mu", value}, "--mu", why});
    expect_refused({FJ_SHEAR_EXE, {"--in", in.compressed, "--phi", value, "--gamma0", "1e-4"}, "--phi", why});
    expect_refused({FJ_SHEAR_EXE, {"--in", in.compressed, "--phi", "0.86", "--gamma0", value}, "--gamma0", why});
    expect_refused({FJ_SHEAR_EXE, {"--in", in.compressed, "--phic", in.compressed, "--dphi", value,
                                   "--gamma0", "1e-4"}, "--dphi", why});
    expect_refused({FJ_PLAN_EXE, {"--cost", "--throughput", value}, "--throughput", why}, false);
    const std::string not_integer = "'" + value + "' is not a decimal integer";
    expect_refused({FJ_GENERATE_EXE, {"--seed", value}, "--seed", not_integer});
    expect_refused({FJ_PLAN_EXE, {"--cost", "--cores", value}, "--cores", not_integer}, false);
  }
  // --threads, common to every stage, on the one that would otherwise run longest.
  expect_refused({FJ_SHEAR_EXE, {"--threads", "nan", "--in", in.compressed, "--phi", "0.86", "--gamma0", "1e-4"},
                  "--threads", "is not a decimal integer"}, false);
}

TEST(InputValidation, OptionsOutsideTheirStatedRangeAreRefused) {
  const Inputs& in = inputs();
  const auto shear_at = [&](const std::string& phi, const std::string& gamma0) {
    return std::vector<std::string>{"--in", in.compressed, "--phi", phi, "--gamma0", gamma0};
  };
  for (const char* g : {"1e300", "0", "4.9e-324", "1e-13"})  // 4.9e-324 once stored G = -inf
    expect_refused({FJ_SHEAR_EXE, shear_at("0.86", g), "--gamma0", "out of range: allowed [1e-12, 1]"});
  // A params range is checked before anything is logged (shear.omega = 1e-300 once logged a
  // start and then failed with "need omega > 0").
  for (const char* w : {"shear.omega=1e-300", "shear.omega=100"}) {
    std::vector<std::string> args = shear_at("0.86", "1e-4");
    args.insert(args.end(), {"--set", w});
    expect_refused({FJ_SHEAR_EXE, args, w, "out of range: allowed [1e-08, 10]"});
  }
  expect_refused({FJ_SHEAR_EXE, shear_at("1.5", "1e-4"), "--phi", "out of range: allowed (0, 0.95)"});
  expect_refused({FJ_SHEAR_EXE, shear_at("-0.86", "1e-4"), "--phi", "out of range: allowed (0, 0.95)"});
  expect_refused({FJ_SHEAR_EXE, {"--in", in.compressed, "--phic", in.compressed, "--dphi", "0.5", "--gamma0", "1e-4"},
                  "--dphi", "out of range: allowed (0, 0.2)"});
  expect_refused({FJ_COMPRESS_EXE, {"--in", in.generated, "--mu", "-0.01"}, "--mu", "out of range: allowed [0, inf)"});
  // A compress input's law is its own: shear used to take --set model.kn=2 under a new key while
  // linear ignored it under the same key. Now every stage reading a compression refuses it.
  const std::vector<std::vector<std::string>> on_compression = {
      shear_at("0.86", "1e-4"), {"--in", in.compressed}, {"--in", in.compressed, "--time", "1"}};
  const std::vector<std::string> exes = {FJ_SHEAR_EXE, FJ_LINEAR_EXE, FJ_CHECK_REST_EXE};
  for (std::size_t k = 0; k < exes.size(); ++k)
    for (const auto& [set, why] : {std::pair{"model.kn=2", "model.kn = 2, but the compress input"},
                                   std::pair{"model.tangential_rule=rescale",
                                             "was made with model.tangential_rule = frozen"}}) {
      std::vector<std::string> args = on_compression[k];
      args.insert(args.end(), {"--set", set});
      expect_refused({exes[k], args, std::string(set).substr(0, std::string(set).find('=')), why});
    }
  {
    std::vector<std::string> args = {"--in", in.compressed, "--set", "model.eta_t=0.5"};
    expect_refused({FJ_FIND_PHIC_EXE, args, "model.eta_t", "was made with model.eta_t = 1"});
  }
  expect_refused({FJ_GENERATE_EXE, {"--seed", "-1"}, "--seed", "out of range: allowed [0, 1e+18]"});
  // CLI11 alone reads 010 as octal 8 and 0x10 as 16: a seed is written in decimal.
  expect_refused({FJ_GENERATE_EXE, {"--seed", "010"}, "--seed", "is not a decimal integer"});
  expect_refused({FJ_GENERATE_EXE, {"--seed", "0x10"}, "--seed", "is not a decimal integer"});
  expect_refused({FJ_GENERATE_EXE, {"--threads", "100000", "--seed", "1"}, "--threads",
                  "out of range: allowed [0, 1024]"}, false);
  expect_refused({FJ_PLAN_EXE, {"--cost", "--cores", "0"}, "--cores", "out of range: allowed [1, 1e+07]"}, false);
  expect_refused({FJ_PLAN_EXE, {"--cost", "--throughput", "-5"}, "--throughput", "out of range: allowed (0, 1e+12]"},
                 false);
}

// Every option of every stage whose value is a number (CLI11's INT, UINT, FLOAT) says in --help
// what range it takes, and that range is the one its validator enforces.
TEST(InputValidation, EveryNumericOptionStatesItsRangeInHelp) {
  const TempDir dir;
  const std::regex numeric_option(R"((--[a-z0-9_-]+) (INT|UINT|FLOAT)\b([^ ]*))");
  std::size_t numeric = 0;
  for (const char* exe : {FJ_GENERATE_EXE, FJ_COMPRESS_EXE, FJ_LINEAR_EXE, FJ_SHEAR_EXE, FJ_FIND_PHIC_EXE,
                          FJ_FIT_SCALING_EXE, FJ_FIT_G0_DZ_EXE, FJ_CONVERT_EXE, FJ_AUDIT_EXE, FJ_PLAN_EXE,
                          FJ_RENDER_EXE, FJ_REPORT_EXE}) {
    std::vector<std::string> helps = {""};
    if (fs::path(exe).filename() == "convert") helps = {"to-lammps", "from-lammps"};
    for (const auto& sub : helps) {
      std::vector<std::string> args;
      if (!sub.empty()) args.push_back(sub);
      args.push_back("--help");
      const RunResult r = run(exe, args, dir.path());
      ASSERT_EQ(r.rc, 0) << exe << " " << sub << " --help\n" << r.err;
      std::istringstream lines(r.out);
      for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, numeric_option)) continue;
        ++numeric;
        EXPECT_EQ(m[3].str(), ":in")
            << fs::path(exe).filename().string() << " " << m[1] << " states no range: " << line;
      }
    }
  }
  EXPECT_GE(numeric, 8u) << "--threads, --seed, --mu, --phi, --dphi, --gamma0, --throughput, --cores";
}

TEST(InputValidation, StrictParamsFilesAreRefusedBeforeAnyEvent) {
  const Inputs& in = inputs();
  std::ifstream smoke_in(FJ_SMOKE_PARAMS);
  const std::string smoke((std::istreambuf_iterator<char>(smoke_in)), {});
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = smoke;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  };
  const auto line_of = [&](const std::string& text, const std::string& what) {
    return std::to_string(1 + std::count(text.begin(), text.begin() + text.find(what), '\n'));
  };
  struct Case {
    std::string name, text, why;  // why: "@" stands for the file's path
  };
  const std::string dup = with("  N: 64\n", "  N: 64\n  N: 128\n");
  const std::string n_quoted = with("  N: 64\n", "  N: \"64\"\n");
  const std::string dt_quoted = with("  dt: 0.05\n", "  dt: \"0.05\"\n");
  const std::vector<Case> cases = {
      {"dup.yaml", dup, "@:" + line_of(dup, "N: 128") + ": duplicate key 'generate.N' (first at @:" +
                            line_of(dup, "N: 64") + ")"},
      {"n.yaml", n_quoted, "@:" + line_of(n_quoted, "N: \"64\"") + ": generate.N = \"64\" is a quoted string"},
      {"dt.yaml", dt_quoted, "@:" + line_of(dt_quoted, "dt: \"0.05\"") + ": integrator.dt = \"0.05\" is a quoted string"},
      {"big.yaml", smoke + "# " + std::string(1 << 20, 'x') + "\n", "the params file is larger than 1 MiB"},
      {"two.yaml", smoke + "---\ngenerate:\n  N: 4000\n",
       "@:" + line_of(smoke + "---\n", "---\n") + ": a second YAML document (after ---)"},
  };
  for (const Case& c : cases) {
    const fs::path file = in.dir / c.name;
    std::ofstream(file) << c.text;
    std::string why = c.why;
    for (auto at = why.find('@'); at != std::string::npos; at = why.find('@', at + file.string().size()))
      why.replace(at, 1, file.string());
    const StoreSnapshot before = snapshot(in.root());
    const RunResult r = run(FJ_GENERATE_EXE, {"--params", file.string(), "--root", in.root().string(), "--seed", "7"},
                            in.dir.path());
    EXPECT_EQ(r.rc, 2) << c.name << "\n" << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << why << "\n" << r.err;
    EXPECT_TRUE(snapshot(in.root()) == before) << c.name << ": the store or the log changed";
  }
  // Endless: refused for what it is, at once (it used to be read until memory ran out).
  const RunResult zero = run(FJ_GENERATE_EXE, {"--params", "/dev/zero", "--root", in.root().string(), "--seed", "7"},
                             in.dir.path());
  EXPECT_EQ(zero.rc, 2) << zero.err;
  EXPECT_NE(zero.err.find("/dev/zero: the params file is not a regular file"), std::string::npos) << zero.err;
}

}  // namespace
}  // namespace fj::stages::test
