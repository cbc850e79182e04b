// A cubic airbag of elastic membranes (*SECTION_SHELL ELFORM 9, the shells of a
// part set: SIDTYP 1) inflated through the whole solver: the pressure loads
// reach the fabric (the bag grows, its resultant stays zero), the work the
// integrator books for them equals the gas's gauge work, the energy balance
// closes, and history.h5 /abstat holds the bag's state. mm, ms, kg, kN, GPa.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "h5_read.hpp"
#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

// Unit-cube nodes scaled to 100 mm, its six faces as membranes of part 1 (part
// set 5), a SIMPLE airbag fed 0.1 g/ms of 600 K gas for 4 ms through a vent.
std::string bag_deck(double end_time) {
  const double c[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({std::to_string(end_time)}) + "*NODE\n";
  for (int i = 0; i < 8; ++i) s += test::node_line(i + 1, 100 * c[i][0], 100 * c[i][1], 100 * c[i][2]);
  const char* const faces[6][4] = {{"1", "4", "3", "2"}, {"5", "6", "7", "8"}, {"1", "2", "6", "5"},
                                   {"2", "3", "7", "6"}, {"3", "4", "8", "7"}, {"4", "1", "5", "8"}};
  s += "*ELEMENT_SHELL\n";
  for (int f = 0; f < 6; ++f)
    s += cols({std::to_string(f + 1), "1", faces[f][0], faces[f][1], faces[f][2], faces[f][3]}, 8);
  s += "*PART\nfabric\n" + cols({"1", "1", "1"}) + "*SECTION_SHELL\n" + cols({"1", "9"}) +
       cols({"0.3", "0.3", "0.3", "0.3"}) + "*MAT_ELASTIC\n" + cols({"1", "1.0e-6", "0.2", "0.3"}) +
       "*SET_PART_LIST\n" + cols({"5"}) + cols({"1"}) + "*DEFINE_CURVE\n" + cols({"3"}) +
       cols({"0.0", "1.0e-4"}, 20) + cols({"4.0", "1.0e-4"}, 20) + cols({"4.001", "0.0"}, 20) +
       cols({"100.0", "0.0"}, 20) + "*AIRBAG_SIMPLE_AIRBAG_MODEL_ID\n" + cols({"21"}) + cols({"5", "1"}) +
       cols({"718.0", "1005.0", "600.0", "3", "0.7", "20.0", "1.0e-4", "1.2e-9"}) + "*DATABASE_GLSTAT\n" +
       cols({"0.1"}) + "*END\n";
  return s;
}

// Tolerances: the integrator books f^n . dx over centred intervals while the
// gas integrates p dV with the trapezoidal rule; both are second order, so
// with ~500 steps they agree to ~1e-4 of the work, and 1 % flags a missing or
// doubled load. The energy ratio: 1 % (the solver's own checks use the same).
TEST(AirbagSolver, MembraneBagInflates) {
  test::TempDir d;
  const Model m = test::read_text(d, bag_deck(10.0));
  ASSERT_EQ(m.airbags.bags.size(), 1u);
  EXPECT_EQ(m.airbags.bags[0].segments.size(), 6u);
  Simulation sim(m);
  ASSERT_EQ(sim.airbags().size(), 1u);
  const double v0 = sim.airbags().state(0).volume, pe = 1.0e-4;
  EXPECT_NEAR(v0, 1.0e6, 1e-6);
  while (!sim.finished()) sim.step();
  sim.update_kinetic_energy();
  const AirbagState& st = sim.airbags().state(0);
  const Energies& e = sim.energies();
  const double gauge_work = st.gas_work - pe * (st.volume - v0);
  std::printf("membrane bag: V %.6g (V0 %.6g), p %.6g, gauge work %.6g, external work %.6g, KE %.4g IE %.4g, ratio %.6f\n",
              st.volume, v0, st.pressure, gauge_work, e.external_work, e.kinetic, e.internal, e.ratio());
  EXPECT_GT(st.volume, 1.05 * v0);
  EXPECT_GT(st.pressure, pe);
  EXPECT_NEAR(e.external_work / gauge_work, 1.0, 0.01);
  EXPECT_NEAR(e.ratio(), 1.0, 0.01);
  // The bag does not move as a whole: the pressure resultant is zero.
  double cx = 0.0;
  for (std::size_t i = 0; i < 8; ++i) cx += sim.coordinates()[3 * i] / 8.0;
  EXPECT_NEAR(cx, 50.0, 1e-6);
}

TEST(AirbagSolver, AbstatInHistory) {
  test::TempDir d;
  const Model m = test::read_text(d, bag_deck(5.0));
  hid_t f = test::run_and_open_history(m, "airbag_abstat");
  ASSERT_GE(f, 0);
  auto ds = [&](const char* name) { return test::read_dataset<double>(f, name); };
  const auto t = ds("/abstat/time"), ids = ds("/abstat/ids"), v = ds("/abstat/volume"), p = ds("/abstat/pressure"),
             temp = ds("/abstat/temperature"), mass = ds("/abstat/gas_mass"), in = ds("/abstat/inflow"),
             out = ds("/abstat/outflow"), rho = ds("/abstat/density");
  H5Fclose(f);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 21.0);
  ASSERT_GE(t.size(), 20u);  // 5 ms at the glstat interval 0.1 ms, but a row per cycle at most (dt ~ 0.2 ms)
  for (const auto* c : {&v, &p, &temp, &mass, &in, &out, &rho}) ASSERT_EQ(c->size(), t.size());
  EXPECT_EQ(v[0], 1.0e6);
  EXPECT_EQ(p[0], 1.0e-4);
  EXPECT_EQ(mass[0], 1.2e-9 * 1.0e6);
  const std::size_t last = t.size() - 1;
  EXPECT_NEAR(in[last / 2], 1.0e-4, 1e-12);  // t = 2.5 ms: the inflator runs
  EXPECT_GT(out[last], 0.0);
  EXPECT_NEAR(rho[last], mass[last] / v[last], 1e-12 * rho[last]);
  EXPECT_NEAR(p[last], rho[last] * (1005.0 - 718.0) * temp[last], 1e-9 * p[last]);  // ideal gas
}

}  // namespace
}  // namespace hbm

