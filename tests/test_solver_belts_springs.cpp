// *ELEMENT_SEATBELT_PRETENSIONER SBPRTY 2 (a pre-loaded spring becomes active)
// and 3 (a lock spring is removed) through the whole solver: a 1 kg mass on an
// *ELEMENT_DISCRETE spring (*MAT_SPRING_ELASTIC, k = 1 kN/mm, omega = 1 rad/ms)
// to a held node, the pretensioner fired at TIME = 2 ms without a sensor.
// mm, ms, kg, kN.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

/// Mass node 2 at x = 10 (y, z held) on a spring from the held node 1; OFFSET
/// sets the spring's force at rest, k OFFSET (tension positive); `load` pulls
/// node 2 along +x from t = 0.
std::string spring_deck(const char* type, const char* offset, const char* load, double end) {
  // TSSFAC 0.005: dt = 0.01 ms against the spring's 2 sqrt(m / k) = 2 ms (omega dt = 0.01).
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({std::to_string(end)}) + "*CONTROL_TIMESTEP\n" +
                  cols({"0.0", "0.005"}) + "*NODE\n" +
                  test::node_line(1, 0, 0, 0, 7) + test::node_line(2, 10, 0, 0, 5);
  s += "*ELEMENT_MASS\n" + cols({"1", "2"}, 8).substr(0, 16) + cols({"1.0"}, 16);
  s += "*ELEMENT_DISCRETE\n" + cols({"5", "1", "1", "2", "0"}, 8).substr(0, 40) + cols({"1.0"}, 16).substr(0, 16) +
       cols({"0"}, 8).substr(0, 8) + cols({offset}, 16);
  s += "*PART\nspring\n" + cols({"1", "1", "1"}) + "*SECTION_DISCRETE\n" + cols({"1", "0"}) + "*MAT_SPRING_ELASTIC\n" +
       cols({"1", "1.0"});
  s += "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"1", type}) + cols({"5", "2.0"});
  s += "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "1.0"}, 20) + cols({"100.0", "1.0"}, 20) + "*LOAD_NODE_POINT\n" +
       cols({"2", "1", "3", load});
  return s + "*END\n";
}

struct Track {
  double moved_before = 0.0;  ///< largest |x - 10| before the firing time
  double t_fire = -1.0;       ///< time of the first step at or after 2 ms (the switch's step)
  double t_end = 0.0, x_at = 0.0;  ///< time and x at the end
  double dt = 0.0;
  double kinetic = 0.0, internal = 0.0;  ///< energies at the end
};

Track run(const std::string& deck) {
  test::TempDir d;
  const Model m = test::read_text(d, deck);
  Simulation sim(m);
  Track t;
  t.dt = sim.next_dt();
  while (!sim.finished()) {
    sim.step();
    if (t.t_fire < 0.0 && sim.time() >= 2.0) t.t_fire = sim.time();
    if (t.t_fire < 0.0) t.moved_before = std::max(t.moved_before, std::abs(sim.coordinates()[3] - 10.0));
  }
  sim.update_kinetic_energy();
  t.t_end = sim.time(), t.x_at = sim.coordinates()[3], t.kinetic = sim.energies().kinetic, t.internal = sim.energies().internal;
  return t;
}

// Tolerances: the closed forms start at the step that switched the spring (the first at or
// after 2 ms); central differences started by a force step run half a step ahead of the
// continuous motion (x^k = a dt^2 k (k + 1) / 2), i.e. by v dt / 2, here <= 0.015 mm; the phase
// error at omega dt = 0.01 is ~1e-5 relative.

TEST(SeatbeltPretensionerSpring, Type2PreloadedSpringActsFromItsFiringTime) {
  // OFFSET -2 mm: a spring compressed by 2 mm (force -2 kN, pushing the mass away) that is
  // off until 2 ms. Before: the mass, unloaded (load 0), does not move. After: it swings
  // out as x = 10 + 2 (1 - cos(t - 2)); at t = 2 + pi/2: x = 12.
  const Track t = run(spring_deck("2", "-2.0", "0.0", 2.0 + M_PI / 2.0));
  EXPECT_EQ(t.moved_before, 0.0);
  const double x = 10.0 + 2.0 * (1.0 - std::cos(t.t_end - t.t_fire));
  std::printf("[ belts ] type 2: x at %.5g ms = %.6g (closed form %.6g), KE %.6g IE %.6g\n", t.t_end, t.x_at, x, t.kinetic,
              t.internal);
  EXPECT_NEAR(t.x_at, x, 0.5 * 2.0 * t.dt + 1e-3);  // half a step at <= 2 mm/ms
  // The pre-load's energy is released, not booked as work: the spring's booked energy falls as
  // the mass gains KE (~2 J at x = 12: k offset^2 / 2), KE + IE = 0 to 1e-3 of it (the
  // trapezoidal booking against the half-step kinetic energy).
  EXPECT_GT(t.kinetic, 1.9);
  EXPECT_NEAR(t.kinetic + t.internal, 0.0, 1e-3 * t.kinetic);
}

TEST(SeatbeltPretensionerSpring, Type3LockSpringReleasesTheMass) {
  // OFFSET 1 mm: the lock spring holds the mass in equilibrium against the 1 kN load
  // (k OFFSET = 1 kN) until it is removed at 2 ms; then the mass moves as 0.5 a t^2 with
  // a = F / m = 1 mm/ms^2: 4.5 mm by t = 5.
  const Track t = run(spring_deck("3", "1.0", "1.0", 5.0));
  const double x = 10.0 + 0.5 * (t.t_end - t.t_fire) * (t.t_end - t.t_fire);
  std::printf("[ belts ] type 3: moved before %.3g, x at %.5g ms = %.6g (closed form %.6g)\n", t.moved_before, t.t_end,
              t.x_at, x);
  EXPECT_LT(t.moved_before, 1e-12);                 // in equilibrium to round-off while locked
  EXPECT_NEAR(t.x_at, x, 0.5 * 3.0 * t.dt + 1e-3);  // half a step at <= 3 mm/ms
}

}  // namespace
}  // namespace hbm
