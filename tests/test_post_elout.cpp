// hbm post on element output (history.h5 /elout): the "elout" channel source and the
// rib_strain criterion (peak over time of the largest principal strain over each rib's
// elements, with its time and element) on a history.h5 written by HistoryWriter with
// hand-made tensors whose principal values and peaks are known in closed form.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "error_of.hpp"
#include "post/channels.hpp"
#include "post/post_config.hpp"
#include "post/post_eval.hpp"
#include "post/results.hpp"

namespace hbm::post {
namespace {

namespace fs = std::filesystem;
using test::error_of;

constexpr int kRows = 21;                 // t = 0, 0.1, ..., 2 ms (deck units mm, ms, kg)
double bump(int i) { return std::sin(3.14159265358979 * i / 20.0); }  // 0 .. 1 (i = 10) .. 0
double tent(int i) { return std::min(i, 14 - i) > 0 ? std::min(i, 14 - i) : 0; }  // peak 7 at i = 7

// Shells 11, 12, 13 (rib "r4l") and 21 (rib "r5l"); mid-surface strain T per element (xx yy zz xy yz zx),
// inner surface 0.5 T, outer 1.5 T (membrane T plus and minus a bending part 0.5 T):
//  11: xx = 0.01 bump                        -> max principal 0.01 bump
//  12: xx = 0.02, yy = -0.01, xy = 0.01 (x bump) -> 0.005 + sqrt(0.015^2 + 0.01^2) at the bump's peak
//  13: xx = 0.001 i                           -> 0.02 at the end (below 12's peak)
//  21: xy = 0.004 tent (pure shear)           -> |xy|, 0.028 at i = 7
// Solid 5, 2 points: stress xx = 0.1 i GPa at point 1, 0 at point 0; plastic strain 0.01 i at point 1.
fs::path write_run(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("hbm_post_elout_{}_{}", name, getpid());
  fs::remove_all(dir);
  HistoryWriter w(dir, {});
  w.add_elout(EloutKind::shell, {11, 12, 13, 21}, {2, 2, 2, 1});
  w.add_elout(EloutKind::solid, {5}, {2});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < kRows; ++i) {
    const double b = bump(i);
    const std::vector<double> mid = {0.01 * b, 0, 0, 0, 0, 0,  0.02 * b, -0.01 * b, 0, 0.01 * b, 0, 0,
                                     0.001 * i, 0, 0, 0, 0, 0, 0, 0, 0, 0.004 * tent(i), 0, 0};
    std::vector<double> strain(4 * 3 * 6);
    for (int e = 0; e < 4; ++e)
      for (int sf = 0; sf < 3; ++sf)
        for (int k = 0; k < 6; ++k) strain[(e * 3 + sf) * 6 + k] = (0.5 + 0.5 * sf) * mid[e * 6 + k];
    std::vector<double> stress(4 * 2 * 6, 0.0), plastic(4 * 2, 0.0);
    for (int k = 0; k < 6; ++k) stress[(3 * 2 + 1) * 6 + k] = nan;  // shell 21 has one point
    plastic[3 * 2 + 1] = nan;
    w.append_elout(EloutKind::shell, {0.1 * i, stress.data(), strain.data(), plastic.data()});
    std::vector<double> s_stress(2 * 6, 0.0), s_strain(2 * 6, 0.0), s_plastic{0.0, 0.01 * i};
    s_stress[6] = 0.1 * i;
    w.append_elout(EloutKind::solid, {0.1 * i, s_stress.data(), s_strain.data(), s_plastic.data()});
  }
  w.finish();
  return dir;
}

RunChannelSpec elout(const std::string& kind, int id, const std::string& q, const std::string& comp,
                     const std::string& point = "max") {
  RunChannelSpec s;
  s.source = "elout", s.kind = kind, s.ids = {id}, s.quantity = q, s.component = comp, s.point = point;
  return s;
}

TEST(PostElout, ChannelComponentsPointsAndUnits) {
  const fs::path dir = write_run("channel");
  const RunUnits units;  // mm, ms, kg: stress GPa -> Pa, time ms -> s
  auto read = [&](const RunChannelSpec& s) { return finish_signal(read_run_signal(dir, s, units), 0); };
  // Shell 12 at the bump's peak (row 10, t = 1 ms): principal values of the 2D tensor, exact
  // up to the closed-form eigenvalue round-off (1e-15 relative).
  const double max12 = 0.005 + std::hypot(0.015, 0.01), min12 = 0.005 - std::hypot(0.015, 0.01);
  // Default point "max": the largest over the surfaces, here the outer one (1.5 T).
  Channel c = read(elout("shell", 12, "strain", ""));  // default component: max_principal
  EXPECT_EQ(c.quantity, Quantity::dimensionless);
  EXPECT_NEAR(c.t[10], 1e-3, 1e-15);
  EXPECT_NEAR(c.y[10], 1.5 * max12, 1e-15);
  EXPECT_NEAR(read(elout("shell", 12, "strain", "", "mid")).y[10], max12, 1e-15);
  EXPECT_NEAR(read(elout("shell", 12, "strain", "", "1")).y[10], max12, 1e-15);  // index 1 = mid
  EXPECT_NEAR(read(elout("shell", 12, "strain", "", "inner")).y[10], 0.5 * max12, 1e-15);
  EXPECT_NEAR(read(elout("shell", 12, "strain", "", "outer")).y[10], 1.5 * max12, 1e-15);
  // min over the in-plane tensor's eigenvalues and zz = 0: the smaller of min12 (< 0) and 0; the
  // largest of those over the surfaces is the inner one's, the smallest the outer one's.
  EXPECT_NEAR(read(elout("shell", 12, "strain", "min_principal")).y[10], 0.5 * min12, 1e-15);
  EXPECT_NEAR(read(elout("shell", 12, "strain", "min_principal", "min")).y[10], 1.5 * min12, 1e-15);
  EXPECT_DOUBLE_EQ(read(elout("shell", 12, "strain", "xy", "mid")).y[10], 0.01);
  // Solid 5: point 1 carries xx = 0.1 i GPa; "max" over points and index 1 agree, index 0 is 0.
  c = read(elout("solid", 5, "stress", "xx"));
  EXPECT_EQ(c.quantity, Quantity::pressure);
  EXPECT_NEAR(c.y[4], 0.4e9, 1e-6);
  EXPECT_NEAR(read(elout("solid", 5, "stress", "von_mises", "1")).y[4], 0.4e9, 1e-6);  // uniaxial: |sxx|
  EXPECT_EQ(read(elout("solid", 5, "stress", "xx", "0")).y[4], 0.0);
  EXPECT_EQ(read(elout("solid", 5, "stress", "xx", "min")).y[4], 0.0);
  EXPECT_NEAR(read(elout("solid", 5, "plastic_strain", "")).y[20], 0.2, 1e-15);
  // Shell 21 has one point: "max" skips the NaN padding; point 1 does not exist.
  EXPECT_EQ(read(elout("shell", 21, "stress", "xx")).y[3], 0.0);
  EXPECT_EQ(error_of([&] { read(elout("shell", 21, "stress", "xx", "1")); }),
            "channel.point: shell element 21 has 1 points (0 to 0)");
  EXPECT_EQ(error_of([&] { read(elout("shell", 12, "strain", "xx", "3")); }),
            "channel.point: shell strain has the surfaces inner, mid, outer (0 to 2); point 3 does not exist");
  EXPECT_EQ(error_of([&] { read(elout("shell", 12, "stress", "xx", "outer")); }),
            "channel.point: 'outer' names a shell strain surface; shell stress has points (max, min or a point "
            "index from 0)");
  EXPECT_EQ(error_of([&] { read(elout("shell", 12, "strain", "von_mises")); }),
            "channel.component: 'von_mises' (xx, yy, zz, xy, yz, zx, max_principal, min_principal)");
  EXPECT_EQ(error_of([&] { read(elout("shell", 99, "strain", "")); }),
            fmt::format("run {}: shell element 99 is not in /elout/shell/ids (there: 11, 12, 13, 21)", dir.string()));
  EXPECT_EQ(error_of([&] { read(elout("shell", 12, "temperature", "")); }),
            "channel.quantity: elout has no 'temperature' (known: stress, strain, plastic_strain)");
  fs::remove_all(dir);
}

TEST(PostElout, PrincipalValuesOfAKnownTensor) {
  // R diag(3, 1, -2) R^T for R the rotation by 30 degrees about z (xx = 3c^2 + s^2,
  // yy = 3s^2 + c^2, xy = 2cs, zz = -2): eigenvalues are invariant, so (-2, 1, 3) to
  // round-off (1e-14 of the largest).
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  const double t[6] = {3 * c * c + s * s, 3 * s * s + c * c, -2.0, 2 * c * s, 0, 0};
  const auto e = principal_values(t);
  EXPECT_NEAR(e[0], -2.0, 1e-14);
  EXPECT_NEAR(e[1], 1.0, 1e-14);
  EXPECT_NEAR(e[2], 3.0, 1e-14);
  const double full[6] = {1.0, 2.0, 3.0, 0.5, -0.25, 0.75};  // trace and determinant kept
  const auto f = principal_values(full);
  EXPECT_NEAR(f[0] + f[1] + f[2], 6.0, 1e-13);
  const double det = 1.0 * (2.0 * 3.0 - 0.0625) - 0.5 * (0.5 * 3.0 - (-0.25) * 0.75) + 0.75 * (0.5 * -0.25 - 2.0 * 0.75);
  EXPECT_NEAR(f[0] * f[1] * f[2], det, 1e-13);
}

TEST(PostElout, RibStrainPeaksPerRib) {
  const fs::path dir = write_run("ribs");
  const PostConfig cfg = parse_post_config(R"({
    "criteria": [{"name": "rib strain", "criterion": "rib_strain", "irv": 0.03,
                  "ribs": [{"name": "r4l", "ids": [11, 12, 13]}, {"name": "r5l", "ids": [21]}]}]})",
                                           "post.json");
  const auto res = evaluate(cfg, {{dir, "run"}});
  ASSERT_EQ(res.size(), 1u);
  const CriterionResult& r = res[0];
  auto extra = [&](const std::string& k) {
    for (const auto& [name, v] : r.extra)
      if (name == k) return v;
    ADD_FAILURE() << "no extra " << k;
    return 0.0;
  };
  // r4l: element 12 at the bump's peak (t = 1 ms); r5l: element 21 at the tent's top (t = 0.7 ms),
  // both on the outer surface (1.5 T). Values exact up to the eigenvalue round-off (1e-15); times
  // are sample times (1e-15 s).
  EXPECT_NEAR(extra("r4l"), 1.5 * (0.005 + std::hypot(0.015, 0.01)), 1e-15);
  EXPECT_NEAR(extra("r4l.time_s"), 1e-3, 1e-15);
  EXPECT_EQ(extra("r4l.element"), 12.0);
  EXPECT_NEAR(extra("r5l"), 0.042, 1e-15);
  EXPECT_NEAR(extra("r5l.time_s"), 0.7e-3, 1e-15);
  EXPECT_EQ(extra("r5l.element"), 21.0);
  EXPECT_NEAR(r.value, 0.042, 1e-15);  // the largest rib peak
  ASSERT_EQ(r.times.size(), 1u);
  EXPECT_NEAR(r.times[0], 0.7e-3, 1e-15);
  EXPECT_EQ(r.unit, "1");
  ASSERT_TRUE(r.rirv.has_value());
  EXPECT_NEAR(*r.rirv, 0.042 / 0.03, 1e-14);
  ASSERT_EQ(r.curves.size(), 2u);  // one envelope per rib
  EXPECT_NEAR(r.curves[0].y[10], 1.5 * (0.005 + std::hypot(0.015, 0.01)), 1e-15);
  EXPECT_NEAR(r.curves[0].y[20], 0.03, 1e-15);  // at the end element 13 leads the rib
  // Bad input named by key.
  EXPECT_EQ(error_of([] { parse_post_config(R"({"criteria": [{"criterion": "rib_strain"}]})", "post.json"); }),
            "post.json: criteria[0].ribs: must be a non-empty list of {\"name\": ..., \"ids\": [element ids]}");
  EXPECT_EQ(error_of([] {
              parse_post_config(R"({"criteria": [{"criterion": "rib_strain", "ribs": [{"name": "a", "ids": ["x"]}]}]})",
                                "post.json");
            }),
            "post.json: criteria[0].ribs[0].ids: must be integers");
  EXPECT_EQ(error_of([] {
              parse_post_config(R"({"criteria": [{"criterion": "rib_strain", "point": "top", "ribs": [{"ids": [1]}]}]})",
                                "post.json");
            }),
            "post.json: criteria[0].point: must be \"max\", \"min\", a point index (integer from 0) or \"inner\", "
            "\"mid\", \"outer\"");
  // A rib strain on the inner surface alone: 0.5 T, r5l's peak 0.014.
  const PostConfig inner = parse_post_config(
      R"({"criteria": [{"criterion": "rib_strain", "point": "inner", "ribs": [{"name": "r5l", "ids": [21]}]}]})",
      "post.json");
  EXPECT_NEAR(evaluate(inner, {{dir, "run"}})[0].value, 0.014, 1e-15);
  const PostConfig missing = parse_post_config(
      R"({"criteria": [{"criterion": "rib_strain", "ribs": [{"name": "r1", "ids": [12, 77]}]}]})", "post.json");
  EXPECT_EQ(error_of([&] { evaluate(missing, {{dir, "run"}}); }),
            fmt::format("criteria[0] (rib_strain).ribs 'r1': run {}: shell element 77 is not in /elout/shell/ids "
                        "(there: 11, 12, 13, 21)",
                        dir.string()));
  fs::remove_all(dir);
}

