// A rigid plate dropped onto an inflated, vented airbag (elastic membranes of a
// cube, kN x kN elements per face, bottom held) through penalty contact
// (*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE, SOFT 1): the impactor's lost kinetic
// energy equals the work it did on the gas (from the gas ledger: internal
// energy change, vented enthalpy, ambient work) plus the fabric's strain and
// kinetic energy plus the contact energy. The bag inflates first under mass
// damping (*DAMPING_PART_MASS, switched off at t1, before the plate arrives),
// so the ledger over [t1, end] holds no damping work and no inflator enthalpy.
// mm, ms, kg, kN, GPa (energy J).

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

constexpr int kN = 8;           // elements per cube edge (25 mm)
constexpr double kL = 200.0;    // cube side
constexpr double kPe = 1.0e-4;  // ambient pressure, 1 bar
constexpr double kT1 = 16.0;    // damping off; the plate is still ~40 mm above the bag
constexpr double kV0 = 5.0;     // impact speed, 5 m/s

int node_id(int i, int j, int k) { return 1 + i + (kN + 1) * (j + (kN + 1) * k); }

std::string impact_deck(double end_time) {
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({std::to_string(end_time)}) + "*NODE\n";
  const double h = kL / kN;
  for (int k = 0; k <= kN; ++k)
    for (int j = 0; j <= kN; ++j)
      for (int i = 0; i <= kN; ++i)
        if (i == 0 || i == kN || j == 0 || j == kN || k == 0 || k == kN)
          s += test::node_line(node_id(i, j, k), i * h, j * h, k * h);
  // The plate: 320 mm square (wider than the bag), 8 x 8 rigid shells, starting
  // 175 mm above the flat top: the inflated top reaches ~241 mm and the plate
  // (5 mm/ms) meets it after ~22 ms.
  constexpr int kP = 8;
  const double z = kL + 175.0, w = 160.0;
  for (int j = 0; j <= kP; ++j)
    for (int i = 0; i <= kP; ++i)
      s += test::node_line(1001 + i + (kP + 1) * j, kL / 2 - w + 2 * w * i / kP, kL / 2 - w + 2 * w * j / kP, z);
  s += "*ELEMENT_SHELL\n";
  int eid = 1;
  auto quad = [&](int a, int b, int c, int d) {  // outward normals
    s += cols({std::to_string(eid++), "1", std::to_string(a), std::to_string(b), std::to_string(c), std::to_string(d)}, 8);
  };
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b) {
      quad(node_id(a, b, 0), node_id(a, b + 1, 0), node_id(a + 1, b + 1, 0), node_id(a + 1, b, 0));      // z = 0
      quad(node_id(a, b, kN), node_id(a + 1, b, kN), node_id(a + 1, b + 1, kN), node_id(a, b + 1, kN));  // z = L
      quad(node_id(a, 0, b), node_id(a + 1, 0, b), node_id(a + 1, 0, b + 1), node_id(a, 0, b + 1));      // y = 0
      quad(node_id(a, kN, b), node_id(a, kN, b + 1), node_id(a + 1, kN, b + 1), node_id(a + 1, kN, b));  // y = L
      quad(node_id(0, a, b), node_id(0, a, b + 1), node_id(0, a + 1, b + 1), node_id(0, a + 1, b));      // x = 0
      quad(node_id(kN, a, b), node_id(kN, a + 1, b), node_id(kN, a + 1, b + 1), node_id(kN, a, b + 1));  // x = L
    }
  for (int j = 0; j < kP; ++j)
    for (int i = 0; i < kP; ++i) {
      const int n0 = 1001 + i + (kP + 1) * j;
      s += cols({std::to_string(1000 + n0), "2", std::to_string(n0), std::to_string(n0 + 1),
                 std::to_string(n0 + kP + 2), std::to_string(n0 + kP + 1)},
                8);
    }
  // Bag: elastic membranes (ELFORM 9) 0.3 mm; plate: rigid, 2 mm, 5.12 kg.
  s += "*PART\nbag\n" + cols({"1", "1", "1"}) + "*SECTION_SHELL\n" + cols({"1", "9"}) +
       cols({"0.3", "0.3", "0.3", "0.3"}) + "*MAT_ELASTIC\n" + cols({"1", "1.0e-6", "0.05", "0.3"}) +
       "*PART\nplate\n" + cols({"2", "2", "2"}) + "*SECTION_SHELL\n" + cols({"2", "2"}) +
       cols({"2.0", "2.0", "2.0", "2.0"}) + "*MAT_RIGID\n" + cols({"2", "2.5e-5", "0.21", "0.3"}) + cols({"0.0"}) +
       cols({"0.0"});
  s += "*SET_NODE_LIST\n" + cols({"7"});
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) s += cols({std::to_string(node_id(i, j, 0))});
  s += "*BOUNDARY_SPC_SET\n" + cols({"7", "0", "1", "1", "1"});
  s += "*INITIAL_VELOCITY_GENERATION\n" + cols({"2", "2", "0.0", "0.0", "0.0", std::to_string(-kV0)}) + cols({""});
  // SFS = SFM = 0.05: the penalty on a fabric node (K A / diagonal ~ 0.74 kN/mm
  // at SFS 1) must stay below its stable 4 m / dt^2 ~ 0.09 kN/mm (m 0.19 g, dt
  // 0.09 ms); LS-DYNA's default would make the contact unstable and pump energy.
  // Contact thickness 10 mm on both sides, so the gas pressure's push on a node
  // (~0.02 kN) stays well inside it.
  s += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n" + cols({"1", "2", "3", "3"}) + "\n" +
       cols({"0.05", "0.05", "10.0", "10.0"});
  // Mass damping of the fabric, D = 2 /ms, until t1.
  s += "*DEFINE_CURVE\n" + cols({"8"}) + cols({"0.0", "2.0"}, 20) + cols({std::to_string(kT1 - 0.001), "2.0"}, 20) +
       cols({std::to_string(kT1), "0.0"}, 20) + cols({"1000.0", "0.0"}, 20) + "*DAMPING_PART_MASS\n" +
       cols({"1", "8", "1.0"});
  // Gas: 1 g/ms of 600 K gas for 5 ms, a 30 mm^2 vent (C 0.7).
  s += "*SET_PART_LIST\n" + cols({"5"}) + cols({"1"}) + "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "1.0e-3"}, 20) +
       cols({"5.0", "1.0e-3"}, 20) + cols({"5.001", "0.0"}, 20) + cols({"1000.0", "0.0"}, 20) +
       "*AIRBAG_SIMPLE_AIRBAG_MODEL\n" + cols({"5", "1"}) +
       cols({"718.0", "1005.0", "600.0", "3", "0.7", "30.0", "1.0e-4", "1.2e-9"}) + "*END\n";
  return s;
}

