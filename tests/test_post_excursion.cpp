// Head excursion (injury_criteria: head_excursion; post/excursion_eval) and the named reference
// points (post/named_points): closed forms on prescribed motion, in a fixed and in a turning
// frame; hbm post's default criteria built from a synthetic history.h5 with named nodes.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "error_of.hpp"
#include "post/cfc_filter.hpp"
#include "post/h5_util.hpp"
#include "post/injury_criteria.hpp"
#include "post/named_points.hpp"
#include "post/post_config.hpp"
#include "post/post_eval.hpp"

namespace hbm::post {
namespace {

namespace fs = std::filesystem;
using test::error_of;
constexpr double kPi = std::numbers::pi;

std::array<double, 9> rot_z(double a) {  // global = Q body, row-major
  return {std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1};
}
Vec3 turn(const std::array<double, 9>& q, const Vec3& v) {
  return {q[0] * v[0] + q[1] * v[1] + q[2] * v[2], q[3] * v[0] + q[4] * v[1] + q[5] * v[2],
          q[6] * v[0] + q[7] * v[1] + q[8] * v[2]};
}

// Relative head motion in the vehicle's axes (mm, t in ms): forward 100 (1 - cos(π t / 60)),
// lateral -25 sin²(π t / 60), vertical -40 (t / 60)²; from p0 = (300, 10, 500).
Vec3 rel(double t) {
  return {300 + 100 * (1 - std::cos(kPi * t / 60)), 10 - 25 * std::pow(std::sin(kPi * t / 60), 2),
          500 - 40 * (t / 60) * (t / 60)};
}

TEST(HeadExcursion, ClosedFormInAFrameThatTurnsWithTheReference) {
  // The reference moves at 2 mm/ms along x and turns about z at 0.01 rad/ms; the head is at
  // r(t) + Q(t) rel(t). In the body frame the excursion is rel(t) - rel(0), whatever r and Q.
  std::vector<double> t;
  std::vector<Vec3> head, ref;
  std::vector<std::array<double, 9>> q;
  for (int i = 0; i <= 600; ++i) {
    const double ti = 0.1 * i;
    t.push_back(ti);
    q.push_back(rot_z(0.01 * ti));
    ref.push_back({2 * ti, 50, 0});
    const Vec3 p = turn(q.back(), rel(ti));
    head.push_back({ref.back()[0] + p[0], ref.back()[1] + p[1], ref.back()[2] + p[2]});
  }
  const ExcursionResult e = head_excursion(t, head, ref, q, ExcursionFrame{});
  // Forward 200 mm at 60 ms (1 - cos reaches 2 at the end); lateral -25 mm at 30 ms; vertical
  // -40 mm at 60 ms; resultant sqrt(200² + 40²) at 60 ms (the lateral part is 0 there and
  // |e|² = f² + l² + v² grows with t: at 30 ms it is 100² + 25² + 10²). Round-off only (1e-9 mm).
  EXPECT_NEAR(e.forward.value, 200, 1e-9);
  EXPECT_DOUBLE_EQ(e.forward.t, 60);
  EXPECT_NEAR(e.lateral.value, -25, 1e-9);
  EXPECT_DOUBLE_EQ(e.lateral.t, 30);
  EXPECT_NEAR(e.vertical.value, -40, 1e-9);
  EXPECT_DOUBLE_EQ(e.vertical.t, 60);
  EXPECT_NEAR(e.resultant.value, std::sqrt(200.0 * 200 + 40 * 40), 1e-9);
  EXPECT_NEAR(e.series[0][300], 100, 1e-9);
  // A rear-facing frame (forward = -x, lateral = -y, vertical = z): the head moves rearward in it,
  // so no forward excursion (0, at t0); the lateral peak changes sign.
  const ExcursionResult r = head_excursion(t, head, ref, q, ExcursionFrame{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}});
  EXPECT_EQ(r.forward.value, 0);
  EXPECT_EQ(r.forward.t, 0);
  EXPECT_NEAR(r.lateral.value, 25, 1e-9);
  // Without the rotation (a fixed frame) the same motion is not rel(t) - rel(0): the turn shows up.
  const ExcursionResult fixed = head_excursion(t, head, ref, {}, ExcursionFrame{});
  const Vec3 p60 = turn(rot_z(0.6), rel(60));
  EXPECT_NEAR(fixed.series[0].back(), p60[0] - rel(0)[0], 1e-9);
  // Frames that are not orthogonal, and mismatched lengths, are refused by name.
  EXPECT_EQ(error_of([&] {
              checked_excursion_frame({{1, 0, 0}, {1, 1, 0}, {0, 0, 1}});
            }),
            "head excursion: the forward and lateral axes are not orthogonal (cosine 0.707107)");
  EXPECT_EQ(error_of([&] {
              checked_excursion_frame({{0, 0, 0}, {0, 1, 0}, {0, 0, 1}});
            }),
            "head excursion: the forward axis is the zero vector");
  EXPECT_NE(error_of([&] { head_excursion(t, head, std::span(ref).first(3), {}, {}); }).find("reference has 3"),
            std::string::npos);
}

// --- A synthetic run: history.h5 written by hand (deck units mm, ms, kg) ---------------------

struct Node {
  int id;
  std::string heading;
  std::function<Vec3(double)> x;  ///< coordinates (mm)
  std::function<Vec3(double)> a;  ///< acceleration (mm/ms²)
};

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hbm_post_exc_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// /nodout every dt_ms up to end_ms; /rbdout (body 7: position, rotation) every rb_dt_ms when given.
void write_run(const fs::path& dir, const std::vector<Node>& nodes, double dt_ms, double end_ms, bool names = true,
               std::function<Vec3(double)> rb_pos = nullptr,
               std::function<std::array<double, 9>(double)> rb_rot = nullptr, double rb_dt_ms = 0) {
  h5::Hid f = h5::create_file(dir / "history.h5");
  std::vector<double> t;
  for (int i = 0; i * dt_ms <= end_ms + 1e-9; ++i) t.push_back(i * dt_ms);
  h5::Hid g = h5::create_group(f.get(), "nodout", dir);
  const hsize_t n = t.size(), m = nodes.size();
  std::vector<int> ids;
  std::vector<std::string> headings;
  for (const Node& nd : nodes) ids.push_back(nd.id), headings.push_back(nd.heading);
  h5::write_dataset(g.get(), "time", h5::f64(), std::vector<hsize_t>{n}, t.data(), dir);
  h5::write_dataset(g.get(), "ids", h5::i32(), std::vector<hsize_t>{m}, ids.data(), dir);
  if (names) h5::set_attribute(g.get(), "names", headings, dir);
  auto field = [&](const char* name, bool accel) {
    std::vector<double> v;
    for (double ti : t)
      for (const Node& nd : nodes) {
        const Vec3 x = accel ? (nd.a ? nd.a(ti) : Vec3{0, 0, 0}) : nd.x(ti);
        v.insert(v.end(), x.begin(), x.end());
      }
    h5::write_dataset(g.get(), name, h5::f64(), std::vector<hsize_t>{n, m, 3}, v.data(), dir);
  };
  field("coordinates", false);
  field("acceleration", true);
  if (rb_pos) {
    std::vector<double> tr, pos, rot;
    for (int i = 0; i * rb_dt_ms <= end_ms + 1e-9; ++i) {
      const double ti = i * rb_dt_ms;
      tr.push_back(ti);
      const Vec3 p = rb_pos(ti);
      const auto q = rb_rot(ti);
      pos.insert(pos.end(), p.begin(), p.end());
      rot.insert(rot.end(), q.begin(), q.end());
    }
    h5::Hid r = h5::create_group(f.get(), "rbdout", dir);
    const hsize_t nr = tr.size();
    const int body = 7;
    h5::write_dataset(r.get(), "time", h5::f64(), std::vector<hsize_t>{nr}, tr.data(), dir);
    h5::write_dataset(r.get(), "ids", h5::i32(), std::vector<hsize_t>{1}, &body, dir);
    h5::write_dataset(r.get(), "position", h5::f64(), std::vector<hsize_t>{nr, 1, 3}, pos.data(), dir);
    h5::write_dataset(r.get(), "rotation", h5::f64(), std::vector<hsize_t>{nr, 1, 3, 3}, rot.data(), dir);
  }
}

const CriterionResult& find(const std::vector<CriterionResult>& r, const std::string& name) {
  for (const auto& x : r)
    if (x.name == name) return x;
  throw std::runtime_error("no result " + name);
}
double extra(const CriterionResult& r, const std::string& key) {
  for (const auto& [k, v] : r.extra)
    if (k == key) return v;
  throw std::runtime_error("no extra " + key);
}

TEST(PostExcursion, ConfigCriterionInTheReferenceBodysTurningFrame) {
  // The reference is rigid body 7 moving at 2 mm/ms along x and turning about z at 0.01 rad/ms;
  // the head node is at r(t) + Q(t) rel(t). /rbdout is written every 0.1 ms, /nodout every 0.05 ms,
  // so the reference is interpolated onto the head's axis: exact for the linear r(t); Q's entries
  // (cos, sin of 0.01 t) interpolated linearly are off by at most (0.01)² (0.05)²/8 = 3e-8 of
  // |rel| ≈ 600 mm, 2e-5 mm; so 1e-4 mm.
  const fs::path dir = temp_dir("turning");
  auto pos = [](double t) { return Vec3{2 * t, 50, 0}; };
  auto rot = [](double t) { return rot_z(0.01 * t); };
  write_run(dir,
            {{11, "",
              [&](double t) {
                const Vec3 p = turn(rot(t), rel(t));
                return Vec3{pos(t)[0] + p[0], pos(t)[1] + p[1], pos(t)[2] + p[2]};
              },
              nullptr}},
            0.05, 60, false, pos, rot, 0.1);
  const std::string json = R"({"criteria": [
    {"name": "exc", "criterion": "head_excursion", "channels": {"head": {"source": "node", "id": 11},
     "reference": {"source": "rigid_body", "id": 7}}, "frame_from_reference": true},
    {"name": "exc_lat", "criterion": "head_excursion", "component": "lateral", "unit": "m",
     "channels": {"head": {"source": "node", "id": 11}, "reference": {"source": "rigid_body", "id": 7}},
     "frame_from_reference": true, "irv": {"table": "3yo", "key": "head_excursion"}},
    {"name": "exc_fixed", "criterion": "head_excursion", "frame": {"forward": [-1, 0, 0], "lateral": [0, -1, 0]},
     "channels": {"head": {"source": "node", "id": 11}, "reference": {"source": "rigid_body", "id": 7}}}]})";
  const auto r = evaluate(parse_post_config(json, dir / "post.json"), {{dir, "synthetic"}});
  ASSERT_EQ(r.size(), 3u);
  const CriterionResult& e = find(r, "exc");
  EXPECT_EQ(e.unit, "mm");
  EXPECT_NEAR(e.value, 200, 1e-4);
  EXPECT_NEAR(e.times[0], 0.060, 1e-12);
  EXPECT_NEAR(extra(e, "lateral"), -25, 1e-4);
  EXPECT_NEAR(extra(e, "t_lateral"), 0.030, 1e-12);
  EXPECT_NEAR(extra(e, "vertical"), -40, 1e-4);
  EXPECT_NEAR(extra(e, "resultant"), std::sqrt(200.0 * 200 + 40 * 40), 1e-4);
  EXPECT_EQ(e.curves.size(), 4u);
  const CriterionResult& l = find(r, "exc_lat");
  EXPECT_EQ(l.unit, "m");
  EXPECT_NEAR(l.value, -0.025, 1e-7);
  EXPECT_NEAR(*l.rirv, -0.025 / 0.55, 1e-7);
  // A fixed rear-facing frame: forward = -x global; the head's relative position turns by 0.6 rad
  // and moves: e_f(t) = -(Q(t) rel(t) - rel(0))_x, largest over t (hand loop over the output times).
  double best = 0;
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.05 * i;
    best = std::max(best, -(turn(rot(t), rel(t))[0] - rel(0)[0]));
  }
  EXPECT_NEAR(find(r, "exc_fixed").value, best, 1e-4);
  std::printf("measured: turning frame forward %.9f mm (200), lateral %.9f (-25), vertical %.9f (-40); fixed "
              "rear-facing %.9f (hand %.9f)\n",
              e.value, extra(e, "lateral"), extra(e, "vertical"), find(r, "exc_fixed").value, best);
  // Bad input named by key.
  EXPECT_EQ(error_of([&] {
              parse_post_config(
                  R"({"criteria": [{"criterion": "head_excursion", "channels": {"head": {"source": "node", "id": 11},
                "reference": {"source": "node", "id": 12}}, "frame_from_reference": true}]})",
                  "p.json");
            }),
            "p.json: criteria[0].frame_from_reference: needs a rigid_body reference (its /rbdout rotation)");
  EXPECT_EQ(
      error_of([&] {
        parse_post_config(
            R"({"criteria": [{"criterion": "head_excursion", "channels": {"head": {"source": "contact", "id": 1}}}]})",
            "p.json");
      }),
      "p.json: criteria[0].channels.head.source: head_excursion takes a node or a rigid_body");
  EXPECT_EQ(
      error_of([&] {
        parse_post_config(
            R"({"criteria": [{"criterion": "head_excursion", "frame": {"forward": [1, 0, 0], "lateral": [1, 0, 0]},
                "channels": {"head": {"source": "node", "id": 1}}}]})",
            "p.json");
      }),
      "p.json: criteria[0].frame: head excursion: the forward and lateral axes are not orthogonal (cosine 1)");
  fs::remove_all(dir);
}

