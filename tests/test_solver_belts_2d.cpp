// 2D (shell-meshed) seat belts: *ELEMENT_SEATBELT with N3 N4 and
// *MAT_SEATBELT_2D (docs/theory/seatbelts.md, "2D belts"). A strip pulled
// quasi-statically carries the belt's force curve, split over its edges by
// width; its mass is MPUL per length; a 1D-2D-1D belt joined by nodal rigid
// bodies carries one tension through. mm, ms, kg, kN.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <numeric>

#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

constexpr double kS = 100.0;      // belt stiffness dF/deps, kN (10 kN at 10 %)
constexpr double kMpul = 5e-5;    // kg/mm (50 g/m)
constexpr double kT = 1.2;        // THICK, mm
constexpr int kNx = 10, kNy = 3;  // elements along and across
constexpr double kL = 200.0, kW = 48.0;

int strip_node(int i, int j) { return 1 + i * (kNy + 1) + j; }

std::string f(double v) { return fmt::format("{:.9g}", v); }

/// The strip (z = 0, x along the belt) as 2D belt elements N1 (i, j), N2 (i+1, j),
/// N3 (i+1, j+1), N4 (i, j+1) of part 1, plus the belt material and section.
std::string strip(bool rotated = false) {
  std::string s = "*NODE\n";
  for (int i = 0; i <= kNx; ++i)
    for (int j = 0; j <= kNy; ++j) s += test::node_line(strip_node(i, j), kL * i / kNx, kW * j / kNy, 0.0);
  s += "*ELEMENT_SEATBELT\n";
  for (int i = 0; i < kNx; ++i)
    for (int j = 0; j < kNy; ++j) {
      // rotated: N2 -> N3 along the belt (hbm finds the belt direction from the mesh).
      const int q[4] = {strip_node(i, j), strip_node(i + 1, j), strip_node(i + 1, j + 1), strip_node(i, j + 1)};
      const int o = rotated ? 3 : 0;
      const std::string eid = std::to_string(1 + i * kNy + j), n1 = std::to_string(q[o % 4]),
                        n2 = std::to_string(q[(o + 1) % 4]), n3 = std::to_string(q[(o + 2) % 4]),
                        n4 = std::to_string(q[(o + 3) % 4]);
      const std::string a = cols({eid, "1", n1, n2, "0"}, 8), b = cols({"0.0"}, 16);
      s += a.substr(0, a.size() - 1) + b.substr(0, b.size() - 1) + cols({n3, n4}, 8);
    }
  s += "*PART\nbelt 2D\n" + cols({"1", "1", "1"}) + "*SECTION_SEATBELT\n" + cols({"1", "0.0", f(kT)});
  s += "*DEFINE_CURVE\n" + cols({"7"}) + cols({"0.0", "0.0"}, 20) + cols({"1.0", f(kS)}, 20);
  s += "*MAT_SEATBELT_2D\n" + cols({"1", f(kMpul), "7"}) + cols({"0.0"}) +
       cols({"0", "0", "0.0", "0.0", "0.0", "-0.1"}) + cols({"0.0"});
  return s;
}

