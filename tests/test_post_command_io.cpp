// hbm post inputs (post/recorded, post/channels, post/post_config) and the SVG writer:
// an ISO-MME folder written by hand and its CSV twin read into the same channels;
// every history.h5 source read from a hand-written file with known values; bad input
// named by file, line and field / key.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>

#include "post/channels.hpp"
#include "post/h5_util.hpp"
#include "post/post_config.hpp"
#include "post/post_eval.hpp"
#include "post/recorded.hpp"
#include "post/svg_plot.hpp"
#include "error_of.hpp"

namespace hbm::post {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hbm_post_io_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

using test::error_of;

// Two channels at 10 kHz from t = -1 ms: head acceleration x in g and chest deflection in mm.
constexpr int kSamples = 40;
double head_g(int i) { return 50 * std::sin(0.2 * i) + 0.125 * i; }
double chest_mm(int i) { return 12.5 * (1 - std::cos(0.1 * i)); }

/// ISO-MME layout (from memory of ISO/TS 13499; docs/user-guide.md): NAME.mme, Channel/NAME.chn, Channel/NAME.001...
fs::path write_iso_mme(const fs::path& root, const std::string& samples_line_override = "") {
  const fs::path dir = root / "T001";
  write(dir / "T001.mme",
        "Data format edition number  :1.6\nLaboratory name             :hbm tests\n"
        "Laboratory test ref. number :T001\nNumber of test objects      :1\n");
  write(dir / "Channel" / "T001.chn",
        "Instrumentation standard    :ISO 6487\nNumber of channels          :2\n"
        "Name of channel 001         :11HEAD0000H3ACXA / Head acceleration X\n"
        "Name of channel 002         :11CHST0000H3DSXC / Chest deflection X\n");
  auto channel = [&](const std::string& code, const std::string& unit, double (*f)(int), const std::string& n) {
    std::string s = "Name of the channel         :" + code + "\nChannel code                :" + code +
                    "\nUnit                        :" + unit + "\nChannel frequency class     :1000\n" +
                    "Number of samples           :" + n + "\nTime of first sample        :-0.001\n" +
                    "Sampling interval           :0.0001\nData source                 :test\n";
    for (int i = 0; i < kSamples; ++i) s += fmt::format("{:.17g}\n", f(i));
    return s;
  };
  const std::string n = samples_line_override.empty() ? std::to_string(kSamples) : samples_line_override;
  write(dir / "Channel" / "T001.001", channel("11HEAD0000H3ACXA", "g", head_g, n));
  write(dir / "Channel" / "T001.002", channel("11CHST0000H3DSXC", "mm", chest_mm, std::to_string(kSamples)));
  return dir;
}

/// The CSV twin: time in ms, head in m/s^2, chest in m (other units, same signal).
fs::path write_csv_twin(const fs::path& root) {
  std::string s = "# CSV twin of T001\ntime [ms], 11HEAD0000H3ACXA [m/s^2], 11CHST0000H3DSXC [m]\n";
  for (int i = 0; i < kSamples; ++i)
    s += fmt::format("{:.17g}, {:.17g}, {:.17g}\n", -1.0 + 0.1 * i, head_g(i) * kStandardGravity, chest_mm(i) * 1e-3);
  write(root / "T001.csv", s);
  return root / "T001.csv";
}

TEST(PostInput, IsoMmeFolderAndItsCsvTwinReadIntoTheSameChannels) {
  const fs::path dir = temp_dir("twin");
  const RecordedData mme = read_recorded(write_iso_mme(dir));
  const RecordedData csv = read_recorded(write_csv_twin(dir));
  ASSERT_EQ(mme.channels.size(), 2u);
  ASSERT_EQ(csv.channels.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const Channel &a = mme.channels[c], &b = csv.channels[c];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.quantity, b.quantity);
    ASSERT_EQ(a.t.size(), static_cast<std::size_t>(kSamples));
    ASSERT_EQ(b.t.size(), a.t.size());
    for (std::size_t i = 0; i < a.t.size(); ++i) {
      // Round-off only: the two files hold the same numbers in different units (17 digits,
      // one multiplication each way), so 1e-12 relative.
      EXPECT_NEAR(a.t[i], b.t[i], 1e-15) << i;
      EXPECT_NEAR(a.y[i], b.y[i], 1e-12 * (std::abs(a.y[i]) + 1e-3)) << c << " " << i;
    }
  }
  EXPECT_EQ(mme.channels[0].quantity, Quantity::acceleration);
  EXPECT_NEAR(mme.channels[0].y[10], head_g(10) * kStandardGravity, 1e-12);  // SI inside
  EXPECT_NEAR(mme.channels[0].t[0], -0.001, 1e-18);
  EXPECT_EQ(mme.channels[0].cfc, 1000);  // filter class letter A of the channel code
  EXPECT_EQ(mme.channels[1].cfc, 180);   // C
  fs::remove_all(dir);
}

