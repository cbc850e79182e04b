// `hbm post` end to end: a real run whose nodes and rigid body move with prescribed
// pulses (HIC, peak, 3 ms clip, deflection and VC known in closed form), post-processed
// by the hbm executable with a config; test curve and corridor; comparison mode; bad input
// leaves no output folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "png_read.hpp"

namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;  // standard gravity (m/s²)

struct Result {
  int status = -1;
  std::string out;
};

Result run(const std::string& args) {
  Result r;
  FILE* p = popen((std::string(HBM_EXE) + " " + args + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }

// Pulses (deck units mm, ms, kg):
//   head: node 13 and rigid part 2 accelerate as a = A sin(π t / T) for 0 <= t <= T (x for
//   the node, y for the body), A = 80 g, T = 30 ms, driven by forces m a(t);
//   chest: node 12 moves by -D/2 (1 - cos(π t / Tc)) along x over 0..2 Tc, node 11 is fixed
//   100 mm away on the same line, so the pair's distance change is D/2 (1 - cos(π t / Tc)),
//   D = 40 mm, Tc = 20 ms. Histories every 0.05 ms (20 kHz).
constexpr double kA = 80, kT = 30, kD = 40, kTc = 20;

std::string line(const char* fmt, double a, double b) {
  char l[64];
  std::snprintf(l, sizeof l, fmt, a, b);
  return l;
}

/// named: history nodes by *DATABASE_HISTORY_NODE_ID with the named-point headings (HEAD_CG 13,
/// SPINE_MID 11, STERNUM_MID 12) and a fixed H_POINT node 14 at (0, 400, 0).
std::string pulse_deck(bool named = false) {
  std::ostringstream s;
  char l[256];
  s << "*KEYWORD\n*TITLE\nhbm post pulses\n*CONTROL_TERMINATION\n      40.0\n*DATABASE_BINARY_D3PLOT\n      10.0\n"
    << "*DATABASE_NODOUT\n      0.05\n*DATABASE_RBDOUT\n      0.05\n";
  s << "*PART\nhead\n         1         1         1\n*PART\nbody\n         2         1         2\n"
    << "*SECTION_SOLID\n         1         1\n*MAT_ELASTIC\n         1    1.0E-6       4.0       0.3\n"
    << "*MAT_RIGID\n         2    1.0E-6       4.0       0.3\n\n\n*NODE\n";
  const double c[8][3] = {{0, 0, 0},  {10, 0, 0},  {10, 10, 0},  {0, 10, 0},
                          {0, 0, 10}, {10, 0, 10}, {10, 10, 10}, {0, 10, 10}};
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 8; ++i) {
      std::snprintf(l, sizeof l, "%8d%16.4f%16.4f%16.4f\n", 20 * b + i + 1, c[i][0], c[i][1] + 50 * b, c[i][2]);
      s << l;
    }
  s << "      11          0.0000        200.0000          0.0000\n      12        100.0000        200.0000          "
       "0.0000\n"
    << "      13          0.0000        300.0000          0.0000\n";
  if (named) s << "      14          0.0000        400.0000          0.0000\n";
  s << "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n"
    << "       2       2      21      22      23      24      25      26      27      28\n";
  s << "*ELEMENT_MASS\n       1      11             1.0\n       2      12             1.0\n       3      13            "
       " 1.0\n";
  if (named) s << "       4      14             1.0\n";
  const double g_mm_ms2 = kG * 1e-3;
  s << "*DEFINE_CURVE\n         1\n";
  for (int i = 0; i <= 400; ++i) {  // 0.1 ms points
    const double t = 0.1 * i;
    s << line("%20.6f%20.10e\n", t, t <= kT ? kA * g_mm_ms2 * std::sin(kPi * t / kT) : 0.0);
  }
  s << "*DEFINE_CURVE\n         2\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    s << line("%20.6f%20.10e\n", t, -0.5 * kD * (1 - std::cos(kPi * t / kTc)));
  }
  // Head: node 13 (1 kg, no element) under a force of 1 kg x a(t) along x; rigid body 2 (1 g of
  // mass, rho V = 1e-6 kg/mm³ x 1000 mm³) under 1e-3 kg x a(t) along y at its node 21. Forces, not
  // prescribed motion: the histories report the acceleration of the force balance, a = F / m.
  s << "*LOAD_NODE_POINT\n        13         1         1       1.0\n        21         2         1     0.001\n";
  s << "*BOUNDARY_PRESCRIBED_MOTION_NODE\n        12         1         2         2       1.0\n";
  s << "*BOUNDARY_SPC_NODE\n        11         0         1         1         1\n"
    << "        12         0         0         1         1\n";
  if (named)
    s << "        14         0         1         1         1\n*DATABASE_HISTORY_NODE_ID\n"
      << "        13HEAD_CG head centre of gravity\n        11SPINE_MID\n        12STERNUM_MID, mid sternum\n"
      << "        14H_POINT\n*END\n";
  else
    s << "*DATABASE_HISTORY_NODE\n        13        11        12\n*END\n";
  return s.str();
}