// /elout/beam: beam 7 (Hughes-Liu, 2 section points: axial stress +-0.1 i GPa, plastic strain 0.001 i at
// point 1) and truss 8 (no points); resultants N = 0.5 i kN, M_s = 2 i kN mm, the rest 0.
TEST(PostElout, BeamResultantsAndSectionPoints) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("hbm_post_elout_beam_{}", getpid());
  fs::remove_all(dir);
  {
    HistoryWriter w(dir, {});
    w.add_elout_beam({7, 8}, {2, 0});
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < kRows; ++i) {
      const std::vector<double> res = {0.5 * i, 0, 0, 2.0 * i, 0, 0, 0.5 * i, 0, 0, 0, 0, 0};
      const std::vector<double> axial = {-0.1 * i, 0.1 * i, nan, nan}, plastic = {0, 0.001 * i, nan, nan};
      w.append_elout_beam({0.1 * i, res.data(), axial.data(), plastic.data()});
    }
    w.finish();
  }
  const RunUnits units;  // mm, ms, kg: force kN -> N, moment kN mm -> N m, stress GPa -> Pa
  auto read = [&](int id, const std::string& q, const std::string& point = "max") {
    return finish_signal(read_run_signal(dir, elout("beam", id, q, "", point), units), 0);
  };
  EXPECT_NEAR(read(7, "axial_force").y[4], 2000.0, 1e-9);  // 0.5 * 4 kN
  EXPECT_EQ(read(7, "axial_force").quantity, Quantity::force);
  EXPECT_NEAR(read(7, "moment_s").y[4], 8.0, 1e-12);       // 8 kN mm = 8 N m
  EXPECT_EQ(read(7, "moment_s").quantity, Quantity::moment);
  EXPECT_EQ(read(7, "torque").y[4], 0.0);
  EXPECT_NEAR(read(8, "axial_force").y[4], 2000.0, 1e-9);
  EXPECT_NEAR(read(7, "axial_stress").y[4], 0.4e9, 1e-3);          // max over the points
  EXPECT_NEAR(read(7, "axial_stress", "min").y[4], -0.4e9, 1e-3);
  EXPECT_NEAR(read(7, "axial_stress", "0").y[4], -0.4e9, 1e-3);
  EXPECT_NEAR(read(7, "plastic_strain").y[20], 0.02, 1e-15);
  EXPECT_EQ(error_of([&] { read(8, "axial_stress"); }),
            "channel.quantity: beam element 8 has no section points (resultant beam or truss): no axial_stress");
  EXPECT_EQ(error_of([&] { read(7, "axial_stress", "2"); }),
            "channel.point: beam element 7 has 2 section points (0 to 1)");
  EXPECT_EQ(error_of([&] { read(7, "moment_s", "min"); }),
            "channel.point: elout beam moment_s is a resultant (no points)");
  EXPECT_EQ(error_of([&] { read(7, "strain"); }),
            "channel.quantity: elout beam has no 'strain' (known: axial_force, shear_force_s, shear_force_t, "
            "moment_s, moment_t, torque, axial_stress, plastic_strain)");
  EXPECT_EQ(error_of([&] { read(9, "axial_force"); }),
            fmt::format("run {}: beam element 9 is not in /elout/beam/ids (there: 7, 8)", dir.string()));
  const fs::path none = write_run("nobeam");
  EXPECT_EQ(error_of([&] { finish_signal(read_run_signal(none, elout("beam", 7, "axial_force", ""), units), 0); }),
            fmt::format("run {}: history.h5 has no /elout/beam (the deck has no *DATABASE_HISTORY_BEAM beams)",
                        none.string()));
  fs::remove_all(none);
  fs::remove_all(dir);
}

// The example of docs/user-guide.md's element-output section parses.
TEST(PostElout, UserGuideEloutExampleParses) {
  std::ifstream in(fs::path(HBM_SOURCE_DIR) / "docs" / "user-guide.md");
  const std::string guide{std::istreambuf_iterator<char>(in), {}};
  const auto section = guide.find("**Element output (`/elout`)");
  ASSERT_NE(section, std::string::npos);
  const auto begin = guide.find("```json\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = guide.find("```", begin + 8);
  const PostConfig c = parse_post_config(guide.substr(begin + 8, end - begin - 8), "user-guide.md");
  ASSERT_EQ(c.criteria.size(), 2u);
  EXPECT_EQ(c.criteria[0].channels.at("signal").run.source, "elout");
  EXPECT_EQ(c.criteria[1].criterion, "rib_strain");
  EXPECT_EQ(c.criteria[1].ribs.size(), 2u);
}

}  // namespace
}  // namespace hbm::post
