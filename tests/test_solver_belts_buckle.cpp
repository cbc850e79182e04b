// *ELEMENT_SEATBELT_PRETENSIONER SBPRTY 9 (energy vs time, buckle or anchor
// pretensioner) through the whole solver: the buckle cable, an *ELEMENT_DISCRETE
// spring (k = 1 kN/mm) from the held anchor node 1 to the belt end node 2 (1 g),
// and the belt, a stiff elastic link (K = 9 kN/mm) from node 2 to the held node 3.
// Shortening the cable's free length by s moves node 2 by u = k s / (k + K)
// toward the anchor; the system stores 1/2 k (s - u)^2 + 1/2 K u^2 = 1/2 k_eff s^2,
// k_eff = k K / (k + K) = 0.9 kN/mm. Fired at TIME = 1 ms without a sensor; E(t)
// rises linearly to 0.45 J over 50 ms, so s = sqrt(2 E / k_eff) = 1 mm.
// mm, ms, kg, kN (kN mm = J).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "solver/simulation.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;

constexpr double kE = 0.45, kCable = 1.0, kLink = 9.0, kEff = kCable * kLink / (kCable + kLink);
/// The ringing the onset leaves in the 1 g end (s rises as sqrt(t), fastest at first) cannot
/// exceed the equilibrium's move over the first period 2 pi / omega (omega = 100 rad/ms):
/// k / (k + K) s(2 pi / omega) = 0.1 sqrt(2 E 0.0628 / (50 k_eff)) = 3.5e-3 mm.
const double kRingBound = kCable / (kCable + kLink) * std::sqrt(2.0 * kE * (2.0 * M_PI / 100.0) / 50.0 / kEff);

/// The rig; `cable` is the cable's material (part 1), `offset` its OFFSET, `lmtpin`
/// and `lmtfrc` the pretensioner's card-2 limits.
std::string buckle_deck(const std::string& cable, const char* offset, const char* lmtpin, const char* lmtfrc = "0.0") {
  // TSSFAC 0.5: node 2 sees both springs, omega = sqrt((k + K) / m) = 100 rad/ms; the link's
  // element step 2 sqrt(m / K) = 0.021 ms gives dt = 0.0105 ms, omega dt = 1.05 (stable below 2).
  std::string s = "*KEYWORD\n*CONTROL_TERMINATION\n" + cols({"61.0"}) + "*CONTROL_TIMESTEP\n" + cols({"0.0", "0.5"}) +
                  "*NODE\n" + test::node_line(1, 0, 0, 0, 7) + test::node_line(2, 10, 0, 0, 5) +
                  test::node_line(3, 20, 0, 0, 7);
  s += "*ELEMENT_MASS\n" + cols({"1", "2"}, 8).substr(0, 16) + cols({"1e-3"}, 16);
  const auto discrete = [](const char* id, const char* pid, const char* n1, const char* n2, const char* off) {
    return cols({id, pid, n1, n2, "0"}, 8).substr(0, 40) + cols({"1.0"}, 16).substr(0, 16) + cols({"0"}, 8).substr(0, 8) +
           cols({off}, 16);
  };
  s += "*ELEMENT_DISCRETE\n" + discrete("5", "1", "1", "2", offset) + discrete("6", "2", "2", "3", "0.0");
  s += "*PART\ncable\n" + cols({"1", "1", "1"}) + "*PART\nbelt\n" + cols({"2", "1", "2"}) + "*SECTION_DISCRETE\n" +
       cols({"1", "0"}) + cable + "*MAT_SPRING_ELASTIC\n" + cols({"2", "9.0"});
  s += "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"1", "9"}) + cols({"5", "1.0", "3", lmtfrc, lmtpin});
  s += "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "0.0"}, 20) + cols({"50.0", "0.45"}, 20);
  return s + "*END\n";
}

