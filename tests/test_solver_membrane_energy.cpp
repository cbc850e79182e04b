// Energy balance of membranes (ELFORM 9 and 5, *MAT_ELASTIC) bent out of their
// plane: a clamped square membrane (100 mm, 8 x 8 elements, 0.3 mm, E 0.05 GPa)
// under a centre point load ramped slowly (20 ms against a first period of
// ~0.5 ms: quasi-static), so kinetic + internal energy must equal the load's
// work. This caught a bug (stop 20): strain rates taken in the frame at
// x^{n+1} booked the stretch of a tilting element one step late, (dt w)^2/2L^2
// too much strain per step, and the energy ratio grew with the deflection
// (ELFORM 9, z 11.5 mm: 1.44; ELFORM 5: 1.10). The membranes now take their
// rates in the mid-step frame, as the BT shell does. The check takes the
// worst ratio over every cycle after 5 ms (measured 0.9973 ELFORM 9, 1.0009
// ELFORM 5); 1 %: the drum still rings (no damping) and the ratio reads the
// half-step kinetic energy, which moves it by a few 0.1 % between cycles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

double drum_energy_ratio(const char* elform) {
  const int n = 8;
  const double L = 100.0, h = L / n;
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"20.0"}) + "*NODE\n";
  auto id = [&](int i, int j) { return 1 + i + (n + 1) * j; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      s += test::node_line(id(i, j), i * h, j * h, 0.0, i == 0 || j == 0 || i == n || j == n ? 7 : 0);
  s += "*ELEMENT_SHELL\n";
  int e = 1;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      s += cols({std::to_string(e++), "1", std::to_string(id(i, j)), std::to_string(id(i + 1, j)),
                 std::to_string(id(i + 1, j + 1)), std::to_string(id(i, j + 1))},
                8);
  s += "*PART\nm\n" + cols({"1", "1", "1"}) + "*SECTION_SHELL\n" + cols({"1", elform}) +
       cols({"0.3", "0.3", "0.3", "0.3"}) + "*MAT_ELASTIC\n" + cols({"1", "1.0e-6", "0.05", "0.3"}) +
       "*DEFINE_CURVE\n" + cols({"4"}) + cols({"0.0", "0.0"}, 20) + cols({"20.0", "0.01"}, 20) + "*LOAD_NODE_POINT\n" +
       cols({std::to_string(id(n / 2, n / 2)), "3", "4", "1.0"}) + "*END\n";
  test::TempDir d;
  const Model m = test::read_text(d, s);
  Simulation sim(m);
  double worst = 1.0;  // the ratio farthest from 1 once the load has done work (t > 5 ms)
  while (!sim.finished()) {
    sim.step();
    if (sim.time() < 5.0) continue;
    sim.update_kinetic_energy();
    if (std::abs(sim.energies().ratio() - 1.0) > std::abs(worst - 1.0)) worst = sim.energies().ratio();
  }
  const Energies& en = sim.energies();
  std::printf("membrane drum ELFORM %s: KE %.5g IE %.5g HG %.5g W %.5g ratio %.5f, worst after 5 ms %.5f\n", elform, en.kinetic,
              en.internal, en.hourglass, en.external_work, en.ratio(), worst);
  return worst;
}

TEST(MembraneEnergy, PointLoadedDrumConservesEnergy) {
  EXPECT_NEAR(drum_energy_ratio("9"), 1.0, 0.01);
  EXPECT_NEAR(drum_energy_ratio("5"), 1.0, 0.01);
}

}  // namespace
}  // namespace hbm