TEST(PostInput, MalformedCsvIsNamedByFileLineAndField) {
  const fs::path dir = temp_dir("badcsv");
  const fs::path p = dir / "bad.csv";
  write(p, "time [s], a [g]\n0, 1\n0.001, x1\n");
  EXPECT_EQ(error_of([&] { read_csv(p); }), p.string() + ":3: field 2 'x1' is not a number");
  write(p, "time [s], a [g]\n0, 1\n0.001, 2, 3\n");
  EXPECT_EQ(error_of([&] { read_csv(p); }), p.string() + ":3: 3 fields, the header has 2");
  write(p, "time [s], a [furlong]\n0, 1\n0.001, 2\n");
  EXPECT_EQ(error_of([&] { read_csv(p); }), p.string() + ":1: field 2 'a [furlong]': unknown unit 'furlong'");
  write(p, "time [s], a\n0, 1\n");
  EXPECT_EQ(error_of([&] { read_csv(p); }), p.string() + ":1: field 2 'a': header needs 'name [unit]'");
  write(p, "a [g], time [s]\n0, 1\n");
  EXPECT_NE(error_of([&] { read_csv(p); }).find(":1: field 1 'a [g]': the first column must be time"),
            std::string::npos);
  write(p, "time [s], a [g]\n0, 1\n0.002, 2\n0.001, 3\n");
  EXPECT_EQ(error_of([&] { read_csv(p); }),
            p.string() + ":4: field 1 (time) 0.001 is not after the previous sample's 0.002");
  fs::remove_all(dir);
}