const std::string kLinearCable = "*MAT_SPRING_ELASTIC\n" + cols({"1", "1.0"});
// Tension only: F = k dl for dl > 0, no force when slack (the curve's end slopes extend it).
const std::string kTensionOnlyCable = "*MAT_SPRING_NONLINEAR_ELASTIC\n" + cols({"1", "4"}) + "*DEFINE_CURVE\n" +
                                      cols({"4"}) + cols({"-10.0", "0.0"}, 20) + cols({"0.0", "0.0"}, 20) +
                                      cols({"10.0", "10.0"}, 20);

struct BuckleRun {
  double dt = 0.0;
  double moved_before = 0.0;         ///< largest |x2 - 10| and shortening before the firing time
  double pulled_before = 0.0;
  double first_t = -1.0, first_s = 0.0;  ///< the first cycle at or after firing: its time and shortening
  double done_t = -1.0, done_s = 0.0;    ///< when the stroke ended (state 2) and the shortening then
  double ring = 0.0;                 ///< largest |x2 - (10 - k s / (k + K))| over the last 5 ms (ringing)
  double s = 0.0, x2 = 0.0;          ///< at the end
  double ratio = 0.0, external = 0.0, kinetic = 0.0, internal = 0.0;
};

BuckleRun run(const std::string& deck, double slack = 0.0) {
  test::TempDir d;
  const Model m = test::read_text(d, deck);
  Simulation sim(m);
  BuckleRun r;
  r.dt = sim.next_dt();
  while (!sim.finished()) {
    sim.step();
    const double t = sim.time(), x2 = sim.coordinates()[3], s = sim.belts().pretensioner_pulled(0);
    if (t < 1.0) r.moved_before = std::max(r.moved_before, std::abs(x2 - 10.0)), r.pulled_before = std::max(r.pulled_before, s);
    if (r.first_t < 0.0 && t >= 1.0) r.first_t = t, r.first_s = s;
    if (r.done_t < 0.0 && sim.belts().pretensioner_state(0) == 2) r.done_t = t, r.done_s = s;
    if (t > 56.0) r.ring = std::max(r.ring, std::abs(x2 - (10.0 - kCable * (s - slack) / (kCable + kLink))));
  }
  sim.update_kinetic_energy();
  const Energies& e = sim.energies();
  r.s = sim.belts().pretensioner_pulled(0), r.x2 = sim.coordinates()[3];
  r.ratio = e.ratio(), r.external = e.external_work, r.kinetic = e.kinetic, r.internal = e.internal;
  return r;
}

TEST(SeatbeltPretensionerBuckle, Type9ShortensTheSpringByItsEnergy) {
  const BuckleRun r = run(buckle_deck(kLinearCable, "0.0", "0.0"));
  const double s = std::sqrt(2.0 * kE / kEff);  // 1 mm
  std::printf("[ belts ] type 9: s %.7g mm vs %.6g (%.3g %%); done at %.5g ms; ring %.3g mm (bound %.3g); x2 %.6g; "
              "ratio 1 %+.3g; external %.9g J vs %.6g; KE %.3g IE %.9g\n",
              r.s, s, 100.0 * (r.s / s - 1.0), r.done_t, r.ring, kRingBound, r.x2, r.ratio - 1.0, r.external, kE,
              r.kinetic, r.internal);
  // Nothing before the firing time: exact (no force changed).
  EXPECT_EQ(r.moved_before, 0.0);
  EXPECT_EQ(r.pulled_before, 0.0);
  // 0.5 %: the closed form is quasi-static; the energy the onset leaves ringing in the 1 g
  // end (E rises as t, s as sqrt(t): fast at first) is of order 1e-4 of E, and the work the
  // pretensioner counts is the element pass's own trapezoid, so E is met to one cycle's
  // increment (E dt / 50 ms = 1e-4 of E).
  EXPECT_NEAR(r.s, s, 0.005 * s);
  // The stroke ends on the first cycle at or past the curve's end (t = 51 ms), and the
  // spring keeps its shortened free length after it (locked): exact.
  EXPECT_NEAR(r.done_t, 51.0, r.dt);
  EXPECT_EQ(r.s, r.done_s);
  // The belt end sits where the two springs balance, u = k s / (k + K), to the onset's ringing.
  EXPECT_LT(r.ring, kRingBound);
  // The energy the pretensioner delivered is booked as external work: it matches E to
  // 1e-3 (one cycle's increment and the last cycle's estimate) and the balance holds to 1 %.
  EXPECT_NEAR(r.external, kE, 1e-3 * kE);
  EXPECT_NEAR(r.ratio, 1.0, 0.01);
}

