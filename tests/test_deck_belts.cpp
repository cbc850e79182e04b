// Seat belt keywords (*MAT_SEATBELT, *SECTION_SEATBELT, *ELEMENT_SEATBELT,
// _SLIPRING, _RETRACTOR, _SENSOR, _PRETENSIONER): fields, resolution, errors.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>

#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;
using test::errors_of;
using test::has_error;
using test::node_line;
using test::read_text;
using test::TempDir;

std::string curve(int id, std::initializer_list<std::pair<const char*, const char*>> pts) {
  std::string s = "*DEFINE_CURVE\n" + cols({std::to_string(id)});
  for (const auto& [x, y] : pts) s += cols({x, y}, 20);
  return s;
}

std::string elem(const char* eid, const char* pid, const char* n1, const char* n2, const char* sbrid = "0",
                 const char* slen = "0.0", const char* n3 = "", const char* n4 = "") {
  const std::string a = cols({eid, pid, n1, n2, sbrid}, 8), b = cols({slen}, 16);
  return a.substr(0, a.size() - 1) + b.substr(0, b.size() - 1) + cols({n3, n4}, 8);
}

/// A belt from the retractor node 1 over the ring node 3 to node 4.
std::string belt_deck(const std::string& extra = "", const std::string& mat = "", const std::string& ring = "",
                      const std::string& elements = "") {
  std::string s = "*KEYWORD\n*NODE\n" + node_line(1, 0, 0, 0) + node_line(2, 10, 0, 0) + node_line(3, 20, 0, 0) +
                  node_line(4, 20, 10, 0);
  s += curve(7, {{"0.0", "0.0"}, {"0.1", "10.0"}});
  s += curve(8, {{"0.0", "0.0"}, {"13.0", "0.013"}, {"54.0", "0.050"}, {"55.0", "1.050"}});
  s += curve(9, {{"0.0", "0.0"}, {"5.0", "20.0"}});
  s += "*PART\nbelt\n" + cols({"1", "3", "4"});
  s += "*SECTION_SEATBELT\n" + cols({"3", "1.5", "1.2"});
  s += "*MAT_SEATBELT\n" + (mat.empty() ? cols({"4", "1e-5", "7", "0", "5.0", "2.0", "0.1"}) : mat);
  s += "*ELEMENT_SEATBELT\n" + (elements.empty() ? elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") +
                                                       elem("3", "1", "3", "4", "0", "2.5")
                                                 : elements);
  s += "*ELEMENT_SEATBELT_SENSOR\n" + cols({"1", "3"}) + cols({"2.0"});
  s += "*ELEMENT_SEATBELT_RETRACTOR\n" + cols({"1", "1", "1", "1"}) + cols({"0.5", "3.0", "8", "0", "10.0"});
  s += "*ELEMENT_SEATBELT_SLIPRING\n" + (ring.empty() ? cols({"1", "2", "3", "0.3", "3", "", "0.35"}) : ring);
  s += "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"1", "1", "1"}) + cols({"1", "0.5", "9"});
  return s + extra + "*END\n";
}

