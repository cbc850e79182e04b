// *DATABASE_CROSS_SECTION_PLANE / _SET (solver/cross_sections.hpp): section
// forces and moments of settled cantilevers against their statics (the
// resultant of the loads on the positive side, about the section centroid),
// RADIUS / rectangle / PSID limits on two separate bars, a SET equal to its
// PLANE, bitwise-unchanged runs, and history.h5 /secforc.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "h5_read.hpp"
#include "solver/cross_sections.hpp"
#include "solver/simulation.hpp"
#include "solver_test_models.hpp"

namespace hbm {
namespace {

using test::nodes_where;

constexpr double kL = 0.08, kW = 0.02;  // bar 8 x 2 x 2 elements of 10 mm, shell strip 8 x 2
constexpr double kRho = 1000.0, kE = 1e6, kNu = 0.3;
// First cantilever bending mode of both models: 1.875^2 sqrt(E I / (rho A L^4)) = 100 rad/s.
constexpr double kOmegaBend = 100.0;
constexpr double kRamp = 0.05;

CrossSection plane_x(int id, double x, std::array<double, 3> point = {0, 0, 0}) {
  CrossSection cs;
  cs.id = id;
  cs.point = point;
  cs.point[0] = x;
  cs.normal = {1, 0, 0};
  return cs;
}

// Ramp to a constant load over kRamp, mass damping critical for the first
// bending mode (the axial mode, 621 rad/s, gets zeta = 0.16): after 0.2 s the
// residual motion is below e^-15 (1 + 15) ~ 5e-6 of the static response.
void settle(Model& m, const std::vector<int>& loaded, int dof, double total) {
  const int c = test::add_curve(m, {0.0, kRamp, 1e9}, {0.0, 1.0, 1.0});
  for (int n : loaded) m.nodal_loads.push_back({n, dof, c, total / static_cast<double>(loaded.size()), {}});
  MassDamping d;
  d.value = 2.0 * kOmegaBend;
  m.damping.push_back(d);
  m.control.end_time = kRamp + 0.2;
}

Model bar() {
  Model m = test::box_model(8, 2, 2, kL, kW, kW, test::elastic(kRho, kE, kNu), 2);  // ELFORM 2: no hourglass modes
  test::fix(m, nodes_where(m, [](double x, double, double) { return x < 1e-9; }), kDofX | kDofY | kDofZ);
  return m;
}

// ELFORM 16 (fully integrated) for the settled strip: with ELFORM 2 its in-plane bending
// runs through the soft one-point hourglass mode (about 30 rad/s, overdamped here), which
// has not settled by the end (3e-4 of P left at 0.25 s).
Model strip(int elform = 16) {
  Model m = test::shell_grid(8, 2, kL, kW, 0.002, elform, 2, test::elastic(kRho, kE, kNu), "*MAT_ELASTIC");
  test::fix(m, nodes_where(m, [](double x, double, double) { return x < 1e-9; }), 63);  // clamped, rotations too
  return m;
}

void run(Simulation& sim) {
  while (!sim.finished()) sim.step();
}

// The moment about c of loads F_i at nodes n_i, at the current coordinates: the statics of
// the deformed body (the eccentric load bends the bar, and the lever arm y or z of the load
// relative to the section nodes' centroid changes by about 1e-4 of itself).
std::array<double, 3> load_moment(const Simulation& sim, const std::vector<int>& nodes, std::array<double, 3> F,
                                  const double* c) {
  std::array<double, 3> M{0, 0, 0};
  for (int n : nodes) {
    const double* x = &sim.coordinates()[3 * static_cast<std::size_t>(n)];
    const double r[3] = {x[0] - c[0], x[1] - c[1], x[2] - c[2]};
    M[0] += r[1] * F[2] - r[2] * F[1];
    M[1] += r[2] * F[0] - r[0] * F[2];
    M[2] += r[0] * F[1] - r[1] * F[0];
  }
  return M;
}

// Load P on the top edge (z = W) of the end face: F = (P, 0, 0) and, about the
// centroid of the section nodes (x = 0.05, axis y = z = W/2), M = (0, P W/2, 0)
// in the undeformed configuration, load_moment() in the deformed one.
TEST(CrossSections, HexBarOffsetEndLoad) {
  Model m = bar();
  const double P = 1e-4;  // strain 2.5e-7 axially; the eccentricity bends the bar (load_moment)
  const auto loaded = nodes_where(m, [](double x, double, double z) { return x > kL - 1e-9 && z > kW - 1e-9; });
  settle(m, loaded, 1, P);
  m.output.cross_sections = {plane_x(7, 0.045)};
  Simulation sim(m);
  const CrossSections& cs = sim.cross_sections();
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs.num_elements(0), 4u);  // the 2 x 2 elements between x = 0.04 and 0.05
  EXPECT_EQ(cs.nodes(0).size(), 9u);  // their nodes at x = 0.05
  run(sim);
  const auto& F = cs.force();
  const auto& M = cs.moment();
  const auto& c = cs.centroid();
  std::printf("hex bar: F = (%.9g, %.3g, %.3g) / P, M = (%.3g, %.9g, %.3g) / (P W/2), c = (%.6g, %.6g, %.6g)\n",
              F[0] / P, F[1] / P, F[2] / P, M[0] / (P * kW / 2), M[1] / (P * kW / 2), M[2] / (P * kW / 2), c[0], c[1],
              c[2]);
  EXPECT_DOUBLE_EQ(cs.time(), sim.time());
  // 1e-5: the residual motion after settling (< 1e-5 of the static values).
  EXPECT_NEAR(F[0], P, 1e-5 * P);
  EXPECT_NEAR(F[1], 0.0, 1e-5 * P);
  EXPECT_NEAR(F[2], 0.0, 1e-5 * P);
  const double M0 = P * kW / 2;
  const auto Ms = load_moment(sim, loaded, {P / 3, 0, 0}, c.data());
  std::printf("hex bar: M_y / statics of the deformed bar = %.9g, / (P W/2) = %.9g\n", M[1] / Ms[1], Ms[1] / M0);
  EXPECT_NEAR(Ms[1], M0, 1e-3 * M0);  // the deformed lever arm, within 1e-3 of the undeformed one
  // 1e-5: the residual motion after settling (< 1e-5 of the static values).
  EXPECT_NEAR(M[0], Ms[0], 1e-5 * M0);
  EXPECT_NEAR(M[1], Ms[1], 1e-5 * M0);
  EXPECT_NEAR(M[2], Ms[2], 1e-5 * M0);
  EXPECT_NEAR(c[0], 0.05, 1e-6);
  EXPECT_NEAR(c[1], kW / 2, 1e-6);
  EXPECT_NEAR(c[2], kW / 2, 1e-6);
}

// In-plane load P at the corner (x = L, y = W) of a clamped shell strip:
// F = (P, 0, 0), M = (0, 0, -P W/2) about the section nodes' centroid (y = W/2);
// the SET section (NSID: the 3 nodes at x = 0.05, SSID: the 2 shells before them)
// is the same sum.
TEST(CrossSections, ShellStripCornerLoadPlaneAndSet) {
  Model m = strip();
  const double P = 1e-4;
  const auto loaded = nodes_where(m, [](double x, double y, double) { return x > kL - 1e-9 && y > kW - 1e-9; });
  settle(m, loaded, 1, P);
  CrossSection set;
  set.id = 2;
  set.plane = false;
  set.nodes = nodes_where(m, [](double x, double, double) { return std::abs(x - 0.05) < 1e-9; });
  set.shells = {4, 8 + 4};  // element (i = 4, j = 0) and (i = 4, j = 1)
  m.output.cross_sections = {plane_x(1, 0.045), set};
  Simulation sim(m);
  const CrossSections& cs = sim.cross_sections();
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs.num_elements(0), 2u);  // the shells between x = 0.04 and 0.05
  EXPECT_EQ(cs.nodes(0).size(), 3u);
  EXPECT_EQ(cs.num_elements(1), 2u);
  run(sim);
  const auto& F = cs.force();
  const auto& M = cs.moment();
  const double M0 = P * kW / 2;
  std::printf("shell strip: F = (%.9g, %.3g, %.3g) / P, M = (%.3g, %.3g, %.9g) / (P W/2)\n", F[0] / P, F[1] / P,
              F[2] / P, M[0] / M0, M[1] / M0, M[2] / M0);
  // As the hex bar: 1e-5, the residual motion after settling.
  EXPECT_NEAR(F[0], P, 1e-5 * P);
  EXPECT_NEAR(F[1], 0.0, 1e-5 * P);
  EXPECT_NEAR(F[2], 0.0, 1e-5 * P);
  const auto Ms = load_moment(sim, loaded, {P, 0, 0}, cs.centroid().data());
  std::printf("shell strip: M_z / statics of the deformed strip = %.9g, / (-P W/2) = %.9g\n", M[2] / Ms[2], -Ms[2] / M0);
  EXPECT_NEAR(Ms[2], -M0, 1e-3 * M0);  // the deformed lever arm, within 1e-3 of the undeformed one
  // 1e-5: the residual motion after settling.
  EXPECT_NEAR(M[0], Ms[0], 1e-5 * M0);
  EXPECT_NEAR(M[1], Ms[1], 1e-5 * M0);
  EXPECT_NEAR(M[2], Ms[2], 1e-5 * M0);
  // The same elements and nodes: equal up to the summation order.
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(F[3 + k], F[k], 1e-12 * P);
    EXPECT_NEAR(M[3 + k], M[k], 1e-12 * M0);
  }
}