namespace hbm {
namespace {

// A bag whose surface is the outer faces of solids (SIDTYP 1, a part set of a
// 2 x 2 x 2 block of ELFORM 2 hexes, 100 mm, *MAT_ELASTIC): the gas fills the
// block's region and pushes on its 24 outer faces. Through the solver the volume
// at t = 0 is the block's, and the work booked for the loads equals the gas's
// gauge work (1 %, the membrane-cube test's bound and reason), the energy ratio 1 %.
TEST(AirbagSolver, SolidOuterFacesBag) {
  using test::cols;
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"10.0"}) + "*NODE\n";
  const auto id = [](int i, int j, int k) { return 1 + i + 3 * j + 9 * k; };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) s += test::node_line(id(i, j, k), 50.0 * i, 50.0 * j, 50.0 * k);
  s += "*ELEMENT_SOLID\n";
  int e = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        std::vector<std::string> row = {std::to_string(++e), "1"};
        for (const auto& c : {std::array<int, 3>{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1},
                              {1, 1, 1}, {0, 1, 1}})
          row.push_back(std::to_string(id(i + c[0], j + c[1], k + c[2])));
        for (const std::string& v : row) s += std::string(8 - v.size(), ' ') + v;  // I8 columns
        s += "\n";
      }
  s += "*PART\nblock\n" + cols({"1", "1", "1"}) + "*SECTION_SOLID\n" + cols({"1", "2"}) + "*MAT_ELASTIC\n" +
       cols({"1", "1.0e-6", "0.1", "0.3"}) + "*SET_PART_LIST\n" + cols({"5"}) + cols({"1"}) + "*DEFINE_CURVE\n" +
       cols({"3"}) + cols({"0.0", "1.0e-4"}, 20) + cols({"4.0", "1.0e-4"}, 20) + cols({"4.001", "0.0"}, 20) +
       cols({"100.0", "0.0"}, 20) + "*AIRBAG_SIMPLE_AIRBAG_MODEL\n" + cols({"5", "1"}) +
       cols({"718.0", "1005.0", "600.0", "3", "0.7", "20.0", "1.0e-4", "1.2e-9"}) + "*END\n";
  test::TempDir d;
  const Model m = test::read_text(d, s);
  ASSERT_EQ(m.airbags.bags.size(), 1u);
  EXPECT_EQ(m.airbags.bags[0].segments.size(), 24u);
  Simulation sim(m);
  const double v0 = sim.airbags().state(0).volume, pe = 1.0e-4;
  EXPECT_NEAR(v0, 1.0e6, 1e-6);
  while (!sim.finished()) sim.step();
  sim.update_kinetic_energy();
  const AirbagState& st = sim.airbags().state(0);
  const Energies& en = sim.energies();
  const double gauge_work = st.gas_work - pe * (st.volume - v0);
  std::printf("solid-faces bag: V/V0 %.6g, p %.6g, gauge work %.6g, external work %.6g, IE %.4g, ratio %.6f\n",
              st.volume / v0, st.pressure, gauge_work, en.external_work, en.internal, en.ratio());
  EXPECT_GT(st.volume, v0);
  EXPECT_GT(st.pressure, pe);
  EXPECT_NEAR(en.external_work / gauge_work, 1.0, 0.01);
  EXPECT_NEAR(en.ratio(), 1.0, 0.01);
}

}  // namespace
}  // namespace hbm