TEST(DeckBelts, FieldsAndResolution) {
  TempDir d;
  const Model m = read_text(d, belt_deck());
  const ModelBelts& b = m.belts;
  ASSERT_EQ(b.materials.size(), 1u);
  EXPECT_EQ(b.materials[0].id, 4);
  EXPECT_DOUBLE_EQ(b.materials[0].mpul, 1e-5);
  EXPECT_DOUBLE_EQ(b.materials[0].lmin, 5.0);
  EXPECT_DOUBLE_EQ(b.materials[0].cse, 2.0);
  EXPECT_DOUBLE_EQ(b.materials[0].damp, 0.1);
  EXPECT_GE(b.materials[0].load_curve, 0);
  EXPECT_EQ(b.materials[0].unload_curve, -1);
  ASSERT_EQ(b.sections.size(), 1u);
  EXPECT_DOUBLE_EQ(b.sections[0].area, 1.5);
  ASSERT_EQ(b.parts.size(), 1u);
  EXPECT_EQ(b.parts[0].first, 0);
  EXPECT_EQ(b.parts[0].second, 0);
  ASSERT_EQ(b.elements.size(), 3u);
  EXPECT_EQ(b.elements.part_index[2], 0);
  EXPECT_EQ(b.elements.nodes[2][0], 2);  // node 3 -> index 2
  EXPECT_DOUBLE_EQ(b.elements.slen[2], 2.5);
  ASSERT_EQ(b.retractors.size(), 1u);
  const BeltRetractor& r = b.retractors[0];
  EXPECT_EQ(r.node, 0);
  EXPECT_EQ(r.element, 0);
  ASSERT_EQ(r.sensors.size(), 1u);
  EXPECT_DOUBLE_EQ(r.tdel, 0.5);
  EXPECT_DOUBLE_EQ(r.pull, 3.0);
  EXPECT_DOUBLE_EQ(r.lfed, 10.0);
  EXPECT_GE(r.load_curve, 0);
  ASSERT_EQ(b.sensors.size(), 1u);
  EXPECT_EQ(b.sensors[0].type, BeltSensor::Type::time);
  EXPECT_DOUBLE_EQ(b.sensors[0].time, 2.0);
  ASSERT_EQ(b.sliprings.size(), 1u);
  EXPECT_EQ(b.sliprings[0].element1, 1);
  EXPECT_EQ(b.sliprings[0].element2, 2);
  EXPECT_EQ(b.sliprings[0].node, 2);
  EXPECT_DOUBLE_EQ(b.sliprings[0].fc, 0.3);
  EXPECT_DOUBLE_EQ(b.sliprings[0].fcs, 0.35);
  EXPECT_DOUBLE_EQ(b.sliprings[0].ltime, 1e20);
  ASSERT_EQ(b.pretensioners.size(), 1u);
  EXPECT_EQ(b.pretensioners[0].type, BeltPretensioner::Type::pull_in);
  EXPECT_EQ(b.pretensioners[0].retractor, 0);
  EXPECT_DOUBLE_EQ(b.pretensioners[0].time, 0.5);
}