/// Velocity ramp 0 -> v over `ramp`, then constant (curve 20).
std::string pull_curve(double v, double ramp) {
  return "*DEFINE_CURVE\n" + cols({"20"}) + cols({"0.0", "0.0"}, 20) + cols({f(ramp), f(v)}, 20) +
         cols({"1.0e6", f(v)}, 20);
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// The end x = 0 held, the end x = L pulled along x at 1 mm/ms (after a 2 ms
// ramp, 14 wave transits L/c: c = sqrt(S/MPUL) = 1414 mm/ms) to 10 mm (5 %).
// Tolerances: the quasi-static strain of a bar pulled at v deviates from the
// mean by ~v/c = 7e-4 of the transit (1.4 % of 5 % strain for a step in
// velocity; the smooth ramp leaves far less), so 0.5 % on the forces; the
// width shares are exact fractions of the mesh (1e-12).
// Both node numberings (N1 -> N2 or N2 -> N3 along the belt) give the same forces.
TEST(Seatbelt2D, QuasiStaticPullCarriesTheBeltCurveSplitByWidth) {
  for (const bool rotated : {false, true}) {
    SCOPED_TRACE(rotated ? "N2 -> N3 along the belt" : "N1 -> N2 along the belt");
    test::TempDir d;
    std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"12.0"}) + strip(rotated) + pull_curve(1.0, 2.0);
    deck += "*BOUNDARY_SPC_NODE\n";
    for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(0, j)), "0", "1", "1", "1"});
    for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(kNx, j)), "0", "0", "1", "1"});
    deck += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
    for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(strip_node(kNx, j)), "1", "0", "20"});
    deck += "*END\n";
    const Model m = test::read_text(d, deck);
    // 30 quads as shells, 2 x 10 x 4 = ... internal edges: (kNy + 1) strands of kNx elements.
    EXPECT_EQ(m.shells.size(), static_cast<std::size_t>(kNx * kNy));
    ASSERT_EQ(m.belts.elements.size(), static_cast<std::size_t>(kNx * (kNy + 1)));
    for (std::size_t e = 0; e < m.belts.elements.size(); ++e) {
      const auto& n = m.belts.elements.nodes[e];
      const int j = (n[0]) % (kNy + 1);                                            // node index = i (kNy + 1) + j
      const double expected = (j == 0 || j == kNy) ? 1.0 / (2 * kNy) : 1.0 / kNy;  // edge strands: half an element
      EXPECT_NEAR(m.belts.elements.share[e], expected, 1e-12) << "internal element " << m.belts.elements.id[e];
    }
    Simulation sim(m);
    // Mass: MPUL per length over the whole strip (the membrane carries it; the edges none).
    EXPECT_NEAR(sum(sim.nodal_mass()) / (kMpul * kL), 1.0, 1e-12);
    while (!sim.finished()) sim.step();
    const double u = sim.coordinates()[3 * (strip_node(kNx, 0) - 1)] - kL;
    const double eps = u / kL;
    const SbtoutSample s = sim.belts().sample(sim.time());
    double last_row = 0.0;
    for (std::size_t e = 0; e < m.belts.elements.size(); ++e)
      if (m.belts.elements.nodes[e][1] / (kNy + 1) == kNx) last_row += s.belt_force[e];
    std::printf("2D strip: u %.6f mm, eps %.6f, force at the pulled end %.6f kN (S eps %.6f)\n", u, eps, last_row,
                kS * eps);
    EXPECT_NEAR(eps, 11.0 / kL, 1e-4);  // 1 mm in the ramp + 10 mm at 1 mm/ms; 1e-4: a step of the ramp (v dt / L)
    EXPECT_NEAR(last_row / (kS * eps), 1.0, 5e-3);
    for (std::size_t e = 0; e < m.belts.elements.size(); ++e)
      EXPECT_NEAR(s.belt_force[e] / (m.belts.elements.share[e] * kS * eps), 1.0, 5e-3) << m.belts.elements.id[e];
    // No transverse motion (no Poisson coupling): the strip keeps its width.
    const double* x = sim.coordinates().data();
    EXPECT_NEAR(x[3 * (strip_node(kNx / 2, kNy) - 1) + 1], kW, 1e-9);
    // Energy: the work of the pull is stored in the belt (1 %, the solver's own check).
    sim.update_kinetic_energy();
    EXPECT_NEAR(sim.energies().ratio(), 1.0, 0.01);
  }
}

/// A 1D chain of part 2 (*MAT_SEATBELT 2 with the 2D belt's curve and MPUL)
/// from node `first` at x0 to x1 along y = W/2, `n` elements, ids from `eid`.
std::string chain(int first, int eid, double x0, double x1, int n) {
  std::string s = "*NODE\n";
  for (int k = 0; k <= n; ++k) s += test::node_line(first + k, x0 + (x1 - x0) * k / n, kW / 2, 0.0);
  s += "*ELEMENT_SEATBELT\n";
  for (int k = 0; k < n; ++k) {
    const std::string a =
        cols({std::to_string(eid + k), "2", std::to_string(first + k), std::to_string(first + k + 1), "0"}, 8);
    s += a.substr(0, a.size() - 1) + cols({"0.0"}, 16);
  }
  return s;
}