TEST(SeatbeltPretensionerBuckle, Type9SlackSpringShortensByItsSlackFirst) {
  // A tension-only cable 2 mm slack (OFFSET -2): no work is taken while slack, so the first
  // cycle after firing shortens it by the slack (and a little), and the end is 2 + 1 mm.
  const BuckleRun r = run(buckle_deck(kTensionOnlyCable, "-2.0", "0.0"), 2.0);
  const double s = 2.0 + std::sqrt(2.0 * kE / kEff);
  // The first cycle's shortening q past the slack: the trapezoid of the cable's force over it,
  // 1/2 (0 + k (q - 2)) q, makes up E(first_t - 1): q = 1 + sqrt(1 + 2 E(first_t - 1) / k).
  const double dE = kE * (r.first_t - 1.0) / 50.0, q = 1.0 + std::sqrt(1.0 + 2.0 * dE / kCable);
  std::printf("[ belts ] type 9 slack: first cycle (%.5g ms) s %.10g vs %.10g; s %.7g vs %.6g "
              "(%.3g %% of the taut part); ratio 1 %+.3g\n",
              r.first_t, r.first_s, q, r.s, s, 100.0 * (r.s - s) / (s - 2.0), r.ratio - 1.0);
  EXPECT_NEAR(r.first_s, q, 1e-12);  // the bisection's round-off
  EXPECT_EQ(r.moved_before, 0.0);
  // 0.5 % of the taut part: as above, and the slack transit's trapezoid books at most the
  // first cycle's energy (2e-4 of E).
  EXPECT_NEAR(r.s, s, 0.005 * (s - 2.0));
  EXPECT_NEAR(r.ratio, 1.0, 0.01);  // the energy balance, as above
}

TEST(SeatbeltPretensionerBuckle, Type9LmtpinEndsTheStroke) {
  // LMTPIN 0.6 mm: the stroke stops there, when 1/2 k_eff 0.6^2 = 0.162 J of the curve is
  // reached: 18 ms after firing (t = 19 ms); the spring keeps that free length after it.
  const BuckleRun r = run(buckle_deck(kLinearCable, "0.0", "0.6"));
  std::printf("[ belts ] type 9 LMTPIN: s %.12g, done at %.5g ms (closed form 19), x2 %.6g vs %.6g; ratio 1 %+.3g\n",
              r.s, r.done_t, r.x2, 10.0 - 0.06, r.ratio - 1.0);
  EXPECT_NEAR(r.s, 0.6, 1e-12);      // clamped at LMTPIN (round-off of the sum of shortenings)
  EXPECT_EQ(r.s, r.done_s);          // locked after it: exact
  EXPECT_NEAR(r.done_t, 19.0, 0.05);  // a cycle (0.01 ms) plus the onset's ringing energy (1e-4 E: 2e-3 ms)
  EXPECT_NEAR(r.x2, 10.0 - 0.06, kRingBound);  // at u = k s / (k + K) to the onset's ringing, as above
  EXPECT_NEAR(r.ratio, 1.0, 0.01);
}

TEST(SeatbeltPretensionerBuckle, Type9NeedsASpringWithStiffness) {
  // A damper as the cable: nothing to shorten against; refused at setup naming SBRID.
  test::TempDir d;
  const Model m = test::read_text(d, buckle_deck("*MAT_DAMPER_VISCOUS\n" + cols({"1", "0.1"}), "0.0", "0.0"));
  try {
    Simulation sim(m);
    FAIL() << "a damper as SBPRTY 9's spring was accepted";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("SBRID 5 is not a translational *ELEMENT_DISCRETE spring with stiffness"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace hbm