TEST(DeckBelts, RefusesWhatIsNotComputed) {
  TempDir d;
  // E (bending card) on *MAT_SEATBELT.
  auto e = errors_of(d, belt_deck("", cols({"4", "1e-5", "7", "0", "5.0", "", "", "200."})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT", "e", "not computed")) << test::dump(e);
  // A 2D belt element (N3, N4) in a part whose material is a 1D *MAT_SEATBELT.
  e = errors_of(d, belt_deck("", "", "",
                             elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") +
                                 elem("3", "1", "3", "4", "0", "0.0", "2", "1")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "pid", "*MAT_SEATBELT_2D")) << test::dump(e);
  // Orientation-dependent friction on the slipring.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "0.3", "3", "", "", "4"}) + cols({"0.5"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "k", "not computed")) << test::dump(e);
  // Pretensioner types that are not computed (6, 7), and limits on the types they do not apply to.
  for (const char* t : {"6", "7"}) {
    e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", t, "1"}) + cols({"1", "0.5", "9"})));
    EXPECT_TRUE(
        has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbprty", fmt::format("SBPRTY {} is not computed", t)))
        << test::dump(e);
  }
  e = errors_of(d,
                belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "1", "1"}) + cols({"1", "0.5", "9", "2.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "lmtfrc", "SBPRTY 4, 5 and 8 here")) << test::dump(e);
  // SBPRTY 2/3 name an *ELEMENT_DISCRETE spring: a retractor id that is no spring is refused.
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "3", "1"}) + cols({"1", "0.5"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbrid", "*ELEMENT_DISCRETE 1")) << test::dump(e);
}

/// A translational spring *ELEMENT_DISCRETE 6 (nodes 2-3) of part 2 beside the belt.
const std::string kSpring = "*ELEMENT_DISCRETE\n" + cols({"6", "2", "2", "3"}, 8) + "*PART\ncable\n" + cols({"2", "5", "6"}) +
                            "*SECTION_DISCRETE\n" + cols({"5", "0"}) + "*MAT_SPRING_ELASTIC\n" + cols({"6", "1.0"});

TEST(DeckBelts, Type9BuckleSpringPretensioner) {
  // SBPRTY 9 (energy vs time, buckle or anchor): SBRID is the spring, PTLCID the energy curve,
  // LMTPIN the shortening limit.
  TempDir d;
  const Model m =
      read_text(d, belt_deck(kSpring + "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "9"}) +
                             cols({"6", "0.25", "9", "0.0", "4.0"})));
  ASSERT_EQ(m.belts.pretensioners.size(), 2u);
  const BeltPretensioner& p = m.belts.pretensioners[1];
  EXPECT_EQ(p.type, BeltPretensioner::Type::energy_spring);
  EXPECT_TRUE(p.acts_on_spring());
  EXPECT_FALSE(p.switches_spring());
  EXPECT_EQ(p.discrete, 0);
  EXPECT_EQ(p.retractor, -1);
  EXPECT_GE(p.curve, 0);
  EXPECT_DOUBLE_EQ(p.time, 0.25);
  EXPECT_DOUBLE_EQ(p.lmtpin, 4.0);
  // SBRID must be an *ELEMENT_DISCRETE: the retractor 1 is not.
  auto e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "9"}) + cols({"1", "0.0", "9"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbrid", "*ELEMENT_DISCRETE 1 (the spring of SBPRTY 2, 3 and 9)"))
      << test::dump(e);
  // The energy curve is required.
  e = errors_of(d, belt_deck(kSpring + "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "9"}) + cols({"6", "0.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "ptlcid", "is required")) << test::dump(e);
  // LMTFRC: "types 4 through 8" in the field description: refused on 9, naming the field.
  e = errors_of(d, belt_deck(kSpring + "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "9"}) +
                             cols({"6", "0.0", "9", "2.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "lmtfrc", "LMTFRC applies to SBPRTY 4, 5 and 8"))
      << test::dump(e);
}

TEST(DeckBelts, RetractorFindsItsStoredElements) {
  // LFED 10 (the default deck's retractor): the zero-length elements chained from the retractor
  // node 1 (nodes 5 and 6 at its place) are stored on its spool, in feed order; element 6 has
  // length, so the chain ends before it.
  TempDir d;
  const std::string nodes = "*NODE\n" + node_line(5, 0, 0, 0) + node_line(6, 0, 0, 0) + node_line(7, -5, 0, 0);
  const Model m = read_text(
      d, belt_deck(nodes, "", "",
                   elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") + elem("3", "1", "3", "4", "0", "2.5") +
                       elem("4", "1", "1", "5") + elem("5", "1", "5", "6") + elem("6", "1", "6", "7")));
  ASSERT_EQ(m.belts.retractors.size(), 1u);
  EXPECT_EQ(m.belts.retractors[0].stored, (std::vector<int>{3, 4}));
}

TEST(DeckBelts, PretensionerTypesFiveAndEightWithLimits) {
  TempDir d;
  const Model m = test::read_text(
      d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "5", "1"}) + cols({"1", "0.5", "9", "2.5", "30.0"}) +
                   "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"3", "8", "1"}) + cols({"1", "0.5", "9", "3.0"})));
  const auto& p = m.belts.pretensioners;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1].type, BeltPretensioner::Type::pull_in_limited);
  EXPECT_EQ(p[1].lmtfrc, 2.5);
  EXPECT_EQ(p[1].lmtpin, 30.0);
  EXPECT_EQ(p[2].type, BeltPretensioner::Type::energy);
  EXPECT_EQ(p[2].lmtfrc, 3.0);
  EXPECT_EQ(p[2].retractor, 0);
}

TEST(DeckBelts, BadValuesAndIdsNameTheField) {
  TempDir d;
  auto e = errors_of(d, belt_deck("", cols({"4", "0.0", "7"})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT", "mpul", "must be > 0")) << test::dump(e);
  e = errors_of(d, belt_deck("", cols({"4", "1e-5", "77"})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT", "llcid", "curve 77 is not defined")) << test::dump(e);
  // The slipring node is not on element 2.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "0.3", "4"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "sbid1", "does not have the slipring node 4"))
      << test::dump(e);
  // Unknown element of a slipring.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "9", "0.3", "3"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "sbid2", "element 9 is not defined")) << test::dump(e);
  // Unknown sensor of a retractor.
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_RETRACTOR\n" + cols({"2", "4", "3", "5"}) + cols({"0", "0", "8"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "sid1", "SENSOR 5 is not defined")) << test::dump(e);
  // A belt element on a part that is not a belt part.
  e = errors_of(d, belt_deck("*PART\nother\n" + cols({"2", "30", "4"}) + "*SECTION_SHELL\n" + cols({"30", "2"}) +
                             cols({"1.0", "1.0", "1.0", "1.0"}) + "*ELEMENT_SEATBELT\n" + elem("5", "2", "1", "3")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "pid", "not a seat-belt part")) << test::dump(e);
  // A belt part whose material is not *MAT_SEATBELT.
  e = errors_of(
      d, belt_deck("*PART\nother\n" + cols({"2", "3", "40"}) + "*MAT_ELASTIC\n" + cols({"40", "1e-6", "1.0", "0.3"})));
  EXPECT_TRUE(has_error(e, 0, "*PART", "mid", "needs a *MAT_SEATBELT")) << test::dump(e);
  // Negative slack.
  e = errors_of(
      d, belt_deck("", "", "",
                   elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") + elem("3", "1", "3", "4", "0", "-1.0")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "slen", "must not be negative")) << test::dump(e);
  // A zero-length element that is not on a retractor's spool (at the ring node 3, not the retractor node 1).
  e = errors_of(d, belt_deck("*NODE\n" + node_line(5, 20, 0, 0) + "*ELEMENT_SEATBELT\n" + elem("6", "1", "3", "5")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "n2", "is not stored on a retractor")) << test::dump(e);
  // Sensor type out of range.
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_SENSOR\n" + cols({"2", "7"}) + cols({"1.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SENSOR", "sbstyp", "SBSTYP 7")) << test::dump(e);
}

TEST(DeckBelts, SlipringFrictionCurves) {
  // FC -9, FCS -7: curves 9 and 7 of the coefficients vs time; card 2 LCNFFD 8, LCNFFS 9.
  TempDir d;
  const Model m = read_text(
      d, belt_deck("", "", cols({"1", "2", "3", "-9", "3", "", "-7", "4"}) + cols({"", "", "", "", "", "8", "9"})));
  ASSERT_EQ(m.belts.sliprings.size(), 1u);
  const BeltSlipring& s = m.belts.sliprings[0];
  EXPECT_EQ(s.fc, 0.0);
  EXPECT_EQ(s.fcs, 0.0);
  ASSERT_GE(s.fc_curve, 0);
  ASSERT_GE(s.fcs_curve, 0);
  ASSERT_GE(s.nffd_curve, 0);
  ASSERT_GE(s.nffs_curve, 0);
  EXPECT_EQ(m.curves[s.fc_curve].id, 9);
  EXPECT_EQ(m.curves[s.fcs_curve].id, 7);
  EXPECT_EQ(m.curves[s.nffd_curve].id, 8);
  EXPECT_EQ(m.curves[s.nffs_curve].id, 9);
  // Undefined curves name their field.
  auto e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "-77", "3", "", "-78"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "fc", "curve 77 is not defined")) << test::dump(e);
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "fcs", "curve 78 is not defined")) << test::dump(e);
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "0.3", "3", "", "", "4"}) + cols({"", "", "", "", "", "79", "80"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "lcnffd", "curve 79 is not defined")) << test::dump(e);
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "lcnffs", "curve 80 is not defined")) << test::dump(e);
  // A negative FC that is no integer id; a friction curve going negative.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "-9.5", "3"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "fc", "not an integer id")) << test::dump(e);
  e = errors_of(d, belt_deck(curve(21, {{"0.0", "0.3"}, {"1.0", "-0.1"}}), "", cols({"1", "2", "3", "-21", "3"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "fc", "negative friction coefficient")) << test::dump(e);
}

/// A sensor on node 4 and switches 100 and 200 on it; retractor 2 (node 4, element 3) with card 2 `card2`.
std::string limiter(const std::string& card2, const std::string& more = "") {
  return "*SENSOR_DEFINE_NODE\n" + cols({"1", "4", "", "", "", "COORD"}) + "*SENSOR_SWITCH\n" +
         cols({"100", "", "1", "GT", "25.0"}) + cols({"200", "", "1", "GT", "30.0"}) +
         curve(20, {{"100", "4.0"}, {"200", "3.0"}}) + "*ELEMENT_SEATBELT_RETRACTOR\n" + cols({"2", "4", "3"}) + card2 +
         more;
}

TEST(DeckBelts, RetractorLoadLimiter) {
  TempDir d;
  const Model m = read_text(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "20", "1"}))));
  ASSERT_EQ(m.belts.retractors.size(), 2u);
  const BeltRetractor& r = m.belts.retractors[1];
  EXPECT_EQ(r.flopt, 1);
  ASSERT_EQ(r.limit_switches.size(), 2u);
  EXPECT_EQ(m.functions.switches[r.limit_switches[0]].id, 100);
  EXPECT_EQ(m.functions.switches[r.limit_switches[1]].id, 200);
  EXPECT_EQ(r.limit_forces, (std::vector<double>{4.0, 3.0}));
  EXPECT_TRUE(m.belts.retractors[0].limit_switches.empty());
  // An LCFL point naming no *SENSOR_SWITCH, an undefined LCFL curve, an unknown FLOPT.
  auto e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "21"}),
                                          curve(21, {{"100", "4.0"}, {"300", "3.0"}}))));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "lcfl", "*SENSOR_SWITCH 300 is not defined"))
      << test::dump(e);
  e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "99"}))));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "lcfl", "curve 99 is not defined")) << test::dump(e);
  e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "20", "3"}))));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "flopt", "FLOPT 3 is not known")) << test::dump(e);
  // A point whose abscissa is no switch id, one with a force limit <= 0.
  e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "22"}), curve(22, {{"100.5", "4.0"}}))));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "lcfl", "not a *SENSOR_SWITCH id")) << test::dump(e);
  e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "22"}), curve(22, {{"100", "0.0"}}))));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "lcfl", "must be > 0")) << test::dump(e);
  // LCFL as a curve function (of SENSORD switch states): refused by name.
  e = errors_of(d, belt_deck(limiter(cols({"0", "0", "8", "0", "0", "30"}),
                                     "*DEFINE_CURVE_FUNCTION\n" + cols({"30"}) + "SENSORD(1) * 2\n")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "lcfl", "*DEFINE_CURVE_FUNCTION")) << test::dump(e);
}