// A Hughes-Liu cantilever (10 elements of 10 mm, 4 x 2 mm steel, kg-mm-ms) with a tip
// load P along z, cut at x = 55: F = (0, 0, P) and, about the section node (x = 60),
// M = (x_tip - c) x F = (0, -P (L - 60), 0): the element's nodal moment on that node
// carries the bending moment (its force alone gives no moment about the node).
TEST(CrossSections, BeamCantileverTipLoad) {
  constexpr double L = 100.0, P = 1e-5, E = 210.0, rho = 7.85e-6;
  Model m;
  m.files = {"<test>"};
  for (int i = 0; i <= 10; ++i) test::add_node(m, L * i / 10, 0, 0);
  SectionBeam sec;
  sec.id = 1;
  sec.elform = 1;
  sec.qr = 2;
  sec.ts1 = sec.ts2 = 4.0;
  sec.tt1 = sec.tt2 = 2.0;
  sec.shrf = 5.0 / 6.0;
  m.beam_sections.push_back(sec);
  test::add_part(m, SectionKind::beam, 0, test::add_material(m, "*MAT_ELASTIC", test::elastic(rho, E, 0.3)));
  for (int i = 0; i < 10; ++i) {
    m.beams.id.push_back(i + 1);
    m.beams.part_index.push_back(0);
    m.beams.nodes.push_back({i, i + 1, -1});
    m.beams.loc.push_back({});
  }
  test::fix(m, {0}, 63);
  const int c = test::add_curve(m, {0.0, 1e9}, {1.0, 1.0});
  m.nodal_loads.push_back({10, 3, c, P, {}});
  // Settled as the beam tests' static tip load (tests/test_solver_beam.cpp): damping 2 w1,
  // 12 periods of the first bending mode (about z: I = 4 * 2^3 / 12), residual below 1e-4.
  const double I = 4.0 * 8.0 / 12.0, w1 = 1.875104 * 1.875104 * std::sqrt(E * I / (rho * 8.0 * L * L * L * L));
  MassDamping d;
  d.value = 2.0 * w1;
  m.damping.push_back(d);
  m.control.end_time = 12 * 2 * M_PI / w1;
  m.output.cross_sections = {plane_x(1, 55.0)};
  Simulation sim(m);
  const CrossSections& cs = sim.cross_sections();
  EXPECT_EQ(cs.num_elements(0), 1u);
  EXPECT_EQ(cs.nodes(0), std::vector<int>{6});
  run(sim);
  const auto& F = cs.force();
  const auto& M = cs.moment();
  const auto Ms = load_moment(sim, {10}, {0, 0, P}, cs.centroid().data());
  std::printf("beam: F = (%.3g, %.3g, %.9g) / P, M = (%.3g, %.9g, %.3g) / (P (L - 60)); statics of the deformed beam %.9g\n",
              F[0] / P, F[1] / P, F[2] / P, M[0] / (P * 40), M[1] / (P * 40), M[2] / (P * 40), Ms[1] / (P * 40));
  // 1e-3: the residual vibration (< 1e-4 of the static response, as in the beam tests) with a margin.
  EXPECT_NEAR(F[0], 0.0, 1e-3 * P);
  EXPECT_NEAR(F[1], 0.0, 1e-3 * P);
  EXPECT_NEAR(F[2], P, 1e-3 * P);
  EXPECT_NEAR(M[0], 0.0, 1e-3 * P * 40);
  EXPECT_NEAR(M[1], Ms[1], 1e-3 * P * 40);
  EXPECT_NEAR(M[2], 0.0, 1e-3 * P * 40);
  EXPECT_NEAR(Ms[1], -P * 40, 1e-6 * P * 40);  // tip deflection 6e-5 of L: the arm along x changes by less
}