TEST(PostInput, MalformedIsoMmeIsNamedByFileLineAndKey) {
  const fs::path dir = temp_dir("badmme");
  write_iso_mme(dir, "41");
  const fs::path ch = dir / "T001" / "Channel" / "T001.001";
  EXPECT_EQ(error_of([&] { read_iso_mme(dir / "T001"); }),
            ch.string() + ":5: 'Number of samples' is 41 but the file has 40");
  write_iso_mme(dir, "forty");
  EXPECT_EQ(error_of([&] { read_iso_mme(dir / "T001"); }),
            ch.string() + ":5: 'Number of samples' value 'forty' is not a number");
  write_iso_mme(dir);
  { std::ofstream(ch, std::ios::app) << "1.5e\n"; }
  EXPECT_EQ(error_of([&] { read_iso_mme(dir / "T001"); }),
            ch.string() + fmt::format(":{}: sample '1.5e' is not a number", 9 + kSamples));
  write_iso_mme(dir);
  fs::remove(dir / "T001" / "Channel" / "T001.002");
  EXPECT_NE(error_of([&] { read_iso_mme(dir / "T001"); }).find("channel 2 of 2 is missing"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PostInput, ConfigRefusesUnknownCriteriaAndKeysByName) {
  const fs::path p = "post.json";
  auto cfg = [&](const std::string& crit) { return "{\"criteria\": [" + crit + "]}"; };
  const std::string chan = R"("channel": {"source": "node", "id": 1, "quantity": "acceleration"})";
  EXPECT_NE(error_of([&] {
              parse_post_config(cfg(R"({"criterion": "hic99", )" + chan + "}"), p);
            }).find("post.json: criteria[0].criterion: unknown criterion 'hic99' (known: peak, max, min, hic15"),
            std::string::npos);
  EXPECT_EQ(error_of([&] {
              parse_post_config(cfg(R"({"criterion": "hic15", "cfc": 1000, "chanel": {}, )" + chan + "}"), p);
            }),
            "post.json: criteria[0].chanel: unknown key");
  EXPECT_EQ(error_of([&] {
              parse_post_config(cfg(R"({"criterion": "peak", "channel": {"source": "node", "id": 1, "colour": 3}})"),
                                p);
            }),
            "post.json: criteria[0].channel.colour: unknown key");
  EXPECT_EQ(error_of([&] { parse_post_config(cfg(R"({"criterion": "peak", "cfc": 100, )" + chan + "}"), p); }),
            "post.json: criteria[0].cfc: must be 60, 180, 600, 1000, 0 or \"none\"");
  EXPECT_EQ(error_of([&] {
              parse_post_config(cfg(R"({"criterion": "nij", "channels": {"fx": {"source": "joint", "id": 1}}})"), p);
            }),
            "post.json: criteria[0].channels.fz: missing");
  EXPECT_NE(error_of([&] { parse_post_config("{\"criteria\": [", p); }).find("post.json: not valid JSON"),
            std::string::npos);
  const PostConfig ok = parse_post_config(
      cfg(R"({"name": "head", "criterion": "hic15", "cfc": 1000, "irv": {"table": "3yo", "key": "HIC"}, )" + chan +
          R"(, "test": {"file": "t.csv", "channel": "a"}})"),
      "/x/y/post.json");
  ASSERT_EQ(ok.criteria.size(), 1u);
  EXPECT_EQ(ok.criteria[0].cfc, 1000);
  EXPECT_EQ(ok.criteria[0].test->file, fs::path("/x/y/t.csv"));  // relative to the config's folder
  EXPECT_EQ(ok.criteria[0].channels.at("signal").run.ids, std::vector<int>{1});
}

// The example configuration of docs/user-guide.md parses (so the guide stays in step with the reader).
TEST(PostInput, UserGuideExampleConfigParses) {
  std::ifstream in(fs::path(HBM_SOURCE_DIR) / "docs" / "user-guide.md");
  const std::string guide{std::istreambuf_iterator<char>(in), {}};
  const auto section = guide.find("### `hbm post");
  ASSERT_NE(section, std::string::npos);
  const auto begin = guide.find("```json\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = guide.find("```", begin + 8);
  const PostConfig c = parse_post_config(guide.substr(begin + 8, end - begin - 8), "user-guide.md");
  EXPECT_EQ(c.criteria.size(), 8u);
  EXPECT_EQ(c.criteria[4].channels.size(), 3u);  // nij: fx fz my
}

// A history.h5 written by hand with the schema's names (docs/hdf5-schema.md) and known
// values: each source reads the right dataset, column and unit factor (mm/ms/kg deck units).
TEST(PostInput, EverySourceReadsItsHistoryGroup) {
  const fs::path dir = temp_dir("sources");
  {
    h5::Hid f = h5::create_file(dir / "history.h5");
    const std::vector<double> t{0, 1, 2};  // ms
    auto group = [&](const char* g, const char* ids_name, std::vector<int> ids) {
      h5::Hid grp = h5::create_group(f.get(), g, dir);
      const hsize_t n = t.size(), m = ids.size();
      h5::write_dataset(grp.get(), "time", h5::f64(), std::vector<hsize_t>{n}, t.data(), dir);
      h5::write_dataset(grp.get(), ids_name, h5::i32(), std::vector<hsize_t>{m}, ids.data(), dir);
      return grp;
    };
    // value = 100 * row + 10 * item + component (+1 so nothing is 0)
    auto vec = [&](hid_t g, const char* name, hsize_t items) {
      std::vector<double> v;
      for (hsize_t r = 0; r < 3; ++r)
        for (hsize_t i = 0; i < items; ++i)
          for (int k = 0; k < 3; ++k) v.push_back(100.0 * r + 10.0 * i + k + 1);
      h5::write_dataset(g, name, h5::f64(), std::vector<hsize_t>{3, items, 3}, v.data(), dir);
    };
    auto scal = [&](hid_t g, const char* name, hsize_t items) {
      std::vector<double> v;
      for (hsize_t r = 0; r < 3; ++r)
        for (hsize_t i = 0; i < items; ++i) v.push_back(100.0 * r + 10.0 * i + 1);
      h5::write_dataset(g, name, h5::f64(), std::vector<hsize_t>{3, items}, v.data(), dir);
    };
    {
      auto g = group("rbdout", "ids", {5, 7});
      vec(g.get(), "acceleration", 2);
    }
    {
      auto g = group("rcforc", "ids", {1, 2});
      vec(g.get(), "slave_force", 2);
      vec(g.get(), "master_force", 2);
    }
    {
      auto g = group("jntforc", "ids", {3});
      vec(g.get(), "force", 1);
      vec(g.get(), "moment", 1);
    }
    {
      auto g = group("secforc", "ids", {8, 9});
      vec(g.get(), "force", 2);
      vec(g.get(), "moment", 2);
    }
    {
      auto g = group("abstat", "ids", {1, 2});
      scal(g.get(), "pressure", 2);
      scal(g.get(), "volume", 2);
    }
    {
      auto g = group("sbtout", "belt_ids", {11, 12});
      scal(g.get(), "belt_force", 2);
      const std::vector<int> r{4};
      h5::write_dataset(g.get(), "retractor_ids", h5::i32(), std::vector<hsize_t>{1}, r.data(), dir);
      scal(g.get(), "retractor_pullout", 1);
    }
  }
  const RunUnits mm_ms_kg;
  auto read = [&](RunChannelSpec s) { return finish_signal(read_run_signal(dir, s, mm_ms_kg), 0); };
  // rigid body 7 (item 1), acceleration y of row 2: 100*2 + 10 + 2 = 212 mm/ms² = 212e3 m/s².
  Channel c = read({"rigid_body", {7}, "acceleration", "y", "slave"});
  EXPECT_DOUBLE_EQ(c.y[2], 212e3);
  EXPECT_DOUBLE_EQ(c.t[2], 2e-3);
  c = read({"contact", {2}, "force", "resultant", "master"});  // kN -> N, resultant of (211, 212, 213)
  EXPECT_NEAR(c.y[2], 1e3 * std::sqrt(211.0 * 211 + 212 * 212 + 213 * 213), 1e-9);
  c = read({"joint", {3}, "moment", "z", "slave"});  // kN·mm = N·m
  EXPECT_DOUBLE_EQ(c.y[1], 103.0);
  EXPECT_EQ(c.quantity, Quantity::moment);
  c = read({"section", {9}, "force", "x", "slave"});  // section 9 (item 1), row 1: 100 + 10 + 1 kN
  EXPECT_DOUBLE_EQ(c.y[1], 111e3);
  EXPECT_EQ(c.quantity, Quantity::force);
  c = read({"section", {8}, "moment", "y", "slave"});  // item 0, row 2: 200 + 2 kN·mm = N·m
  EXPECT_DOUBLE_EQ(c.y[2], 202.0);
  EXPECT_EQ(c.quantity, Quantity::moment);
  c = read({"airbag", {2}, "pressure", "", "slave"});  // GPa -> Pa
  EXPECT_DOUBLE_EQ(c.y[1], 111e9);
  c = read({"airbag", {1}, "volume", "", "slave"});  // mm³ -> m³
  EXPECT_DOUBLE_EQ(c.y[0], 1e-9);
  c = read({"belt", {12}, "force", "", "slave"});
  EXPECT_DOUBLE_EQ(c.y[2], 211e3);
  c = read({"retractor", {4}, "pullout", "", "slave"});  // mm -> m
  EXPECT_DOUBLE_EQ(c.y[1], 0.101);
  // What is not there is named.
  EXPECT_EQ(error_of([&] {
              read({"belt", {13}, "force", "", "slave"});
            }),
            fmt::format("run {}: belt 13 is not in /sbtout/belt_ids (there: 11, 12)", dir.string()));
  EXPECT_EQ(error_of([&] {
              read({"node", {1}, "acceleration", "", "slave"});
            }),
            fmt::format("run {}: history.h5 has no /nodout (the deck has no *DATABASE_HISTORY_NODE)", dir.string()));
  EXPECT_EQ(
      error_of([&] {
        read({"airbag", {1}, "colour", "", "slave"});
      }),
      "channel.quantity: airbag has no 'colour' (known: pressure, volume, temperature, gas_mass, inflow, outflow)");
  EXPECT_NE(error_of([&] {
              read({"slipring", {1}, "slip", "", "slave"});
            }).find("slipring 1 is not in /sbtout/slipring_ids (the run has none)"),
            std::string::npos);
  fs::remove_all(dir);
}

// Nij, BrIC and a table rIRV on recorded channels (kN, kN·mm, ms): hand values.
TEST(PostEvaluate, NijBricAndTableIrvOnRecordedChannels) {
  const fs::path dir = temp_dir("eval");
  // Fz = 3.403 kN = Fzt/2 (tension), My = -67.5 kN·mm = -Mye/2 (extension; Hybrid III 50M
  // intercepts 6806 N, 135 N·m), Fx = 0: NTE = 1/2 + 1/2 = 1. ωx = 33.125 rad/s = ωxC/2
  // (average critical values), ωy = ωz = 0: BrIC = 0.5. Deflection 17 mm = 0.5 x 34 mm.
  std::string csv = "time [ms], fx [kN], fz [kN], my [kNmm], wx [rad/s], wy [rad/s], wz [rad/s], d [mm]\n";
  for (int i = 0; i <= 30; ++i)
    csv += fmt::format("{}, 0, 3.403, -67.5, 33.125, 0, 0, {}\n", 0.1 * i, i == 15 ? 17.0 : 1.0);
  write(dir / "neck.csv", csv);
  auto ch = [](const char* n) { return fmt::format(R"({{"source": "file", "file": "neck.csv", "name": "{}"}})", n); };
  const std::string json = fmt::format(
      R"({{"criteria": [{{"name": "n", "criterion": "nij", "channels": {{"fx": {}, "fz": {}, "my": {}}}}},
                        {{"name": "b", "criterion": "bric", "channels": {{"wx": {}, "wy": {}, "wz": {}}}}},
                        {{"name": "d", "criterion": "deflection", "channel": {},
                          "irv": {{"table": "3yo", "key": "sternum_displacement"}}}}]}})",
      ch("fx"), ch("fz"), ch("my"), ch("wx"), ch("wy"), ch("wz"), ch("d"));
  const PostConfig cfg = parse_post_config(json, dir / "post.json");
  const auto r = evaluate(cfg, {{dir, "rec"}});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0].value, 1.0, 1e-12);  // round-off of the unit conversions
  EXPECT_EQ(r[0].extra[0].first, "NTE");
  EXPECT_NEAR(r[0].extra[0].second, 1.0, 1e-12);
  EXPECT_NEAR(r[1].value, 0.5, 1e-12);
  EXPECT_NEAR(r[2].value, 17.0, 1e-12);
  EXPECT_EQ(r[2].unit, "mm");
  EXPECT_NEAR(r[2].times[0], 1.5e-3, 1e-15);
  EXPECT_NEAR(*r[2].rirv, 0.5, 1e-12);  // 0.017 m / 0.034 m
  // A criterion on the wrong quantity is refused by name.
  const PostConfig bad = parse_post_config(
      fmt::format(R"({{"criteria": [{{"name": "h", "criterion": "hic15", "channel": {}}}]}})", ch("fz")),
      dir / "p.json");
  EXPECT_EQ(error_of([&] {
              evaluate(bad, {{dir, "rec"}});
            }),
            "criteria[0] (h): hic15 needs a channel of acceleration; 'fz' is force");
  fs::remove_all(dir);
}

TEST(PostPlot, TicksAndSvgStructure) {
  const auto u = nice_ticks(0, 1, 5);
  ASSERT_EQ(u.size(), 6u);
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_NEAR(u[i], 0.2 * static_cast<double>(i), 1e-15);
  const auto t = nice_ticks(-3.7, 81.2, 6);  // step 20: -0 ... 80
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t.front(), 0);
  EXPECT_DOUBLE_EQ(t.back(), 80);
  PlotSpec p;
  p.title = "head <a>", p.x_label = "time [ms]", p.y_label = "acceleration [g]";
  p.series = {{"run", {0, 1, 2}, {0, 5, 0}}, {"test", {0, 2}, {1, 1}, PlotSeries::Style::test}};
  p.markers = {1.0};
  const std::string svg = render_svg(p);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("head &lt;a&gt;"), std::string::npos);
  EXPECT_NE(svg.find(">time [ms]</text>"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"6 3\""), std::string::npos);                               // the test curve
  EXPECT_NE(svg.find("stroke=\"#2ca02c\" stroke-dasharray=\"4 4\""), std::string::npos);            // the marker
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '<') - std::count(svg.begin(), svg.end(), '>'), 0);  // tags closed
}

}  // namespace
}  // namespace hbm::post