TEST(DeckBelts, RefusalsSayWhy) {
  TempDir d;
  // DSID and pretensioner types 6, 7, 9: only the manual's remarks describe them.
  auto e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_RETRACTOR\n" + cols({"2", "4", "3", "", "", "", "", "1"}) +
                                  cols({"0", "0", "8"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_RETRACTOR", "dsid", "remarks")) << test::dump(e);
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "6", "1"}) + cols({"1", "0.5", "9"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbprty", "remarks")) << test::dump(e);
  // K and FUNCID: the formula they enter is not given by hbm's sources.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "0.3", "3", "", "", "4"}) + cols({"0.5", "3"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "k", "formula")) << test::dump(e);
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "funcid", "formula")) << test::dump(e);
}

/// A 2 x 2 strip of 2D belt elements (x along the belt, 20 mm long, 10 + 20 mm
/// wide) of part 5 with *MAT_SEATBELT_2D 6; `mat3`/`mat4`: its cards 3 and 4.
std::string belt_2d_deck(const std::string& mat3 = "", const std::string& mat4 = "", const std::string& extra = "",
                         const char* thick = "1.2", bool rotated = false) {
  std::string s = "*KEYWORD\n*NODE\n";
  const double y[3] = {0.0, 10.0, 30.0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += node_line(11 + 3 * i + j, 20.0 * i, y[j], 0.0);
  s += curve(7, {{"0.0", "0.0"}, {"0.1", "10.0"}});  // S = 100 kN
  s += "*PART\nbelt 2D\n" + cols({"5", "4", "6"}) + "*SECTION_SEATBELT\n" + cols({"4", "0.0", thick});
  s += "*MAT_SEATBELT_2D\n" + cols({"6", "6e-5", "7", "0", "", "1"}) + cols({"0.0"}) +
       (mat3.empty() ? cols({"0", "0", "", "", "", "-0.2", "0.25"}) : mat3) + (mat4.empty() ? cols({""}) : mat4);
  s += "*ELEMENT_SEATBELT\n";
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      const int n1 = 11 + 3 * i + j;
      std::array<int, 4> q{n1, n1 + 3, n1 + 4, n1 + 1};  // N1 -> N2 along the belt (x)
      if (rotated) q = {n1 + 1, n1, n1 + 3, n1 + 4};     // N2 -> N3 along the belt
      s += elem(std::to_string(1 + 2 * i + j).c_str(), "5", std::to_string(q[0]).c_str(), std::to_string(q[1]).c_str(),
                "0", "0.0", std::to_string(q[2]).c_str(), std::to_string(q[3]).c_str());
    }
  return s + extra + "*END\n";
}