// Half-sine HIC for a window of width w centred on the pulse (test_post_criteria.cpp derivation):
// HIC(w) = w^-1.5 (2AT/π)^2.5 sin^2.5(π w / 2T), a in g, times in s.
double half_sine_hic(double A, double T, double w) {
  return std::pow(w, -1.5) * std::pow(2 * A * T / kPi, 2.5) * std::pow(std::sin(kPi * w / (2 * T)), 2.5);
}

// THOR-like Rmax (criterion rmax): two chest points moving relative to a spine rigid body that
// travels and turns (as above); in the body's frame point "upper" moves 30 (t / 60) mm back and
// point "lower" 40 sin(pi t / 60) mm sideways, so Rmax = 40 mm at 30 ms, from "lower". Tolerance
// as above (the rotation interpolated entry by entry between /rbdout rows: 2e-5 mm of 100 mm).
TEST(PostExcursion, RmaxIsTheLargestChestPointDisplacementInTheSpineFrame) {
  const fs::path dir = temp_dir("rmax");
  auto pos = [](double t) { return Vec3{2 * t, 50, 0}; };
  auto rot = [](double t) { return rot_z(0.01 * t); };
  auto upper = [](double t) { return Vec3{100 - 30 * (t / 60), 20, 0}; };
  auto lower = [](double t) { return Vec3{100, -20 - 40 * std::sin(kPi * t / 60), 10}; };
  auto world = [&](std::function<Vec3(double)> rel_of) {
    return [=](double t) {
      const Vec3 p = turn(rot(t), rel_of(t));
      return Vec3{pos(t)[0] + p[0], pos(t)[1] + p[1], pos(t)[2] + p[2]};
    };
  };
  write_run(dir, {{21, "", world(upper), nullptr}, {22, "", world(lower), nullptr}}, 0.05, 60, false, pos, rot, 0.1);
  const std::string json = R"({"criteria": [
    {"name": "rmax", "criterion": "rmax", "frame_from_reference": true,
     "channels": {"reference": {"source": "rigid_body", "id": 7}, "upper": {"source": "node", "id": 21},
                  "lower": {"source": "node", "id": 22}}}]})";
  const auto r = evaluate(parse_post_config(json, dir / "post.json"), {{dir, "synthetic"}});
  ASSERT_EQ(r.size(), 1u);
  const CriterionResult& m = r[0];
  std::printf("measured: Rmax %.9f mm at %.6f s (40 at 0.030); upper %.9f (30), lower %.9f (40)\n", m.value, m.times[0],
              extra(m, "upper"), extra(m, "lower"));
  EXPECT_EQ(m.unit, "mm");
  EXPECT_NEAR(m.value, 40, 1e-4);
  EXPECT_NEAR(m.times[0], 0.030, 1e-12);
  EXPECT_NEAR(extra(m, "upper"), 30, 1e-4);
  EXPECT_NEAR(extra(m, "t_upper"), 0.060, 1e-12);
  EXPECT_NEAR(extra(m, "lower"), 40, 1e-4);
  EXPECT_EQ(m.curves.size(), 2u);
  // Bad input named by key.
  EXPECT_EQ(error_of([&] {
              parse_post_config(R"({"criteria": [{"criterion": "rmax", "channels": {"reference": {"source": "node", "id": 1}}}]})",
                                "p.json");
            }),
            "p.json: criteria[0].channels: rmax needs one or more chest points besides the reference");
  EXPECT_EQ(error_of([&] {
              parse_post_config(R"({"criteria": [{"criterion": "rmax", "component": "forward",
                "channels": {"reference": {"source": "node", "id": 1}, "p": {"source": "node", "id": 2}}}]})",
                                "p.json");
            }),
            "p.json: criteria[0].component: rmax is the resultant (leave component out)");
  EXPECT_EQ(error_of([&] {
              parse_post_config(R"({"criteria": [{"criterion": "rmax", "channels": {"p": {"source": "node", "id": 2}}}]})",
                                "p.json");
            }),
            "p.json: criteria[0].channels.reference: missing");
  fs::remove_all(dir);
}