// A 1D - 2D - 1D belt as a belt-fitting pre-processor writes it: the strip's end
// edges and the end nodes of 1D chains (100 mm, 5 elements each) joined by
// *CONSTRAINED_NODAL_RIGID_BODY. The far 1D end pulled as above (11 mm over
// 400 mm). One tension runs through: each chain element's force equals the
// strip's (sum over a row of its edge elements) and S times the mean strain.
// Tolerances as in the strip test (quasi-static ringing), 0.5 %.
TEST(Seatbelt2D, JoinedToOneDimensionalEndsCarriesOneTension) {
  test::TempDir d;
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"12.0"}) + strip() + pull_curve(1.0, 2.0);
  deck += chain(101, 1001, -100.0, 0.0, 5) + chain(201, 2001, kL, kL + 100.0, 5);
  deck += "*PART\nbelt 1D\n" + cols({"2", "2", "2"}) + "*SECTION_SEATBELT\n" + cols({"2"}) + "*MAT_SEATBELT\n" +
          cols({"2", f(kMpul), "7"});
  deck += "*SET_NODE_LIST\n" + cols({"1"}) +
          cols({"106", std::to_string(strip_node(0, 0)), std::to_string(strip_node(0, 1)),
                std::to_string(strip_node(0, 2)), std::to_string(strip_node(0, 3))});
  deck += "*SET_NODE_LIST\n" + cols({"2"}) +
          cols({"201", std::to_string(strip_node(kNx, 0)), std::to_string(strip_node(kNx, 1)),
                std::to_string(strip_node(kNx, 2)), std::to_string(strip_node(kNx, 3))});
  deck += "*CONSTRAINED_NODAL_RIGID_BODY\n" + cols({"1", "0", "1"}) + "*CONSTRAINED_NODAL_RIGID_BODY\n" +
          cols({"2", "0", "2"});
  deck += "*BOUNDARY_SPC_NODE\n" + cols({"101", "0", "1", "1", "1"}) + cols({"206", "0", "0", "1", "1"});
  deck += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n" + cols({"206", "1", "0", "20"}) + "*END\n";
  const Model m = test::read_text(d, deck);
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  const SbtoutSample s = sim.belts().sample(sim.time());
  const BeltElements& be = m.belts.elements;
  const auto pulled =
      static_cast<std::size_t>(std::find(m.node_ids.begin(), m.node_ids.end(), 206) - m.node_ids.begin());
  const double eps = (sim.coordinates()[3 * pulled] - (kL + 100.0)) / 400.0;
  std::vector<double> row(kNx, 0.0);
  double lo = 1e300, hi = -1e300;
  for (std::size_t e = 0; e < be.size(); ++e) {
    if (be.is_internal(e)) {
      row[static_cast<std::size_t>(be.nodes[e][0] / (kNy + 1))] += s.belt_force[e];
    } else {
      lo = std::min(lo, s.belt_force[e]), hi = std::max(hi, s.belt_force[e]);
    }
  }
  std::printf("1D-2D-1D: mean strain %.6f, S eps %.6f kN, 1D forces %.6f..%.6f, 2D rows %.6f..%.6f kN\n", eps, kS * eps,
              lo, hi, *std::min_element(row.begin(), row.end()), *std::max_element(row.begin(), row.end()));
  EXPECT_NEAR(eps, 11.0 / 400.0, 1e-4);  // prescribed: 1 + 10 mm; v dt / L for the ramp's steps
  for (const double F : row) EXPECT_NEAR(F / (kS * eps), 1.0, 5e-3);
  EXPECT_NEAR(lo / (kS * eps), 1.0, 5e-3);
  EXPECT_NEAR(hi / (kS * eps), 1.0, 5e-3);
}