fs::path temp_root() { return fs::temp_directory_path() / ("hbm_cli_post_" + std::to_string(getpid())); }

/// Removes the run folder after the last test (kept when HBM_KEEP_TEST_OUTPUT is set, to look at the report).
struct Cleanup : ::testing::Environment {
  void TearDown() override {
    if (!std::getenv("HBM_KEEP_TEST_OUTPUT")) fs::remove_all(temp_root());
  }
};
[[maybe_unused]] ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new Cleanup);

// The run is made once for all tests of this file (about a second).
const fs::path& run_dir() {
  static const fs::path dir = [] {
    const fs::path d = temp_root();
    fs::remove_all(d);
    fs::create_directories(d);
    write(d / "pulse.k", pulse_deck());
    const Result r = run("solve " + (d / "pulse.k").string() + " --out " + (d / "run1").string() + " -q");
    EXPECT_EQ(r.status, 0) << r.out;
    return d;
  }();
  return dir;
}

/// Test data beside the config: the closed-form head pulse (0.1 ms samples, s and g) and a
/// corridor ±(10 % + 2 g) around it.
void write_test_curves(const fs::path& d) {
  std::string s = "time [s], head [g], lower [g], upper [g]\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 1e-4 * i, a = t <= kT * 1e-3 ? kA * std::sin(kPi * t / (kT * 1e-3)) : 0.0;
    char l[128];
    std::snprintf(l, sizeof l, "%.6f, %.9f, %.9f, %.9f\n", t, a, 0.9 * a - 2, 1.1 * a + 2);
    s += l;
  }
  write(d / "test.csv", s);
}

const char* kConfig = R"({
  "units": {"length": "mm", "time": "ms", "mass": "kg"},
  "criteria": [
    {"name": "head_peak", "criterion": "peak", "cfc": 1000,
     "channel": {"source": "node", "id": 13, "quantity": "acceleration"},
     "test": {"file": "test.csv", "channel": "head"},
     "corridor": {"file": "test.csv", "lower": "lower", "upper": "upper"}},
    {"name": "head_hic15", "criterion": "hic15", "cfc": 1000,
     "channel": {"source": "node", "id": 13, "quantity": "acceleration"}, "irv": {"table": "3yo", "key": "HIC"}},
    {"name": "head_hic36", "criterion": "hic36", "cfc": 1000,
     "channel": {"source": "node", "id": 13, "quantity": "acceleration"}},
    {"name": "head_clip", "criterion": "clip3ms", "cfc": 1000,
     "channel": {"source": "node", "id": 13, "quantity": "acceleration"}},
    {"name": "chest_deflection", "criterion": "deflection", "cfc": 180,
     "channel": {"source": "node_pair", "ids": [11, 12]}, "irv": 34},
    {"name": "chest_vc", "criterion": "vc", "cfc": 180, "dummy": "H3",
     "channel": {"source": "node_pair", "ids": [11, 12]}},
    {"name": "body_ay", "criterion": "max", "cfc": 1000,
     "channel": {"source": "rigid_body", "id": 2, "quantity": "acceleration", "component": "y"}}
  ]
})";

// Half-sine HIC for a window of width w centred on the pulse (test_post_criteria.cpp derivation):
// HIC(w) = w^-1.5 (2AT/π)^2.5 sin^2.5(π w / 2T), a in g, times in s.
double half_sine_hic(double A, double T, double w) {
  return std::pow(w, -1.5) * std::pow(2 * A * T / kPi, 2.5) * std::pow(std::sin(kPi * w / (2 * T)), 2.5);
}

nlohmann::json result(const nlohmann::json& j, const std::string& name, const std::string& run = "run1") {
  for (const auto& r : j["results"])
    if (r["name"] == name && r["run"] == run) return r;
  ADD_FAILURE() << "no result " << name << " of " << run;
  return {};
}

