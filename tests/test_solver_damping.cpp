// *DAMPING_PART_MASS through the solver: a hex (part 1) and a shell (part 2)
// flying side by side at 1 mm/ms, the damping on one part only. The damped
// part slows as exp(-d t), the other keeps its speed, and the dissipated
// energy is booked. Found at stop 21: the part-wise damping looked only at
// solid blocks, so a shell, membrane or beam part was silently undamped.
// mm, ms, kg, kN, GPa.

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

constexpr double kD = 0.5;  // damping coefficient, 1/ms

std::string flying_deck(const char* damped_part) {
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"2.0"}) + test::cube_nodes() +
                  test::node_line(11, 5, 0, 0) + test::node_line(12, 6, 0, 0) + test::node_line(13, 6, 1, 0) +
                  test::node_line(14, 5, 1, 0);
  s += "*ELEMENT_SOLID\n" + cols({"1", "1", "1", "2", "3", "4", "5", "6", "7", "8"}, 8) + "*ELEMENT_SHELL\n" +
       cols({"2", "2", "11", "12", "13", "14"}, 8);
  s += "*PART\ncube\n" + cols({"1", "1", "1"}) + "*SECTION_SOLID\n" + cols({"1", "1"}) + "*MAT_ELASTIC\n" +
       cols({"1", "7.8e-6", "210.0", "0.3"}) + "*PART\nplate\n" + cols({"2", "2", "1"}) + "*SECTION_SHELL\n" +
       cols({"2", "2"}) + cols({"0.1", "0.1", "0.1", "0.1"});
  s += "*INITIAL_VELOCITY\n" + cols({"0"}) + cols({"1.0", "0.0", "0.0"});
  s += "*DEFINE_CURVE\n" + cols({"9"}) + cols({"0.0", "1.0"}, 20) + cols({"10.0", "1.0"}, 20) +
       "*DAMPING_PART_MASS\n" + cols({damped_part, "9", std::to_string(kD)}) + "*END\n";
  return s;
}

/// x-velocity of the first node of each part after 2 ms, and the energies.
struct Flight {
  double v_solid, v_shell, ratio, damping;
};

Flight fly(const char* damped_part) {
  test::TempDir d;
  const Model m = test::read_text(d, flying_deck(damped_part));
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  sim.update_kinetic_energy();
  std::printf("damped part %s: dt %.4g, ratio %.8f\n", damped_part, sim.next_dt(), sim.energies().ratio());
  const auto node = [&](int id) {
    return static_cast<std::size_t>(std::find(m.node_ids.begin(), m.node_ids.end(), id) - m.node_ids.begin());
  };
  return {sim.half_step_velocities()[3 * node(1)], sim.half_step_velocities()[3 * node(11)], sim.energies().ratio(),
          sim.energies().damping};
}

// The explicit update v^{n+1/2} = v^{n-1/2} (1 - d dt) is exp(-d t) with the
// exponent off by d dt / 2 ~ 2e-5 relative (dt = 7.2e-5 ms, the shell's step),
// so 1e-4 on the velocity; the undamped part keeps 1 to round-off (1e-12). The
// energy ratio (kinetic + damping) / initial closes to round-off (measured
// < 1e-8 over ~28k cycles): 1e-6.
TEST(DampingPartMass, DampsAShellPart) {
  const Flight f = fly("2");
  EXPECT_NEAR(f.v_shell, std::exp(-kD * 2.0), 1e-4);
  EXPECT_NEAR(f.v_solid, 1.0, 1e-12);
  EXPECT_GT(f.damping, 0.0);
  EXPECT_NEAR(f.ratio, 1.0, 1e-6);
}

TEST(DampingPartMass, DampsASolidPart) {
  const Flight f = fly("1");
  EXPECT_NEAR(f.v_solid, std::exp(-kD * 2.0), 1e-4);
  EXPECT_NEAR(f.v_shell, 1.0, 1e-12);
  EXPECT_GT(f.damping, 0.0);
  EXPECT_NEAR(f.ratio, 1.0, 1e-6);
}

}  // namespace
}  // namespace hbm