TEST(PostNamedPoints, DefaultCriteriaFromTheNamedNodesOfARun) {
  const fs::path dir = temp_dir("named");
  constexpr double g = 9.80665e-3;  // mm/ms²
  // H_POINT moves with the sled, x = 2 t + 0.05 t² (mm, ms); HEAD_CG = H_POINT + rel(t); its
  // acceleration is a half sine of 50 g over 5..35 ms along x (written on its own: the criteria
  // read each dataset apart). T1 = H_POINT + (50 (t/60)², 0, 400), 10 g vertical. STERNUM_MID and
  // SPINE_MID 100 mm apart along x closing by D/2 (1 - cos(π t / 25)), D = 30 mm.
  auto hp = [](double t) { return Vec3{2 * t + 0.05 * t * t, 0, 100}; };
  std::vector<Node> nodes{
      {101, "HEAD_CG head centre of gravity",
       [&](double t) {
         const Vec3 a = hp(t), b = rel(t);
         return Vec3{a[0] + b[0], a[1] + b[1], a[2] + b[2]};
       },
       [&](double t) {
         return Vec3{t >= 5 && t <= 35 ? 50 * g * std::sin(kPi * (t - 5) / 30) : 0.0, 0, 0};
       }},
      {102, "h_point", hp, nullptr},
      {103, "STERNUM_MID, mid sternum",
       [](double t) {
         return Vec3{100 - 15 * (1 - std::cos(kPi * t / 25)), 0, 300};
       },
       nullptr},
      {104, "SPINE_MID",
       [](double) {
         return Vec3{0, 0, 300};
       },
       nullptr},
      {105, "T1",
       [&](double t) {
         return Vec3{hp(t)[0] + 50 * (t / 60) * (t / 60), 0, 500};
       },
       [&](double) {
         return Vec3{0, 0, 10 * g};
       }},
      {106, "",
       [](double) {
         return Vec3{0, 0, 0};
       },
       [&](double) {
         return Vec3{0, 3 * g, 0};
       }},
  };
  write_run(dir, nodes, 0.05, 60);  // 20 kHz: CFC 1000 needs 10 kHz
  const auto names = run_named_nodes(dir);
  EXPECT_EQ(names.size(), 5u);
  EXPECT_EQ(names.at("H_POINT"), 102);  // first word, upper case
  EXPECT_EQ(names.at("STERNUM_MID"), 103);
  const PostConfig cfg = default_post_config(dir);
  std::vector<std::string> got;
  for (const auto& c : cfg.criteria) got.push_back(c.name);
  EXPECT_EQ(got, (std::vector<std::string>{"head_accel", "head_hic15", "head_hic36", "head_clip3ms", "head_excursion",
                                           "t1_excursion", "t1_accel", "chest_deflection_mid", "h_point_accel",
                                           "sternum_mid_accel", "spine_mid_accel", "node_106_accel"}));
  EXPECT_EQ(cfg.criteria[0].cfc, 1000);
  EXPECT_EQ(cfg.criteria[6].cfc, 180);
  const auto r = evaluate(cfg, {{dir, "named"}});
  // Head: the half sine (A = 50 g, T = 30 ms). CFC 1000 passes its 16.7 Hz with a gain 1 - 4e-9;
  // the kinks at 5 and 35 ms are smoothed over ~0.2 ms, where a < 2 g. Peak: the sample at 20 ms,
  // 1e-3 g. HIC: 1e-3 relative as in test_cli_post.cpp (trapezoid rule 2e-5, the kinks).
  const double A = 50, T = 0.030;
  EXPECT_NEAR(find(r, "head_accel").value, A, 1e-3);
  EXPECT_NEAR(find(r, "head_hic15").value / half_sine_hic(A, T, 0.015) - 1, 0, 1e-3);
  double x = 1.0;  // HIC36: the free optimum Δ* = 2T x/π with x cot x = 0.6 (Newton)
  for (int i = 0; i < 50; ++i) x -= (x / std::tan(x) - 0.6) / (1 / std::tan(x) - x / (std::sin(x) * std::sin(x)));
  EXPECT_NEAR(find(r, "head_hic36").value / half_sine_hic(A, T, 2 * T * x / kPi) - 1, 0, 1e-3);
  EXPECT_NEAR(find(r, "head_clip3ms").value, A * std::sin(kPi * (T - 0.003) / 2 / T), 1e-3);  // as the peak
  // Head excursion relative to H_POINT, global axes: rel(t) - rel(0) exactly (no filter, same axis).
  const CriterionResult& he = find(r, "head_excursion");
  EXPECT_NEAR(he.value, 200, 1e-9);
  EXPECT_NEAR(extra(he, "lateral"), -25, 1e-9);
  EXPECT_NEAR(extra(he, "vertical"), -40, 1e-9);
  EXPECT_NEAR(find(r, "t1_excursion").value, 50, 1e-9);
  EXPECT_NEAR(find(r, "t1_accel").value, 10, 1e-9);  // a constant passes the filter (reflected padding)
  // Chest: D = 30 mm at 25 ms; CFC 180 passes the 20 Hz cosine with the gain cfc_gain (the
  // phaseless filter's response), so D (1 - gain) bounds the loss, plus 1e-6 mm round-off.
  const double loss = 30 * (1 - cfc_gain(180, 5e-5, 20.0));
  const CriterionResult& cd = find(r, "chest_deflection_mid");
  EXPECT_NEAR(cd.value, 30, loss + 1e-6);
  EXPECT_NEAR(cd.times[0], 0.025, 5e-5);  // one output step
  EXPECT_NEAR(find(r, "node_106_accel").value, 3, 1e-9);
  std::printf(
      "measured: head %.6f g, HIC15 %.5f (closed %.5f), HIC36 %.5f (closed %.5f), chest %.6f mm (loss bound %.2g)\n",
      find(r, "head_accel").value, find(r, "head_hic15").value, half_sine_hic(A, T, 0.015), find(r, "head_hic36").value,
      half_sine_hic(A, T, 2 * T * x / kPi), cd.value, loss);
  // A run without names keeps the plain defaults.
  const fs::path plain = temp_dir("plain");
  write_run(plain, nodes, 0.05, 60, false);
  const PostConfig p = default_post_config(plain);
  ASSERT_EQ(p.criteria.size(), 6u);
  EXPECT_EQ(p.criteria[0].name, "node_101_accel");
  // A coarse /nodout (1 ms, 1 kHz) allows neither CFC 1000 nor 180: those criteria are unfiltered and say so.
  const fs::path coarse = temp_dir("coarse");
  write_run(coarse, nodes, 1.0, 60);
  const PostConfig c = default_post_config(coarse);
  EXPECT_EQ(c.criteria[0].name, "head_accel_unfiltered");
  EXPECT_EQ(c.criteria[0].cfc, 0);
  // Names outside the contract label the plain peaks; a second node of one name adds its id
  // (examples/default.k names two nodes "tissue ...").
  const fs::path twice = temp_dir("twice");
  write_run(twice,
            {{1, "tissue top",
              [](double) {
                return Vec3{0, 0, 0};
              },
              nullptr},
             {2, "Tissue mid",
              [](double) {
                return Vec3{0, 0, 0};
              },
              nullptr}},
            0.05, 1);
  const PostConfig tw = default_post_config(twice);
  ASSERT_EQ(tw.criteria.size(), 2u);
  EXPECT_EQ(tw.criteria[0].name, "tissue_accel");
  EXPECT_EQ(tw.criteria[1].name, "tissue_2_accel");
  fs::remove_all(dir), fs::remove_all(plain), fs::remove_all(coarse), fs::remove_all(twice);
}

}  // namespace
}  // namespace hbm::post