// Two separate bars (A: y in [0, W], part 1; B: y in [2W, 3W], part 2), axial
// end loads P and 3P. Plane x = 0.045 through both: 4P; RADIUS 1.5 W about A's
// axis: P (B's element centres are 2.5 W away); PSID = B: 3P; the rectangle
// LENL x LENM = 2W x 2W from (0.045, 1.5 W, -W/2) with L along y (M = N x L = z): 3P.
TEST(CrossSections, RadiusRectangleAndPartSetLimitTheSection) {
  Model m = bar();
  const int b = test::append_box(m, 8, 2, 2, {0.0, 2 * kW, 0.0}, {kL, kW, kW}, kRho, kE, kNu);
  m.spcs.clear();
  test::fix(m, nodes_where(m, [](double x, double, double) { return x < 1e-9; }), kDofX | kDofY | kDofZ);
  const double P = 1e-4;
  settle(m, nodes_where(m, [](double x, double y, double) { return x > kL - 1e-9 && y < 1.5 * kW; }), 1, P);
  const auto endB = nodes_where(m, [](double x, double y, double) { return x > kL - 1e-9 && y > 1.5 * kW; });
  for (int n : endB) m.nodal_loads.push_back({n, 1, 0, 3 * P / static_cast<double>(endB.size()), {}});
  CrossSection all = plane_x(1, 0.045);
  CrossSection circle = plane_x(2, 0.045, {0, kW / 2, kW / 2});
  circle.radius = 1.5 * kW;
  CrossSection part = plane_x(3, 0.045);
  part.parts = {b};
  CrossSection rect = plane_x(4, 0.045, {0, 1.5 * kW, -kW / 2});
  rect.edge = {0, 1, 0};
  rect.lenl = rect.lenm = 2 * kW;
  m.output.cross_sections = {all, circle, part, rect};
  Simulation sim(m);
  const CrossSections& cs = sim.cross_sections();
  EXPECT_EQ(cs.num_elements(0), 8u);
  EXPECT_EQ(cs.num_elements(1), 4u);
  EXPECT_EQ(cs.num_elements(2), 4u);
  EXPECT_EQ(cs.num_elements(3), 4u);
  run(sim);
  const auto& F = cs.force();
  std::printf("two bars: F_x / P = %.9g (all), %.9g (radius), %.9g (PSID), %.9g (rectangle)\n", F[0] / P, F[3] / P,
              F[6] / P, F[9] / P);
  // As the hex bar: 1e-5, the residual motion after settling.
  EXPECT_NEAR(F[0], 4 * P, 4e-5 * P);
  EXPECT_NEAR(F[3], P, 1e-5 * P);
  EXPECT_NEAR(F[6], 3 * P, 3e-5 * P);
  EXPECT_NEAR(F[9], 3 * P, 3e-5 * P);
}