TEST(CliPost, CriteriaOfAPrescribedPulseRunMatchTheirClosedForms) {
  const fs::path d = run_dir();
  write_test_curves(d);
  write(d / "post.json", kConfig);
  const Result r = run("post " + (d / "run1").string() + " --config " + (d / "post.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path out = d / "run1" / "post";
  for (const char* f : {"results.json", "results.csv", "report.html"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  ASSERT_EQ(j["results"].size(), 7u);

  const double T = kT * 1e-3;
  // Peak: 80 g at 15 ms.
  const auto peak = result(j, "head_peak");
  EXPECT_EQ(peak["unit"], "g");
  // Tolerance 2e-3 g: sum of the bounds 1.6e-3 g = output samples 0.05 ms apart, linear
  // between them, A (π h / T)² / 8 = 2.7e-4 g, twice (resampling, and the sample nearest the
  // peak, A (π h / 2T)² / 2 = 2.7e-4 g), and the load curve's chords between its 0.1 ms points,
  // A (π 0.1 / T)² / 8 = 1.1e-3 g; CFC 1000 passes 16.7 Hz with a gain 1 - 4e-9.
  EXPECT_NEAR(peak["value"].get<double>(), kA, 2e-3);
  EXPECT_NEAR(peak["time_s"][0].get<double>(), 0.015, 5e-5);  // one output step
  // HIC15: a 15 ms window is below the free optimum 0.670 T, so the centred 15 ms window.
  const double hic15 = half_sine_hic(kA, T, 0.015);
  const auto h15 = result(j, "head_hic15");
  // 1e-3 relative: the curve errors above (< 1e-5 of A) enter with the power 2.5; the trapezoid
  // rule on 0.05 ms steps 2e-5 (test_post_criteria.cpp). (Issue 9 asks 0.5 %.)
  EXPECT_NEAR(h15["value"].get<double>() / hic15 - 1, 0, 1e-3);
  EXPECT_NEAR(h15["rirv"].get<double>(), h15["value"].get<double>() / 570, 1e-12);
  // HIC36: the free optimum Δ* = 2T x/π with x cot x = 0.6 (Newton).
  double x = 1.0;
  for (int i = 0; i < 50; ++i) x -= (x / std::tan(x) - 0.6) / (1 / std::tan(x) - x / (std::sin(x) * std::sin(x)));
  const double hic36 = half_sine_hic(kA, T, 2 * T * x / kPi);
  EXPECT_NEAR(result(j, "head_hic36")["value"].get<double>() / hic36 - 1, 0, 1e-3);
  // 3 ms clip (cumulative): the level held for T - 2 t1 = 3 ms, L = A sin(π t1 / T).
  const double clip = kA * std::sin(kPi * (T - 0.003) / 2 / T);
  // 2e-3 g: the clip is exact for the piecewise-linear curve, which lies within 6.6e-4 g of the sine.
  EXPECT_NEAR(result(j, "head_clip")["value"].get<double>(), clip, 2e-3);
  // Deflection D at Tc; rIRV against 34 mm.
  const auto def = result(j, "chest_deflection");
  EXPECT_EQ(def["unit"], "mm");
  // 3e-3 mm: CFC 180 passes the 25 Hz cosine with a gain 1 - (25/374)^4 = 1 - 2e-5 (8e-4 mm),
  // linear resampling of 0.05 ms steps D/2 (π h / Tc)² / 8 = 1.5e-4 mm.
  EXPECT_NEAR(def["value"].get<double>(), kD, 3e-3);
  EXPECT_NEAR(def["rirv"].get<double>(), def["value"].get<double>() / 34, 1e-12);
  // VC = SF δ δ' / DC with δ = D/2 (1 - cos u), u = π t / Tc: max of (1 - cos u) sin u at
  // u = 2π/3, value 3√3/4; so VCmax = SF (D² π / 4 Tc)(3√3/4) / DC at t = 2 Tc / 3 (H3: 1.3, 0.229 m).
  const double Dm = kD * 1e-3, Tc = kTc * 1e-3;
  const double vc = 1.3 * (Dm * Dm * kPi / (4 * Tc)) * (3 * std::sqrt(3.0) / 4) / 0.229;
  const auto v = result(j, "chest_vc");
  EXPECT_EQ(v["unit"], "m/s");
  // 1e-3 relative: the filter's 2e-5 gain loss in δ and δ', the 5-point stencil's O(h⁴) error
  // (1e-10) and the resampling above.
  EXPECT_NEAR(v["value"].get<double>() / vc - 1, 0, 1e-3);
  EXPECT_NEAR(v["time_s"][0].get<double>(), 2 * Tc / 3, 5e-5);  // one output step
  // The rigid body: 80 g in y.
  EXPECT_NEAR(result(j, "body_ay")["value"].get<double>(), kA, 2e-3);  // as the peak
  // The simulated pulse against its closed form: within 6.6e-4 g of it, so inside the corridor
  // ±(10 % + 2 g) everywhere, and ISO 18571 near 1 (Z = E_P = 1; E_M, E_S lose ~1e-4).
  EXPECT_NEAR(peak["corridor_fraction"].get<double>(), 1.0, 1e-12);
  EXPECT_GT(peak["iso18571"]["total"].get<double>(), 0.999);
  EXPECT_EQ(peak["iso18571"]["grade"], "excellent");
  std::printf(
      "measured: peak %.6f g at %.5f s, HIC15 %.4f (closed %.4f), HIC36 %.4f (closed %.4f), clip %.4f (closed "
      "%.4f), deflection %.5f mm, VC %.6f (closed %.6f) at %.5f s, body %.5f g, ISO 18571 %.5f\n",
      peak["value"].get<double>(), peak["time_s"][0].get<double>(), h15["value"].get<double>(), hic15,
      result(j, "head_hic36")["value"].get<double>(), hic36, result(j, "head_clip")["value"].get<double>(), clip,
      def["value"].get<double>(), v["value"].get<double>(), vc, v["time_s"][0].get<double>(),
      result(j, "body_ay")["value"].get<double>(), peak["iso18571"]["total"].get<double>());

  // One plot per criterion, each inline in report.html and as a file.
  const std::string html = slurp(out / "report.html");
  std::size_t svgs = 0;
  for (std::size_t p = html.find("<svg"); p != std::string::npos; p = html.find("<svg", p + 1)) ++svgs;
  EXPECT_EQ(svgs, 7u);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) files += e.path().extension() == ".svg";
  EXPECT_EQ(files, 7u);
  // Each plot also as PNG (post/png_plot): the signature, the SVG's size, and the run curve's
  // colour #1f77b4 (blue well above red) in it; every plot draws at least one run curve.
  std::size_t pngs = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    const hbm::test::PngImage img = hbm::test::read_png(e.path());
    EXPECT_TRUE(img.signature) << e.path();
    EXPECT_EQ(img.width, 720) << e.path();
    EXPECT_EQ(img.height, 420) << e.path();
    std::size_t blue = 0;
    for (const auto& p : img.pixels) blue += p.b - p.r > 60;
    EXPECT_GT(blue, 100u) << e.path();  // a curve across the plot is hundreds of pixels
  }
  EXPECT_EQ(pngs, 7u);
  EXPECT_EQ(result(j, "head_hic15")["plot_png"], "plots/02_head_hic15.png");
  EXPECT_NE(html.find("test: head"), std::string::npos);  // the test curve's legend entry
  const std::string csv = slurp(out / "results.csv");
  EXPECT_EQ(csv.rfind("run,name,criterion,value,unit,time_s,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8);
}

TEST(CliPost, CompareModePutsRunsOnOnePlot) {
  const fs::path d = run_dir();
  write_test_curves(d);
  write(d / "post.json", kConfig);
  fs::remove_all(d / "run2");
  fs::copy(d / "run1", d / "run2", fs::copy_options::recursive);
  fs::remove_all(d / "run2" / "post");
  const fs::path out = d / "cmp";
  const Result r = run("post " + (d / "run1").string() + " " + (d / "run2").string() + " --compare --config " +
                       (d / "post.json").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  EXPECT_EQ(j["results"].size(), 14u);
  EXPECT_EQ(result(j, "head_hic15", "run1")["value"], result(j, "head_hic15", "run2")["value"]);
  const std::string svg = slurp(out / "plots" / "02_head_hic15.svg");
  EXPECT_NE(svg.find(">run1: node 13 acceleration resultant</text>"), std::string::npos) << svg.substr(0, 400);
  EXPECT_NE(svg.find(">run2: node 13 acceleration resultant</text>"), std::string::npos);
  // Two runs without --compare: refused.
  EXPECT_EQ(run("post " + (d / "run1").string() + " " + (d / "run2").string()).status, 2);
}

/// Debian's chromium (scripts/setup.sh --with-chromium), or the browser HBM_CHROMIUM names (only
/// that one, when set); empty when absent.
std::string chromium() {
  if (const char* e = std::getenv("HBM_CHROMIUM")) return fs::exists(e) ? std::string(e) : std::string();
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(p)) return p;
  return {};
}

// The HTML report rendered by headless Chromium: the DOM it builds has one <svg> per plot, each
// with a run curve (a polyline with points), and a screenshot of the page shows the curves.
TEST(CliPost, ReportRendersInHeadlessChromium) {
  const std::string browser = chromium();
  if (browser.empty())
    GTEST_SKIP() << "chromium is not installed (scripts/setup.sh --with-chromium); report not rendered";
  const fs::path d = run_dir();
  write_test_curves(d);
  write(d / "post.json", kConfig);
  const fs::path out = d / "chromium";
  const Result r =
      run("post " + (d / "run1").string() + " --config " + (d / "post.json").string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string url = "file://" + fs::absolute(out / "report.html").string();
  const std::string flags =
      "--headless --no-sandbox --disable-gpu --user-data-dir=" + (d / "chromium_profile").string();
  ASSERT_EQ(std::system(("timeout 60 " + browser + " " + flags + " --dump-dom " + url + " > " +
                         (out / "dom.html").string() + " 2>/dev/null")
                            .c_str()),
            0);
  const std::string dom = slurp(out / "dom.html");
  std::size_t svgs = 0, curves = 0;
  for (std::size_t p = dom.find("<svg"); p != std::string::npos; p = dom.find("<svg", p + 1)) ++svgs;
  // polylines with at least two points ("x,y x,y ..."): the run, test and corridor curves
  for (std::size_t p = dom.find("<polyline"); p != std::string::npos; p = dom.find("<polyline", p + 1)) {
    const std::size_t a = dom.find("points=\"", p), b = dom.find('"', a + 8);
    if (a == std::string::npos || b == std::string::npos) continue;
    const std::string pts = dom.substr(a + 8, b - a - 8);
    curves += std::count(pts.begin(), pts.end(), ',') >= 2;
  }
  EXPECT_EQ(svgs, 7u);
  EXPECT_GE(curves, 7u + 3u);  // one run curve a plot, and head_peak's test curve and two corridor bounds
  EXPECT_NE(dom.find("head_hic15"), std::string::npos);
  // Screenshot of the page (1200 x 4000 px: the tables and seven 420 px plots).
  const fs::path shot = out / "report.png";
  ASSERT_EQ(std::system(("timeout 60 " + browser + " " + flags +
                         " --window-size=1200,4000 --screenshot=" + shot.string() + " " + url + " > /dev/null 2>&1")
                            .c_str()),
            0);
  const hbm::test::PngImage img = hbm::test::read_png(shot);
  EXPECT_TRUE(img.signature);
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 4000);
  std::size_t blue = 0, ink = 0;
  for (const auto& p : img.pixels) blue += p.b - p.r > 60, ink += p.r < 200 || p.g < 200 || p.b < 200;
  // Seven plots with a run curve of some hundreds of pixels each, and text and grid lines.
  EXPECT_GT(blue, 7u * 300u);
  EXPECT_GT(ink, 20000u);
  std::printf("measured: chromium DOM %zu svg, %zu curves; screenshot %zu curve pixels, %zu inked\n", svgs, curves,
              blue, ink);
}

// A deck whose history nodes are named (*DATABASE_HISTORY_NODE_ID headings, the naming contract of
// docs/user-guide.md): `hbm post RUN` without --config gives the head, excursion and chest criteria.
TEST(CliPost, NamedPointsGiveDefaultCriteriaWithoutAConfig) {
  const fs::path d = run_dir();
  write(d / "named.k", pulse_deck(true));
  const Result s = run("solve " + (d / "named.k").string() + " --out " + (d / "named").string() + " -q");
  ASSERT_EQ(s.status, 0) << s.out;
  const Result r = run("post " + (d / "named").string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(slurp(d / "named" / "post" / "results.json"));
  const double T = kT * 1e-3;
  EXPECT_NEAR(result(j, "head_hic15", "named")["value"].get<double>() / half_sine_hic(kA, T, 0.015) - 1, 0,
              1e-3);  // as in CriteriaOfAPrescribedPulseRunMatchTheirClosedForms
  EXPECT_NEAR(result(j, "head_accel", "named")["value"].get<double>(), kA, 2e-3);
  EXPECT_NEAR(result(j, "chest_deflection_mid", "named")["value"].get<double>(), kD, 3e-3);
  // Head excursion of node 13 from rest under a = A sin(π t / T) (0 after T), relative to the fixed
  // H_POINT: x(t) = (A T / π)(t - (T / π) sin(π t / T)) up to T, then x(T) + (2 A T / π)(t - T).
  const auto he = result(j, "head_excursion", "named");
  const double t = he["time_s"][0].get<double>() * 1e3, Amm = kA * kG * 1e-3;  // ms, mm/ms²
  const double x = t <= kT ? Amm * kT / kPi * (t - kT / kPi * std::sin(kPi * t / kT))
                           : Amm * kT * kT / kPi + 2 * Amm * kT / kPi * (t - kT);
  EXPECT_NEAR(t, 40, 0.05);  // the last output step: the head moves forward to the end
  // The load curve is the sine's chords at h = 0.1 ms: on each interval they lie below it by
  // A sin (π/T)² (s - t_k)(t_k+1 - s) / 2, on average (π h / T)² / 12 = 9.1e-6 of the sine, so the
  // deck's head travels x (1 - (π h / T)² / 12) (3.4e-3 mm less at 40 ms). Tolerance 5e-4 mm:
  // linear resampling of 0.05 ms steps, A h² / 8 = 2.5e-4 mm, and the chords' O(h⁴) remainder.
  const double chords = 1 - std::pow(kPi * 0.1 / kT, 2) / 12;
  EXPECT_NEAR(he["value"].get<double>(), x * chords, 5e-4);
  EXPECT_EQ(he["unit"], "mm");
  EXPECT_NEAR(he["extra"]["lateral"].get<double>(), 0, 1e-9);  // no y or z motion: exact zeros
  std::printf("measured: named run head excursion %.5f mm at %.4f ms (closed %.5f, with the chords %.5f)\n",
              he["value"].get<double>(), t, x, x * chords);
}

// Bad input: exit 2, the message names what is wrong, and no output folder is left (not even a partial one).
TEST(CliPost, BadInputIsNamedAndLeavesNoReport) {
  const fs::path d = run_dir();
  write_test_curves(d);
  auto expect_refused = [&](const std::string& config, const std::string& message) {
    write(d / "bad.json", config);
    const fs::path out = d / "bad_out";
    fs::remove_all(out);
    const Result r =
        run("post " + (d / "run1").string() + " --config " + (d / "bad.json").string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(d))
      EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << e.path();
  };
  const std::string node = R"("channel": {"source": "node", "id": 13, "quantity": "acceleration"})";
  expect_refused(R"({"criteria": [{"criterion": "peak", "channel": {"source": "node", "id": 999}}]})",
                 "criteria[0] (peak).channel: run " + (d / "run1").string() +
                     ": node 999 is not in /nodout/ids (there: 13, 11, 12)");
  expect_refused(R"({"criteria": [{"criterion": "peak", "channel": {"source": "airbag", "id": 1}}]})",
                 "history.h5 has no /abstat (the deck has no control-volume airbags)");
  expect_refused(R"({"criteria": [{"criterion": "hic99", )" + node + "}]}",
                 "criteria[0].criterion: unknown criterion 'hic99'");
  // A malformed test CSV: file, line and field.
  write(d / "broken.csv", "time [s], head [g]\n0.0, 1\n0.0001, 1..5\n");
  expect_refused(
      R"({"criteria": [{"criterion": "peak", "test": {"file": "broken.csv", "channel": "head"}, )" + node + "}]}",
      (d / "broken.csv").string() + ":3: field 2 '1..5' is not a number");
  // An existing folder that is not an earlier post output is not replaced.
  fs::create_directories(d / "keep");
  write(d / "keep" / "mine.txt", "x");
  write(d / "ok.json", std::string(R"({"criteria": [{"criterion": "peak", )") + node + "}]}");
  const Result k = run("post " + (d / "run1").string() + " --config " + (d / "ok.json").string() + " --out " +
                       (d / "keep").string());
  EXPECT_EQ(k.status, 2) << k.out;
  EXPECT_TRUE(fs::exists(d / "keep" / "mine.txt"));
}

}  // namespace
