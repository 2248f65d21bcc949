// What the gnuplot scripts draw, on small tables written here in the format of each script's
// header: every script is run with the svg terminal (style.gp), whose text the test reads, and
// what it must show follows from the table written (a count of values <= 0, the mu whose fit did
// not converge, one key entry per mu), not from an earlier figure. No stage runs.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "common/RunExecutable.h"
#include "common/TempDir.h"

namespace fj::figures::test {
namespace {

namespace fs = std::filesystem;
using fj::test_support::run;
using fj::test_support::TempDir;

struct Drawn {
  int rc = -1;
  std::string svg;     // the figure
  std::string out;     // what `after` printed
  std::string err;     // gnuplot's messages
  std::string text;    // every text element's content, tags removed (enhanced text is split)
};

// Runs figures/<script>.gp on `tables` (name -> contents) with the svg terminal, then `after`.
Drawn draw(const std::string& script, const std::map<std::string, std::string>& tables,
           const std::string& after = "") {
  TempDir dir;
  const fs::path data = dir / "data";
  fs::create_directories(data);
  for (const auto& [name, text] : tables) std::ofstream(data / (name + ".dat")) << text;
  const fs::path svg = dir / "figure.svg";
  const std::string vars = "scriptdir='" + std::string(FJ_FIGURES_DIR) + "'; datadir='" +
                           data.string() + "'; outfile='" + svg.string() + "'; terminal='svg'";
  std::vector<std::string> args = {"-e", vars, std::string(FJ_FIGURES_DIR) + "/" + script + ".gp"};
  if (!after.empty()) args.insert(args.end(), {"-e", "set print '-'; " + after});
  const auto r = run("gnuplot", args, dir.path());
  Drawn d;
  d.rc = r.rc;
  d.out = r.out;
  d.err = r.err;
  std::ifstream in(svg);
  d.svg.assign(std::istreambuf_iterator<char>(in), {});
  // The text of each <text> element: its tspans joined.
  static const std::regex element("<text[^>]*>([\\s\\S]*?)</text>");
  static const std::regex tag("<[^>]*>");
  for (auto it = std::sregex_iterator(d.svg.begin(), d.svg.end(), element);
       it != std::sregex_iterator(); ++it)
    d.text += std::regex_replace((*it)[1].str(), tag, "") + "\n";
  return d;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The text of plot element n of the svg (gnuplot's <g id="gnuplot_plot_n">), empty when absent.
std::string plot_group(const std::string& svg, int n) {
  const std::string open = "<g id=\"gnuplot_plot_" + std::to_string(n) + "\"";
  const auto p = svg.find(open);
  if (p == std::string::npos) return "";
  const auto e = svg.find("</g>", p);
  return svg.substr(p, e == std::string::npos ? std::string::npos : e - p);
}

// fig1's G.dat: two series; G <= 0 in `cut` of the rows.
const char* kFig1 =
    "# gamma0 G G_error G_loss mu phi key\n"
    "\"μ = 10^{-2}\"\n"
    "1e-7 0.5 NaN 0.01 0.01 0.86 a\n"
    "1e-6 -0.2 NaN 0.01 0.01 0.86 b\n"
    "1e-5 0.3 NaN 0.01 0.01 0.86 c\n"
    "\n\n"
    "\"μ = 0 (frictionless)\"\n"
    "1e-7 0 NaN 0.01 0 0.86 d\n"
    "1e-6 0.1 NaN 0.01 0 0.86 e\n";

TEST(Scripts, AValueALogAxisCannotHoldIsCountedInTheKey) {
  const Drawn d = draw("fig1", {{"G", kFig1}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("2 points with G ≤ 0 not drawn"), std::string::npos) << d.text;
  // and nothing is said when every value can be drawn
  std::string all_positive = kFig1;
  all_positive = std::regex_replace(all_positive, std::regex(" -0.2 "), " 0.2 ");
  all_positive = std::regex_replace(all_positive, std::regex("1e-7 0 NaN"), "1e-7 0.4 NaN");
  const Drawn e = draw("fig1", {{"G", all_positive}});
  ASSERT_EQ(e.rc, 0) << e.err;
  EXPECT_EQ(e.text.find("not drawn"), std::string::npos) << e.text;
}

TEST(Scripts, S2CountsANegativeLossModulus) {
  const std::string g =
      "# omega G G_loss dphi phi phi_c mu gamma0 key converged\n"
      "\"φ − φ_c = 3×10^{-2}\"\n"
      "0.001 0.25 0.00025 0.03 0.837 0.807 1 1e-7 a 1\n"
      "0.01 0.31 0.0025 0.03 0.837 0.807 1 1e-7 b 1\n"
      "0.1 0.27 -1.85 0.03 0.837 0.807 1 1e-7 c 1\n";
  const Drawn d = draw("S2", {{"G", g}, {"static", "# omega G_static G_stuck dphi phi key\n"}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("1 point with G'' ≤ 0 not drawn"), std::string::npos) << d.text;
}

TEST(Scripts, S1DrawsItsKeyInSymbolsAndCountsANegativeStaticModulus) {
  const std::string g =
      "# omega G G_loss dphi phi phi_c mu gamma0 key converged\n"
      "\"φ − φ_c = 3×10^{-3}\"\n"
      "0.001 0.05 0.001 0.003 0.81 0.807 1 1e-7 a 1\n"
      "0.01 12.1 15.2 0.003 0.81 0.807 1 1e-7 b NaN\n";
  const std::string st =
      "# omega G_static G_stuck dphi phi key\n"
      "\"G_{static}, φ − φ_c = 3×10^{-3}\"\n"
      "0.001 -0.04 0.03 0.003 0.81 k\n"
      "0.01 -0.04 0.03 0.003 0.81 k\n";
  const Drawn d = draw("S1", {{"G", g}, {"static", st}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_EQ(d.text.find("_{"), std::string::npos) << "enhanced text printed literally:\n" << d.text;
  EXPECT_NE(d.text.find("Gstatic (ω → 0)"), std::string::npos) << d.text;  // G with a subscript
  EXPECT_NE(d.text.find("φ − φc = 3×10-3"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("1 Gstatic ≤ 0 not drawn"), std::string::npos) << d.text;
}

// Fig. 5 on a fit with negative G0 and two mu that did not converge.
TEST(Scripts, Fig5HoldsNegativeG0AndNamesTheMuThatDidNotConverge) {
  const std::string g0 =
      "# mu G0 G0_error converged states\n"
      "0.01 -0.041 0.052 1 10\n"
      "0.05 0.029 NaN 0 10\n"
      "0.1 -0.018 0.050 1 10\n"
      "0.2 0.010 0.008 1 10\n"
      "0.7 0.005 NaN 0 10\n"
      "1 0.0034 0.0045 1 10\n";
  const Drawn d = draw("fig5", {{"G0", g0}}, "print GPVAL_Y_MIN, GPVAL_Y_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  double lo = 0, hi = 0;
  std::istringstream(d.out) >> lo >> hi;
  // every converged G0 with its bar: the lowest bar ends at -0.041 - 0.052, the highest at 0.018
  EXPECT_LE(lo, -0.041 - 0.052) << d.out;
  EXPECT_GE(hi, 0.010 + 0.008) << d.out;
  EXPECT_NE(d.text.find("fit not converged: μ = 0.05, 0.7"), std::string::npos) << d.text;
}

// S6 on the quick gallery's numbers: a G0 whose fit did not converge (-60) took the y range, and
// the line's points were a flat row at 0. The range holds the line's points with their bars; the
// far one is marked at the axis and counted in the key.
TEST(Scripts, S6KeepsTheLinesRangeAndCountsAGZeroOffIt) {
  const std::string g0 =
      "# dZ G0 G0_error mu in_line converged\n"
      "0.727 0.287 0.006 0.01 1 1\n"
      "0.743 0.338 0.002 0.03 1 1\n"
      "0.557 -0.126 0.160 0.1 1 1\n"
      "0.332 -60.47 NaN 0.3 0 0\n"
      "0.055 -0.265 0.076 1 1 1\n";
  const std::string line =
      "# slope slope_error intercept intercept_error r_squared n\n"
      "1.06 0.45 -0.45 0.33 0.69 4\n";
  const Drawn d = draw("S6", {{"G0", g0}, {"line", line}}, "print GPVAL_Y_MIN, GPVAL_Y_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  double lo = 0, hi = 0;
  std::istringstream(d.out) >> lo >> hi;
  EXPECT_LE(lo, -0.265 - 0.076) << d.out;
  EXPECT_GT(lo, -1.0) << "the G0 of -60 is not in the line: it must not take the range";
  EXPECT_GE(hi, 0.338 + 0.002) << d.out;
  EXPECT_NE(d.text.find("1 not in the line, off the range"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("c = -0.45 ± 0.33"), std::string::npos) << "the line with its intercept: " << d.text;
}

// Fig. 4: three mu and two gamma0 give six series but five key entries, one per mu and one per
// gamma0.
TEST(Scripts, Fig4KeysOneColourPerMuAndOneSymbolPerGamma0) {
  std::string points = "# x G_over_G_lin used reason mu gamma0 dphi phi sample mu_index gamma0_index\n";
  std::string mu_key = "# mu mu_index\n", g0_key = "# gamma0 gamma0_index\n";
  const char* mus[] = {"1e-3", "1e-2", "0.1"};
  const char* g0s[] = {"1e-7", "1e-4"};
  int block = 0;
  for (int gi = 0; gi < 2; ++gi)
    for (int mi = 0; mi < 3; ++mi) {
      if (block++ > 0) points += "\n\n";
      points += "\"γ_0 = " + std::string(g0s[gi]) + ", μ = " + mus[mi] + "\"\n";
      points += std::to_string(0.01 * (block + 1)) + " " + (block == 2 ? "-0.5" : "0.9") +
                " 1 0 " + mus[mi] + " " + g0s[gi] + " 0.01 0.85 0 " + std::to_string(mi + 1) +
                " " + std::to_string(gi + 1) + "\n";
    }
  for (int mi = 0; mi < 3; ++mi)
    mu_key += std::string(mi ? "\n\n" : "") + "\"μ = " + mus[mi] + "\"\n" + mus[mi] + " " +
              std::to_string(mi + 1) + "\n";
  for (int gi = 0; gi < 2; ++gi)
    g0_key += std::string(gi ? "\n\n" : "") + "\"γ_0 = " + g0s[gi] + "\"\n" + g0s[gi] + " " +
              std::to_string(gi + 1) + "\n";
  const std::string fit =
      "# b1 b1_error b2 b2_error A0 A0_error A1 A1_error c c_error converged used points\n"
      "-1 0.1 1 0.1 0 0.1 1 0.1 0.5 0.1 1 6 6\n";
  const Drawn d = draw("fig4", {{"points", points}, {"mu_key", mu_key}, {"gamma0_key", g0_key},
                                {"fit", fit}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_EQ(count(d.text, "μ = "), 3u) << d.text;
  EXPECT_EQ(count(d.text, "γ0 = "), 2u) << d.text;
  EXPECT_NE(d.text.find("1 point with G/G(lin) ≤ 0 not drawn"), std::string::npos) << d.text;
}

// S4 with one sample (one shear at 0.87, phi_c 0.8337) and the given static states (rows of
// static.dat after its header and title).
Drawn draw_s4(const std::string& static_rows, const std::string& after) {
  const std::string g =
      "# phi G G_loss sample mu gamma0 key\n\"sample 1\"\n0.87 0.49 0.001 1 0.01 1e-7 a\n";
  const std::string pc = "# sample phi_c Z0 key\n1 0.8337 3.3 p\n";
  const std::string st =
      "# phi G_static G_stuck status sample key unjammed_by_rule\n\"sample 1, G_{static}\"\n" +
      static_rows;
  return draw("S4", {{"G", g}, {"phic", pc}, {"static", st}}, after);
}

// S4 on a sample whose static states run from below phi_c (G_static = 0) to the largest phi.
TEST(Scripts, S4CountsTheStatesBelowTheOnset) {
  const Drawn d = draw_s4(
      "0.82 0 0 1 1 l 0\n0.8337 0.002 0.003 0 1 l 0\n0.85 0.2 0.21 0 1 l 0\n0.87 0.49 0.5 0 1 l 0\n",
      "print GPVAL_X_MIN, GPVAL_X_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("1 state with Gstatic ≤ 0 not drawn"), std::string::npos) << d.text;
  EXPECT_EQ(d.text.find("the rule of rest"), std::string::npos) << d.text;
  double lo = 0, hi = 0;
  std::istringstream(d.out) >> lo >> hi;
  EXPECT_LE(lo, 0.82) << "every static state, drawn or marked on the axis, is in the x range";
  EXPECT_GE(hi, 0.87);
}

// A state the rule of rest classed unjammed (a floor state whose stiffness matrix is rigid) is
// below G_th as find_phic takes it: marked on the axis and counted apart, not drawn at its G.
TEST(Scripts, S4MarksAStateTheRuleClassedUnjammedNotItsG) {
  const Drawn d = draw_s4("0.82 1e-5 0.02 0 1 l 1\n0.8337 0.002 0.003 0 1 l 0\n0.87 0.49 0.5 0 1 l 0\n",
                          "print GPVAL_DATA_Y_MIN");
  ASSERT_EQ(d.rc, 0) << d.err;
  double y_min = 0;
  std::istringstream(d.out) >> y_min;
  EXPECT_GT(y_min, 1e-3) << "the floor state's G_static (1e-5) is not drawn";
  EXPECT_NE(d.text.find("1 state the rule of rest classed unjammed"), std::string::npos) << d.text;
  EXPECT_EQ(d.text.find("not drawn"), std::string::npos) << "no state of G <= 0 besides: " << d.text;
}

// The protocol figure: a colour per mu and a symbol per method family, each named once in the
// key; a point with no relaxation below its phi_c (NaN) is counted, not dropped in silence.
TEST(Scripts, ProtocolKeysMuAndMethodAndCountsAPointWithNoRelaxation) {
  const std::string points =
      "# relax_per_step relax_per_step_spread phi_c phi_c_spread Z0 Z0_spread samples family mu "
      "t_relax_min force_tol P_floor mu_index\n"
      "\"μ = 10^{-2}\"\n"
      "20 0 0.838 0.002 3.9 0.1 2 0 0.01 20 NaN NaN 1\n"
      "128 20 0.843 0.001 4 0.1 2 1 0.01 100 0.001 1e-08 1\n"
      "60 10 0.842 0.002 4 0.1 2 2 0.01 100 0.001 1e-08 1\n"
      "\n\n"
      "\"μ = 1\"\n"
      "20 0 0.80 0.002 3.1 0.1 2 0 1 20 NaN NaN 2\n"
      "NaN NaN 0.808 0.002 3.1 0.1 2 2 1 100 0.001 1e-08 2\n";
  const std::string samples =
      "# relax_per_step phi_c Z0 family mu t_relax_min force_tol P_floor mu_index key compress\n"
      "20 0.837 3.9 0 0.01 20 NaN NaN 1 a b\n"
      "110 0.844 3.9 1 0.01 100 0.001 1e-08 1 c d\n";
  const Drawn d = draw("protocol", {{"protocol", points}, {"samples", samples}},
                       "print GPVAL_X_MIN, GPVAL_X_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_EQ(count(d.text, "μ = "), 2u) << d.text;
  for (const char* method : {"cold rule", "rule of rest\n", "rule of rest, FIRE"})
    EXPECT_EQ(count(d.text, method), 1u) << method << "\n" << d.text;
  EXPECT_NE(d.text.find("1 point with no τ below φc not drawn"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("relaxation per compression step below φc"), std::string::npos) << d.text;
  double lo = 0, hi = 0;
  std::istringstream(d.out) >> lo >> hi;
  EXPECT_LE(lo, 20.0) << d.out;  // whole decades holding every point
  EXPECT_GE(hi, 128.0) << d.out;
}


// Issue 37, fig1: the bars are each shear's last-cycle change (G_error), and every mu is keyed.
TEST(Scripts, Fig1DrawsTheLastCycleChangeAsBarsAndKeysEveryMu) {
  auto table = [](const std::string& error) {
    std::string t = "# gamma0 G G_error G_loss mu phi key\n";
    const char* mus[] = {"0.01", "0.001", "0.0001", "1e-05", "0"};
    const char* titles[] = {"μ = 10^{-2}", "μ = 10^{-3}", "μ = 10^{-4}", "μ = 10^{-5}",
                            "μ = 0 (frictionless)"};
    for (int k = 0; k < 5; ++k) {
      if (k) t += "\n\n";
      t += "\"" + std::string(titles[k]) + "\"\n";
      for (const char* g0 : {"1e-6", "1e-5", "1e-4"})
        t += std::string(g0) + " " + std::to_string(0.5 - 0.08 * k) + " " + error + " 0.01 " +
             mus[k] + " 0.87 k\n";
    }
    return t;
  };
  const Drawn none = draw("fig1", {{"G", table("NaN")}});
  const Drawn bars = draw("fig1", {{"G", table("0.05")}});
  ASSERT_EQ(none.rc, 0) << none.err;
  ASSERT_EQ(bars.rc, 0) << bars.err;
  EXPECT_NE(none.svg, bars.svg) << "G_error must be drawn as error bars";
  EXPECT_EQ(count(bars.text, "μ = "), 5u) << bars.text;
  EXPECT_NE(bars.text.find("μ = 0 (frictionless)"), std::string::npos) << bars.text;
}

// fig2: a preset with no mu <= 1e-6 says on the canvas that its loops are not the paper's.
TEST(Scripts, Fig2SaysWhenThePresetHasNoMuOfThePapersLoop) {
  auto loops = [](const std::string& mu) {
    return "# strain stress_change gamma0 mu\n\"μ = x\"\n0 0 1e-6 " + mu + "\n1e-6 5e-7 1e-6 " +
           mu + "\n2e-6 9e-7 1e-6 " + mu + "\n\n\n\"μ = 0 (frictionless)\"\n0 0 1e-6 0\n2e-6 1e-7 1e-6 0\n";
  };
  const Drawn d = draw("fig2", {{"loop", loops("0.0001")}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("not the paper's two-branch loop"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("no μ ≤ 10-6 in this preset"), std::string::npos) << d.text;
  const Drawn p = draw("fig2", {{"loop", loops("1e-06")}});
  ASSERT_EQ(p.rc, 0) << p.err;
  EXPECT_EQ(p.text.find("two-branch"), std::string::npos) << p.text;
}

// fig3: beside the full range, the onset zoomed to [phi_c - 5e-4, phi_c + 3e-3].
TEST(Scripts, Fig3ZoomsOnTheOnsetBesideTheFullRange) {
  std::string g = "# phi G G_loss gamma0 mu key\n";
  const char* g0s[] = {"1e-08", "1e-06", "1e-05", "0.0001", "0.001"};
  for (int k = 0; k < 5; ++k) {
    if (k) g += "\n\n";
    g += "\"γ_0 = " + std::string(g0s[k]) + "\"\n";
    for (double phi : {0.8446, 0.8447, 0.8449, 0.8467, 0.8547, 0.87})
      g += std::to_string(phi) + " " + std::to_string(phi > 0.8446 ? 0.3 / (k + 1) : -1e-5) + " 0 " +
           g0s[k] + " 0.01 k\n";
  }
  const Drawn d = draw("fig3", {{"G", g}, {"phic", "# phi_c Z0 mu key\n0.8447 3.9 0.01 p\n"}},
                       "print GPVAL_X_MIN, GPVAL_X_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("φ − φc from −5×10-4 to 3×10-3"), std::string::npos) << d.text;
  EXPECT_EQ(count(d.text, "γ0 = "), 5u) << d.text;
  double lo = 0, hi = 0;
  std::istringstream(d.out) >> lo >> hi;  // the last panel drawn: the zoom
  EXPECT_NEAR(lo, 0.8447 - 5e-4, 1e-9) << d.out;
  EXPECT_NEAR(hi, 0.8447 + 3e-3, 1e-9) << d.out;
}

// Fig. 4 with the table of the test above, but a gamma0 with no points, and the paper's F.
TEST(Scripts, Fig4KeysThePapersFAndNoGamma0WithoutPoints) {
  const std::string points =
      "# x G_over_G_lin used reason mu gamma0 dphi phi sample mu_index gamma0_index\n"
      "\"γ_0 = 1e-7, μ = 0.01\"\n0.01 0.99 1 0 0.01 1e-7 0.001 0.85 0 1 1\n"
      "10 0.2 1 0 0.01 1e-7 0.01 0.85 0 1 1\n\n\n"
      "\"γ_0 = 1e-4, μ = 0.01\"\nNaN NaN NaN NaN NaN NaN NaN NaN NaN NaN NaN\n";
  const std::string mu_key = "# mu mu_index\n\"μ = 0.01\"\n0.01 1\n";
  const std::string g0_key =
      "# gamma0 gamma0_index\n\"γ_0 = 1e-7\"\n1e-7 1\n\n\n\"γ_0 = 1e-4\"\n1e-4 2\n";
  const std::string fit =
      "# b1 b1_error b2 b2_error A0 A0_error A1 A1_error c c_error converged used points\n"
      "1 0.1 1 0.1 -1 0.1 1 0.1 1 0.1 1 2 2\n";
  const Drawn d = draw("fig4", {{"points", points}, {"mu_key", mu_key}, {"gamma0_key", g0_key},
                                {"fit", fit}},
                       "print Fp(1.0), Fp(exp(1.0))");
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("paper (Eq. S16)"), std::string::npos) << d.text;
  EXPECT_EQ(count(d.text, "γ0 = "), 1u) << "no key line for the gamma0 without points: " << d.text;
  EXPECT_NE(d.text.find("γ0 = 1e-7"), std::string::npos) << d.text;
  // the paper's F: 1 / (1 + exp(-1.13 + 1.13 ln x))
  double f1 = 0, fe = 0;
  std::istringstream(d.out) >> f1 >> fe;
  EXPECT_NEAR(f1, 1.0 / (1.0 + std::exp(-1.13)), 1e-9) << d.out;
  EXPECT_NEAR(fe, 0.5, 1e-9) << d.out;
  EXPECT_NE(d.text.find("φ − φc"), std::string::npos) << "the colour box names phi - phi_c";
}

// fig5: mu = 0 sits inside the frame, left of the smallest mu, not on the frame.
TEST(Scripts, Fig5DrawsTheFrictionlessPointInsideTheFrame) {
  const std::string g0 = "# mu G0 G0_error converged states\n0.01 0.34 0.005 1 10\n1 -0.05 0.05 1 10\n";
  const Drawn d = draw("fig5", {{"G0", g0}}, "print GPVAL_X_MIN, x0, GPVAL_X_MAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  double lo = 0, x0 = 0, hi = 0;
  std::istringstream(d.out) >> lo >> x0 >> hi;
  EXPECT_GT(x0, lo * 1.5) << d.out;  // inside, off the left frame
  EXPECT_LT(x0, 0.01) << d.out;
}

// S6: an unknown error is never printed as "± nan"; the line through the origin (weighted least
// squares) is drawn beside the free line, and the origin lies inside the frame.
TEST(Scripts, S6PrintsNoNanAndDrawsTheLineThroughTheOrigin) {
  const std::string g0 =
      "# dZ G0 G0_error mu in_line converged\n1 1 0.1 0.01 1 1\n2 2.2 0.2 1 1 1\n";
  const std::string line =
      "# slope slope_error intercept intercept_error r_squared n\n1.2 NaN -0.2 NaN 1 2\n";
  const Drawn d = draw("S6", {{"G0", g0}, {"line", line}},
                       "print s0, GPVAL_X_MIN, GPVAL_Y_MIN");
  ASSERT_EQ(d.rc, 0) << d.err;
  std::string lower = d.text;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  EXPECT_EQ(lower.find("nan"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("c = -0.2,"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("through 0"), std::string::npos) << d.text;
  double s0 = 0, xlo = 0, ylo = 0;
  std::istringstream(d.out) >> s0 >> xlo >> ylo;
  // sum w dZ G0 / sum w dZ^2, w = 1/error^2: (100 + 25 * 4.4) / (100 + 25 * 4)
  EXPECT_NEAR(s0, 210.0 / 200.0, 1e-9) << d.out;
  EXPECT_LT(xlo, 0.0) << "the origin inside the frame";
  EXPECT_LT(ylo, 0.0) << "the origin inside the frame";
}

// S1 and S2: a shear whose G did not converge is marked and keyed; no point sits on the frame.
TEST(Scripts, S1AndS2MarkUnconvergedShearsAndKeepPointsOffTheFrame) {
  const std::string g =
      "# omega G G_loss dphi phi phi_c mu gamma0 key converged\n"
      "\"φ − φ_c = 10^{-2}\"\n"
      "0.001 0.3 0.0001 0.01 0.85 0.84 0.01 1e-6 a 1\n"
      "0.01 0.31 0.001 0.01 0.85 0.84 0.01 1e-6 b 0\n"
      "0.1 1 0.01 0.01 0.85 0.84 0.01 1e-6 c NaN\n";
  const std::string st = "# omega G_static G_stuck dphi phi key\n\"G_{static}\"\n";
  for (const char* script : {"S1", "S2"}) {
    const Drawn d = draw(script, {{"G", g}, {"static", st}},
                         "print GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX");
    ASSERT_EQ(d.rc, 0) << script << d.err;
    EXPECT_EQ(count(d.text, "not converged"), 1u) << script << "\n" << d.text;
    double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
    std::istringstream(d.out) >> xlo >> xhi >> ylo >> yhi;
    EXPECT_LT(xlo, 0.001 * 0.999) << script << " " << d.out;
    EXPECT_GT(xhi, 0.1 * 1.001) << script << " " << d.out;
    const double gmin = std::string(script) == "S1" ? 0.3 : 0.0001;
    const double gmax = std::string(script) == "S1" ? 1 : 0.01;
    EXPECT_LT(ylo, gmin * 0.999) << script << " " << d.out;
    EXPECT_GT(yhi, gmax * 1.001) << script << " " << d.out;
  }
  // converged (1) or not known (NaN) alone: no key line
  const std::string ok = std::regex_replace(g, std::regex(" b 0\n"), " b 1\n");
  const Drawn d = draw("S1", {{"G", ok}, {"static", st}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_EQ(d.text.find("not converged"), std::string::npos) << d.text;
}

// S3: mu named in the key; a loop a thousand times smaller than the largest is drawn again
// beside it at its own scale, with the frictionless one.
TEST(Scripts, S3NamesMuAndShowsTheSmallLoopsAtTheirScale) {
  const std::string loop =
      "# strain stress_change gamma0 mu\n\"γ_0 = 10^{-3}\"\n0 0 1e-3 0.01\n1e-3 3e-4 1e-3 0.01\n"
      "2e-3 4e-4 1e-3 0.01\n\n\n\"γ_0 = 10^{-6}\"\n0 0 1e-6 0.01\n2e-6 1e-6 1e-6 0.01\n";
  const std::string fl =
      "# strain stress_change gamma0 mu\n\"μ = 0, γ_0 = 10^{-6}\"\n0 0 1e-6 0\n2e-6 1.5e-7 1e-6 0\n";
  const Drawn d = draw("S3", {{"loop", loop}, {"frictionless", fl}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("μ = 10-2\n"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("the smallest γ0, zoomed"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("strain γ / 10-6"), std::string::npos) << d.text;
}

// S4: the key below the plot, off the data: the plot's bottom border sits high above the
// canvas's bottom (over a quarter of its top border's height), leaving the key its room.
TEST(Scripts, S4KeepsItsKeyOffTheData) {
  const Drawn d = draw_s4("0.8337 0.002 0.003 0 1 l 0\n0.87 0.49 0.5 0 1 l 0\n",
                          "print GPVAL_TERM_YMIN, GPVAL_TERM_YMAX");
  ASSERT_EQ(d.rc, 0) << d.err;
  double bottom = 0, top = 1;
  std::istringstream(d.out) >> bottom >> top;
  EXPECT_GT(bottom / top, 0.25) << d.out;
}

// S5 and S7: two mu make no trend, so their means are not joined; three are.
TEST(Scripts, S5AndS7JoinTheMeansOnlyForThreeMu) {
  const std::string two =
      "# mu mean min max std_error samples\n0.01 0.845 0.844 0.846 0.0005 2\n1 0.834 0.833 0.835 0.0007 2\n";
  const std::string three = two + "0.1 0.84 0.839 0.841 0.0005 2\n";
  for (const char* script : {"S5", "S7"}) {
    const std::string table = std::string(script) == "S5" ? "phi_c" : "Z0";
    const std::string samples = "# mu " + table + " key\n0.01 0.845 a\n";
    const Drawn d2 = draw(script, {{table, two}, {"samples", samples}});
    ASSERT_EQ(d2.rc, 0) << d2.err;
    // plot element 2 is the joining line
    EXPECT_EQ(plot_group(d2.svg, 2).find("<path"), std::string::npos) << script;
    const Drawn d3 = draw(script, {{table, three}, {"samples", samples}});
    ASSERT_EQ(d3.rc, 0) << d3.err;
    EXPECT_NE(plot_group(d3.svg, 2).find("<path"), std::string::npos) << script;
  }
}

// finite_size: Z0 and a beside phi_c and G0.
TEST(Scripts, FiniteSizeDrawsZ0AndTheExponentBesidePhiCAndG0) {
  const std::string t =
      "# N inv_sqrt_N mu samples phi_c phi_c_error Z0 Z0_error G0 G0_error a a_error converged\n"
      "\"μ = 10^{-2}\"\n500 0.0447 0.01 1 0.8428 NaN 3.95 NaN 0.33 0.004 0.42 0.02 1\n"
      "4000 0.0158 0.01 2 0.8452 0.0005 3.94 0.007 0.34 0.005 0.47 0.05 1\n";
  const Drawn d = draw("finite_size", {{"finite_size", t}});
  ASSERT_EQ(d.rc, 0) << d.err;
  EXPECT_NE(d.text.find("Z0 at φc"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("exponent a"), std::string::npos) << d.text;
  EXPECT_NE(d.text.find("G0 / kn"), std::string::npos) << d.text;
  EXPECT_EQ(count(d.text, "μ = 10-2"), 1u) << "one key: " << d.text;
}

}  // namespace
}  // namespace fj::figures::test