// Recording the section forces changes nothing: the section elements run one at a
// time into a scratch array added in the same order, so the motion of the hexahedra is
// bitwise the same.
TEST(CrossSections, RunIsBitwiseUnchanged) {
  auto final_state = [](Model m, bool with) {
    m.control.end_cycle = 300;
    if (with) m.output.cross_sections = {plane_x(1, 0.045), plane_x(2, 0.015)};
    Simulation sim(m);
    run(sim);
    return sim.coordinates();
  };
  Model hexes = bar();
  settle(hexes, nodes_where(hexes, [](double x, double, double z) { return x > kL - 1e-9 && z > kW - 1e-9; }), 1, 1.0);
  EXPECT_EQ(final_state(hexes, false), final_state(hexes, true));
  // Shells: a section element runs alone through the block's scalar path where its chunk
  // would take the four-element lane path (ELFORM 2), which rounds differently; 1e-12 of L
  // is round-off after 300 cycles (displacements here are about 1e-4 L).
  for (int elform : {2, 16}) {
    Model shells = strip(elform);
    settle(shells, nodes_where(shells, [](double x, double y, double) { return x > kL - 1e-9 && y > kW - 1e-9; }), 3,
           1e-3);
    const auto a = final_state(shells, false), b = final_state(shells, true);
    ASSERT_EQ(a.size(), b.size());
    double diff = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) diff = std::max(diff, std::abs(a[i] - b[i]));
    std::printf("shells ELFORM %d: largest coordinate difference with sections %.3g m\n", elform, diff);
    EXPECT_LE(diff, 1e-12 * kL);
  }
}