TEST(DeckBelts, TwoDimensionalBeltBecomesMembranesAndEdgeElements) {
  TempDir d;
  const Model m = read_text(d, belt_2d_deck());
  const ModelBelts& b = m.belts;
  ASSERT_EQ(b.materials.size(), 1u);
  EXPECT_TRUE(b.materials[0].two_d);
  EXPECT_DOUBLE_EQ(b.materials[0].eb, -0.2);
  EXPECT_DOUBLE_EQ(b.materials[0].prba, 0.25);
  EXPECT_DOUBLE_EQ(b.materials[0].cse, 1.0);
  // The four quads are shells of part 5, which now has a shell section (ELFORM 9, THICK) and a fabric.
  ASSERT_EQ(m.shells.size(), 4u);
  EXPECT_EQ(b.shell_elements, (std::vector<int>{0, 1, 2, 3}));
  const Part& part = m.parts[0];
  ASSERT_EQ(part.section_kind, SectionKind::shell);
  const SectionShell& sec = m.shell_sections[static_cast<std::size_t>(part.section_index)];
  EXPECT_EQ(sec.elform, 9);
  EXPECT_DOUBLE_EQ(sec.t[0], 1.2);
  const auto& fp = std::get<MatFabricParams>(m.materials[static_cast<std::size_t>(part.material_index)].params);
  const double W = 30.0, t = 1.2, S = 100.0;  // both rows are 30 mm wide
  EXPECT_DOUBLE_EQ(fp.rho, 6e-5 / (W * t));
  EXPECT_DOUBLE_EQ(fp.ea, 0.0);
  EXPECT_DOUBLE_EQ(fp.eb, 0.2 * S / (W * t));              // |EB| E_L
  EXPECT_DOUBLE_EQ(fp.gab, fp.eb / (2.0 * (1.0 + 0.25)));  // GAB blank: EB / (2 (1 + PRBA))
  EXPECT_DOUBLE_EQ(fp.cse, 1.0);
  // Three strands (y = 0, 10, 30) of two edges each: shares 5/30, 15/30, 10/30 of the belt.
  ASSERT_EQ(b.elements.size(), 6u);
  double total = 0.0;
  for (std::size_t e = 0; e < b.elements.size(); ++e) {
    EXPECT_TRUE(b.elements.is_internal(e));
    const int j = b.elements.nodes[e][0] % 3;  // node index 3 i + j
    EXPECT_DOUBLE_EQ(b.elements.share[e], (j == 0 ? 5.0 : j == 1 ? 15.0 : 10.0) / 30.0) << b.elements.id[e];
    total += b.elements.share[e];
  }
  EXPECT_DOUBLE_EQ(total, 2.0);  // each of the two rows carries the whole belt
  // Ids: 10 EID + 1 for the N1-N2 edge, 10 EID + 3 for N4-N3 (element 1: nodes 11-14 and 12-15).
  EXPECT_EQ(b.elements.id[0], 11);
  EXPECT_EQ(b.elements.id[1], 13);
  EXPECT_DOUBLE_EQ(fp.beta, 0.0);
  // The same strip numbered with N2 -> N3 along the belt: the same strands and shares (the rows
  // across the belt are the narrower family), the fabric's a-axis turned by 90 degrees, edge ids
  // 10 EID + 2 (N2-N3) and 10 EID + 4 (N1-N4).
  const Model rot = read_text(d, belt_2d_deck("", "", "", "1.2", true));
  const auto& rf =
      std::get<MatFabricParams>(rot.materials[static_cast<std::size_t>(rot.parts[0].material_index)].params);
  EXPECT_DOUBLE_EQ(rf.beta, 90.0);
  EXPECT_DOUBLE_EQ(rf.rho, fp.rho);
  ASSERT_EQ(rot.belts.elements.size(), 6u);
  for (std::size_t e = 0; e < 6; ++e) {
    const auto& n = rot.belts.elements.nodes[e];
    EXPECT_EQ(n[1] - n[0], 3) << "an edge along x";  // node index 3 i + j
    const int j = n[0] % 3;
    EXPECT_DOUBLE_EQ(rot.belts.elements.share[e], (j == 0 ? 5.0 : j == 1 ? 15.0 : 10.0) / 30.0);
  }
  EXPECT_EQ(rot.belts.elements.id[0], 12);
  EXPECT_EQ(rot.belts.elements.id[1], 14);
  // GAB given.
  const Model g = read_text(d, belt_2d_deck("", cols({"0.05"})));
  EXPECT_DOUBLE_EQ(
      std::get<MatFabricParams>(g.materials[static_cast<std::size_t>(g.parts[0].material_index)].params).gab, 0.05);
}