/// What the ledger needs at one instant.
struct Snapshot {
  double ke_imp, gas, fabric, contact, damping;
};

Snapshot snapshot(Simulation& sim) {
  sim.update_kinetic_energy();
  const AirbagState& g = sim.airbags().state(0);
  const Energies& e = sim.energies();
  const Vec3& v = sim.rigid_bodies().body(0).velocity;
  const double ke_imp = 0.5 * sim.rigid_bodies().body(0).mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  // Minus the gauge work of the gas on the fabric, from the gas ledger alone:
  // E_gas + H_out - H_in + pe V (up to a constant).
  const double gas = g.energy + g.enthalpy_out - g.enthalpy_in + kPe * g.volume;
  return {ke_imp, gas, e.internal + e.hourglass + (e.kinetic - ke_imp), e.contact, e.damping};
}

// Issue tolerance 3 %. The ledger's terms come from different code: the gas
// terms from solver/airbags.cpp, the strain energy from the membranes, the
// kinetic energies from the nodes and the rigid body, the contact energy from
// contact/. They close when the work the integrator books for the pressure
// loads equals the gas's gauge work (second order in the step, ~1e-4, see
// test_solver_airbag_deck.cpp), the membranes book the work of their forces
// (test_solver_membrane_energy.cpp) and the contact its own.
TEST(AirbagSolver, RigidImpactorEnergyLedger) {
  test::TempDir d;
  const Model m = test::read_text(d, impact_deck(60.0));
  Simulation sim(m);
  ASSERT_EQ(sim.rigid_bodies().size(), 1u);
  ASSERT_EQ(sim.airbags().size(), 1u);
  while (sim.time() < kT1 + 1e-9 && !sim.finished()) sim.step();
  const Snapshot a = snapshot(sim);
  const double damping_t1 = a.damping;
  double vz_max = -kV0, p_max = 0.0, impulse = 0.0, f_peak = 0.0;
  const double vz1 = sim.rigid_bodies().body(0).velocity[2];
  while (!sim.finished()) {
    // The bag's force on the plate as /rcforc reports it (the master side's resultant), times the step.
    const double fz = sim.contacts().master_force()[2], t0 = sim.time();
    sim.step();
    impulse += fz * (sim.time() - t0);
    f_peak = std::max(f_peak, fz);
    vz_max = std::max(vz_max, sim.rigid_bodies().body(0).velocity[2]);
    p_max = std::max(p_max, sim.airbags().state(0).pressure);
  }
  // The contact force is the only force on the plate: its impulse is the plate's momentum change.
  const double dp = sim.rigid_bodies().body(0).mass * (sim.rigid_bodies().body(0).velocity[2] - vz1);
  std::printf("rcforc: peak bag force on the plate %.4g kN, impulse %.6g vs momentum change %.6g kg mm/ms\n", f_peak, impulse,
              dp);
  // 1 %: the force of cycle n acts over the centred interval in the update and over the next step here.
  EXPECT_NEAR(impulse / dp, 1.0, 0.01);
  const Snapshot b = snapshot(sim);
  const double lost = a.ke_imp - b.ke_imp;
  const double gas = b.gas - a.gas, fabric = b.fabric - a.fabric, contact = b.contact - a.contact;
  std::printf("t1 %.3g: contact %.4g, damping %.4g; impactor lost %.5g J (vz max %.4g m/s), gas %.5g, fabric %.5g, "
              "contact %.5g, damping %.3g; ledger %.5f; p_max %.5g GPa\n",
              kT1, a.contact, a.damping, lost, vz_max, gas, fabric, contact, b.damping - damping_t1,
              (gas + fabric + contact) / lost, p_max);
  EXPECT_NEAR(a.contact, 0.0, 1e-12);          // the plate has not touched the bag at t1
  EXPECT_NEAR(b.damping, damping_t1, 1e-12);   // no damping after t1
  EXPECT_GT(lost, 0.3 * a.ke_imp);             // a real impact: the bag took a good part of the energy
  EXPECT_GT(gas, 0.3 * lost);                  // and the gas did much of it
  EXPECT_GT(vz_max, 0.0);                      // the bag threw the plate back
  EXPECT_GT(sim.airbags().state(0).mass_out, 0.0);
  EXPECT_NEAR((gas + fabric + contact) / lost, 1.0, 0.03);
}

}  // namespace
}  // namespace hbm