// history.h5 /secforc: ids, time (t = 0, every DT, the end), force, moment, centroid (T x S x 3).
TEST(CrossSections, HistoryFileSecforc) {
  Model m = bar();
  const double P = 1e-4;
  settle(m, nodes_where(m, [](double x, double, double) { return x > kL - 1e-9; }), 1, P);
  m.output.cross_sections = {plane_x(11, 0.045), plane_x(12, 0.025)};
  m.output.secforc_dt = m.control.end_time / 10;
  const hid_t f = test::run_and_open_history(m, "cross_sections");
  ASSERT_GE(f, 0);
  const auto ids = test::read_dataset<int>(f, "/secforc/ids");
  const auto time = test::read_dataset<double>(f, "/secforc/time");
  const auto force = test::read_dataset<double>(f, "/secforc/force");
  const auto moment = test::read_dataset<double>(f, "/secforc/moment");
  const auto centroid = test::read_dataset<double>(f, "/secforc/centroid");
  H5Fclose(f);
  EXPECT_EQ(ids, (std::vector<int>{11, 12}));
  ASSERT_GE(time.size(), 11u);  // t = 0, 10 intervals (the last may coincide with the end)
  ASSERT_LE(time.size(), 12u);
  EXPECT_EQ(time[0], 0.0);
  EXPECT_NEAR(time.back(), m.control.end_time, 1e-3 * m.control.end_time);
  ASSERT_EQ(force.size(), time.size() * 6);
  ASSERT_EQ(moment.size(), time.size() * 6);
  ASSERT_EQ(centroid.size(), time.size() * 6);
  const std::size_t last = (time.size() - 1) * 6;
  // As the hex bar (1e-5: residual motion after settling), both sections carry the end load.
  EXPECT_NEAR(force[last], P, 1e-5 * P);
  EXPECT_NEAR(force[last + 3], P, 1e-5 * P);
  EXPECT_NEAR(centroid[last], 0.05, 1e-6);
  EXPECT_NEAR(centroid[last + 3], 0.03, 1e-6);
  for (std::size_t t = 1; t < time.size(); ++t) EXPECT_GT(time[t], time[t - 1]);
  EXPECT_EQ(force[0], 0.0);  // t = 0: no load yet
}

}  // namespace
}  // namespace hbm