TEST(DeckBelts, TwoDimensionalBeltRefusals) {
  TempDir d;
  auto e = errors_of(d, belt_2d_deck(cols({"0", "1"})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT_2D", "form", "FORM")) << test::dump(e);
  e = errors_of(d, belt_2d_deck(cols({"0", "0", "200."})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT_2D", "ecoat", "coating")) << test::dump(e);
  e = errors_of(d, belt_2d_deck(cols({"0", "0", "", "", "", "0.0"}) + cols({""})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT_2D", "eb", "EB")) << test::dump(e);
  e = errors_of(d, belt_2d_deck("", cols({"-1.0"})));
  EXPECT_TRUE(has_error(e, 0, "*MAT_SEATBELT_2D", "gab", "GAB")) << test::dump(e);
  e = errors_of(d, belt_2d_deck("", "", "", "0.0"));
  EXPECT_TRUE(has_error(e, 0, "*SECTION_SEATBELT", "thick", "THICK > 0")) << test::dump(e);
  // N3 without N4; a retractor or slack on a 2D element.
  e = errors_of(d, belt_2d_deck("", "", "*ELEMENT_SEATBELT\n" + elem("9", "5", "11", "14", "0", "0.0", "15")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "n4", "both N3 and N4")) << test::dump(e);
  e = errors_of(d, belt_2d_deck("", "", "*ELEMENT_SEATBELT\n" + elem("9", "5", "11", "14", "1", "0.0", "15", "12")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "sbrid", "retractors")) << test::dump(e);
  e = errors_of(d, belt_2d_deck("", "", "*ELEMENT_SEATBELT\n" + elem("9", "5", "11", "14", "0", "2.0", "15", "12")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "slen", "slack")) << test::dump(e);
  // An *ELEMENT_SHELL in the 2D belt part.
  e = errors_of(d, belt_2d_deck("", "", "*ELEMENT_SHELL\n" + cols({"90", "5", "11", "14", "15", "12"}, 8)));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SHELL", "pid", "seat-belt part")) << test::dump(e);
  // An internal edge id that another belt element has (10 EID + 1 = 11).
  e = errors_of(
      d,
      belt_2d_deck("", "", "*NODE\n" + node_line(40, 0, 50, 0) + "*ELEMENT_SEATBELT\n" + elem("11", "5", "11", "40")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "eid", "10 EID + 1 to 4")) << test::dump(e);
}

}  // namespace
}  // namespace hbm