// A 2D belt over a fixed rigid cylinder (R 30 mm, axis y) through
// *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE with friction mu = 0.3: the left
// strand hangs under a held force of 1 kN, the right strand is pulled down, so
// the belt slides over 180 degrees of the cylinder. The tension ratio of the
// strands is the capstan law exp(mu pi) = 2.566 (Euler-Eytelwein; the polygonal
// wrap turns by the same total angle, so the law holds for the mesh too).
// Tolerance 2 % (the capstan bound for sliprings): the belt sinks into
// the contact thickness by a varying amount, which the ratio does not see (the
// wrap angle stays pi); the sliding belt's inertia adds m v^2 / R terms below
// 1e-4 of the tension; the instantaneous ratio rings by a few % with the
// penalty's stick-slip, averaged here over the last 8 ms.
TEST(Seatbelt2D, SlidesOverACylinderWithTheCapstanRatio) {
  // Contact thickness 4 mm on both sides (SST = MST): the belt's mid-surface starts 4.05 mm off
  // the cylinder's, and the penalty (SFS 0.1) lets it sink ~1.5 mm at 2.6 kN, well inside.
  constexpr double kThk = 4.0, kR = 30.0, kRb = kR + kThk + 0.05, kStrand = 100.0, kMu = 0.3, kFin = 1.0;
  constexpr int kNs = 10, kNa = 12;                // elements per strand, over the arc
  const int ni = 2 * kNs + kNa;                    // elements along the belt
  auto along = [&](int i, double& x, double& z) {  // the belt's centre line, s from the left strand's foot
    if (i <= kNs) {
      x = -kRb, z = -kStrand + kStrand * i / kNs;
    } else if (i <= kNs + kNa) {
      const double a = std::numbers::pi * (1.0 - static_cast<double>(i - kNs) / kNa);
      x = kRb * std::cos(a), z = kRb * std::sin(a);
    } else {
      x = kRb, z = -kStrand * (i - kNs - kNa) / kNs;
    }
  };
  auto node = [&](int i, int j) { return 1 + i * (kNy + 1) + j; };
  std::string deck = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"20.0"}) + "*NODE\n";
  for (int i = 0; i <= ni; ++i)
    for (int j = 0; j <= kNy; ++j) {
      double x, z;
      along(i, x, z);
      deck += test::node_line(node(i, j), x, kW * j / kNy, z);
    }
  deck += "*ELEMENT_SEATBELT\n";
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < kNy; ++j) {
      const std::string a = cols({std::to_string(1 + i * kNy + j), "1", std::to_string(node(i, j)),
                                  std::to_string(node(i + 1, j)), "0"},
                                 8),
                        b = cols({"0.0"}, 16);
      deck += a.substr(0, a.size() - 1) + b.substr(0, b.size() - 1) +
              cols({std::to_string(node(i + 1, j + 1)), std::to_string(node(i, j + 1))}, 8);
    }
  deck += "*PART\nbelt 2D\n" + cols({"1", "1", "1"}) + "*SECTION_SEATBELT\n" + cols({"1", "0.0", f(kT)});
  deck += "*DEFINE_CURVE\n" + cols({"7"}) + cols({"0.0", "0.0"}, 20) + cols({"1.0", f(kS)}, 20);
  deck += "*MAT_SEATBELT_2D\n" + cols({"1", f(kMpul), "7"}) + cols({"0.0"}) +
          cols({"0", "0", "0.0", "0.0", "0.0", "-0.1"}) + cols({"0.0"});
  // The cylinder: 36 x 6 rigid shells, y from -12 to 60, held.
  constexpr int kCa = 36, kCy = 6;
  auto cnode = [&](int a, int k) { return 5001 + (a % kCa) * (kCy + 1) + k; };
  deck += "*NODE\n";
  for (int a = 0; a < kCa; ++a)
    for (int k = 0; k <= kCy; ++k) {
      const double t = 2.0 * std::numbers::pi * a / kCa;
      deck += test::node_line(cnode(a, k), kR * std::cos(t), -12.0 + 72.0 * k / kCy, kR * std::sin(t));
    }
  deck += "*ELEMENT_SHELL\n";
  for (int a = 0; a < kCa; ++a)
    for (int k = 0; k < kCy; ++k)
      deck +=
          cols({std::to_string(9001 + a * kCy + k), "2", std::to_string(cnode(a, k)), std::to_string(cnode(a + 1, k)),
                std::to_string(cnode(a + 1, k + 1)), std::to_string(cnode(a, k + 1))},
               8);
  deck += "*PART\ncylinder\n" + cols({"2", "2", "2"}) + "*SECTION_SHELL\n" + cols({"2", "2"}) +
          cols({"1.0", "1.0", "1.0", "1.0"}) + "*MAT_RIGID\n" + cols({"2", "7.85e-6", "210.0", "0.3"}) +
          cols({"1.0", "7", "7"});
  // VDC 20: viscous contact damping of 20 % of critical (the usual input for fabric contact), which
  // damps the penalty's ringing on the light belt nodes; SFS 0.1: a stable penalty for them (SFS 0.5
  // with E_L rings and chatters, as the airbag impactor test found for fabric).
  deck += "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n" + cols({"1", "2", "3", "3"}) +
          cols({f(kMu), f(kMu), "0.0", "0.0", "20.0"}) + cols({"0.1", "0.1", f(kThk), f(kThk)});
  // Left foot: 1 kN down (ramped over 2 ms), split 1/6 1/3 1/3 1/6 over its nodes; right foot:
  // pulled down at 1 mm/ms after 3 ms (ramp 3-5 ms); both held in x and y.
  deck += "*DEFINE_CURVE\n" + cols({"21"}) + cols({"0.0", "0.0"}, 20) + cols({"2.0", f(-kFin)}, 20) +
          cols({"1.0e6", f(-kFin)}, 20);
  deck += "*DEFINE_CURVE\n" + cols({"22"}) + cols({"0.0", "0.0"}, 20) + cols({"3.0", "0.0"}, 20) +
          cols({"5.0", "-1.0"}, 20) + cols({"1.0e6", "-1.0"}, 20);
  deck += "*LOAD_NODE_POINT\n";
  for (int j = 0; j <= kNy; ++j)
    deck += cols({std::to_string(node(0, j)), "3", "21",
                  fmt::format("{:.6f}", (j == 0 || j == kNy) ? 1.0 / (2 * kNy) : 1.0 / kNy)});
  deck += "*BOUNDARY_SPC_NODE\n";
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(node(0, j)), "0", "1", "1", "0"});
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(node(ni, j)), "0", "1", "1", "0"});
  deck += "*BOUNDARY_PRESCRIBED_MOTION_NODE\n";
  for (int j = 0; j <= kNy; ++j) deck += cols({std::to_string(node(ni, j)), "3", "0", "22"});
  deck += "*END\n";
  test::TempDir d;
  const Model m = test::read_text(d, deck);
  Simulation sim(m);
  const BeltElements& be = m.belts.elements;
  // Tension of a strand: the forces of the internal edges of its middle row.
  auto strand = [&](const SbtoutSample& s, int row) {
    double t = 0.0;
    for (std::size_t e = 0; e < be.size(); ++e)
      if (be.nodes[e][0] / (kNy + 1) == row) t += s.belt_force[e];
    return t;
  };
  double in = 0.0, out = 0.0;
  int samples = 0;
  const auto foot = static_cast<std::size_t>(node(0, 0) - 1);
  const double z0 = sim.coordinates()[3 * foot + 2];
  while (!sim.finished()) {
    sim.step();
    if (sim.time() > 12.0) {  // sliding since ~9 ms
      const SbtoutSample s = sim.belts().sample(sim.time());
      in += strand(s, kNs / 2), out += strand(s, ni - kNs / 2), ++samples;
    }
  }
  in /= samples, out /= samples;
  const double slid = sim.coordinates()[3 * foot + 2] - z0;
  std::printf(
      "2D belt over a cylinder: held strand %.5f kN, pulled strand %.5f kN, ratio %.5f (exp(mu pi) %.5f), slid %.3f "
      "mm\n",
      in, out, out / in, std::exp(kMu * std::numbers::pi), slid);
  EXPECT_GT(slid, 5.0);  // the belt slides over the cylinder (16 mm pulled after the ramp, some into stretch)
  EXPECT_NEAR(in / kFin, 1.0, 0.02);
  EXPECT_NEAR(out / in / std::exp(kMu * std::numbers::pi), 1.0, 0.02);
}

}  // namespace
}  // namespace hbm