namespace hbm {
namespace {

// A section without a computed element is refused when the run is set up (`hbm check` too),
// naming the keyword and section.
TEST(CrossSections, EmptySectionsAreRefusedAtSetUp) {
  Model m = bar();
  m.output.cross_sections = {plane_x(3, 0.2)};  // beyond the bar's end
  try {
    Simulation sim(m);
    ADD_FAILURE() << "no error";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("*DATABASE_CROSS_SECTION_PLANE 3: the plane cuts no computed element"),
              std::string::npos)
        << e.what();
  }
  Model s = strip();
  CrossSection set;
  set.id = 4;
  set.plane = false;
  set.nodes = {0};      // a root node ...
  set.shells = {7};     // ... not on the last shell
  s.output.cross_sections = {set};
  try {
    Simulation sim(s);
    ADD_FAILURE() << "no error";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("*DATABASE_CROSS_SECTION_SET 4: no section element has a node of NSID"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hbm

namespace hbm {
namespace {

// Discrete springs: two springs in series (k = 4, nodes 0-1-2, node 0 held, masses of
// 1 at nodes 1 and 2), pulled at node 2 by P. The SET (NSID {2}, DSID: the second spring)
// and the PLANE x = 1.5 both carry P: the spring's force on node 2 is -P at rest.
TEST(CrossSections, DiscreteSpringsSetAndPlane) {
  Model m;
  m.files = {"<test>"};
  for (int i = 0; i < 3; ++i) test::add_node(m, i, 0, 0);
  Material mat;
  mat.id = 1;
  mat.keyword = "*MAT_S01";
  mat.params = MatSpringElasticParams{0, 4.0};
  m.materials.push_back(mat);
  m.discrete_sections.push_back(SectionDiscrete{});
  test::add_part(m, SectionKind::discrete, 0, 0);
  DiscreteElements& d = m.discretes;
  d.id = {1, 2}, d.part_index = {0, 0}, d.nodes = {{0, 1}, {1, 2}}, d.vid = {0, 0}, d.scale = {1.0, 1.0};
  d.offset = {0.0, 0.0}, d.loc = {{}, {}};
  m.nodal_masses = {{1, 1, 1.0, {}}, {2, 2, 1.0, {}}};
  test::fix(m, {0}, kDofX | kDofY | kDofZ);
  test::fix(m, {1, 2}, kDofY | kDofZ);
  const double P = 0.1;
  const int c = test::add_curve(m, {0.0, 1e9}, {1.0, 1.0});
  m.nodal_loads.push_back({2, 1, c, P, {}});
  // Modes 1.24 and 3.24 rad/s (omega^2 = (k / m) (3 -+ sqrt 5) / 2); damping 1 per unit mass
  // decays both at 0.5/s: after 60 s below e^-30.
  MassDamping dmp;
  dmp.value = 1.0;
  m.damping.push_back(dmp);
  m.control.end_time = 60.0;
  CrossSection set;
  set.id = 1;
  set.plane = false;
  set.nodes = {2};
  set.discretes = {1};
  m.output.cross_sections = {set, plane_x(2, 1.5)};
  // TSSFAC 0.5: the springs' element steps (0.71 each) exceed the chain's 2 / 3.24 = 0.62.
  m.control.tssfac = 0.5;
  Simulation sim(m);
  const CrossSections& cs = sim.cross_sections();
  EXPECT_EQ(cs.num_elements(0), 1u);
  EXPECT_EQ(cs.num_elements(1), 1u);
  run(sim);
  const auto& F = cs.force();
  std::printf("springs: F_x / P = %.9g (SET), %.9g (PLANE); stretch of spring 2: %.9g (P/k = %.9g)\n", F[0] / P,
              F[3] / P, sim.coordinates()[6] - sim.coordinates()[3] - 1.0, P / 4.0);
  // 1e-9: the residual motion after settling (e^-30, 1e-13).
  EXPECT_NEAR(F[0], P, 1e-9 * P);
  EXPECT_NEAR(F[3], P, 1e-9 * P);
  EXPECT_NEAR(F[1], 0.0, 1e-9 * P);
}

}  // namespace
}  // namespace hbm
