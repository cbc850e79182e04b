// Seat belt keywords (*MAT_SEATBELT, *SECTION_SEATBELT, *ELEMENT_SEATBELT,
// _SLIPRING, _RETRACTOR, _SENSOR, _PRETENSIONER): fields, resolution, errors.
#include <fmt/format.h>
#include <gtest/gtest.h>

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
std::string belt_deck(const std::string& extra = "", const std::string& mat = "",
                      const std::string& ring = "", const std::string& elements = "") {
  std::string s = "*KEYWORD\n*NODE\n" + node_line(1, 0, 0, 0) + node_line(2, 10, 0, 0) + node_line(3, 20, 0, 0) +
                  node_line(4, 20, 10, 0);
  s += curve(7, {{"0.0", "0.0"}, {"0.1", "10.0"}});
  s += curve(8, {{"0.0", "0.0"}, {"13.0", "0.013"}, {"54.0", "0.050"}, {"55.0", "1.050"}});
  s += curve(9, {{"0.0", "0.0"}, {"5.0", "20.0"}});
  s += "*PART\nbelt\n" + cols({"1", "3", "4"});
  s += "*SECTION_SEATBELT\n" + cols({"3", "1.5", "1.2"});
  s += "*MAT_SEATBELT\n" + (mat.empty() ? cols({"4", "1e-5", "7", "0", "5.0", "2.0", "0.1"}) : mat);
  s += "*ELEMENT_SEATBELT\n" +
       (elements.empty() ? elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") + elem("3", "1", "3", "4", "0", "2.5")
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
  // 2D belt elements (N3, N4).
  e = errors_of(d, belt_deck("", "", "", elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") +
                                            elem("3", "1", "3", "4", "0", "0.0", "2", "1")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "n3", "2D")) << test::dump(e);
  // Orientation-dependent friction on the slipring.
  e = errors_of(d, belt_deck("", "", cols({"1", "2", "3", "0.3", "3", "", "", "4"}) + cols({"0.5"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "k", "not computed")) << test::dump(e);
  // Pretensioner types that are not computed (6, 7, 9), and limits on the types they do not apply to.
  for (const char* t : {"6", "7", "9"}) {
    e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", t, "1"}) + cols({"1", "0.5", "9"})));
    EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbprty", fmt::format("SBPRTY {} is not computed", t)))
        << test::dump(e);
  }
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "1", "1"}) + cols({"1", "0.5", "9", "2.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "lmtfrc", "SBPRTY 5 and 8 only")) << test::dump(e);
  // SBPRTY 2/3 name an *ELEMENT_DISCRETE spring: a retractor id that is no spring is refused.
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "3", "1"}) + cols({"1", "0.5"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_PRETENSIONER", "sbrid", "*ELEMENT_DISCRETE 1")) << test::dump(e);
}

TEST(DeckBelts, RetractorFindsItsStoredElements) {
  // LFED 10 (the default deck's retractor): the zero-length elements chained from the retractor
  // node 1 (nodes 5 and 6 at its place) are stored on its spool, in feed order; element 6 has
  // length, so the chain ends before it.
  TempDir d;
  const std::string nodes = "*NODE\n" + node_line(5, 0, 0, 0) + node_line(6, 0, 0, 0) + node_line(7, -5, 0, 0);
  const Model m = read_text(d, belt_deck(nodes, "", "", elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") +
                                                             elem("3", "1", "3", "4", "0", "2.5") + elem("4", "1", "1", "5") +
                                                             elem("5", "1", "5", "6") + elem("6", "1", "6", "7")));
  ASSERT_EQ(m.belts.retractors.size(), 1u);
  EXPECT_EQ(m.belts.retractors[0].stored, (std::vector<int>{3, 4}));
}

TEST(DeckBelts, PretensionerTypesFiveAndEightWithLimits) {
  TempDir d;
  const Model m = test::read_text(d, belt_deck("*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"2", "5", "1"}) +
                                               cols({"1", "0.5", "9", "2.5", "30.0"}) +
                                               "*ELEMENT_SEATBELT_PRETENSIONER\n" + cols({"3", "8", "1"}) +
                                               cols({"1", "0.5", "9", "3.0"})));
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
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SLIPRING", "sbid1", "does not have the slipring node 4")) << test::dump(e);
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
  e = errors_of(d, belt_deck("*PART\nother\n" + cols({"2", "3", "40"}) + "*MAT_ELASTIC\n" + cols({"40", "1e-6", "1.0", "0.3"})));
  EXPECT_TRUE(has_error(e, 0, "*PART", "mid", "needs a *MAT_SEATBELT")) << test::dump(e);
  // Negative slack.
  e = errors_of(d, belt_deck("", "", "", elem("1", "1", "1", "2", "1") + elem("2", "1", "2", "3") + elem("3", "1", "3", "4", "0", "-1.0")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "slen", "must not be negative")) << test::dump(e);
  // A zero-length element that is not on a retractor's spool (at the ring node 3, not the retractor node 1).
  e = errors_of(d, belt_deck("*NODE\n" + node_line(5, 20, 0, 0) + "*ELEMENT_SEATBELT\n" + elem("6", "1", "3", "5")));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT", "n2", "is not stored on a retractor")) << test::dump(e);
  // Sensor type out of range.
  e = errors_of(d, belt_deck("*ELEMENT_SEATBELT_SENSOR\n" + cols({"2", "7"}) + cols({"1.0"})));
  EXPECT_TRUE(has_error(e, 0, "*ELEMENT_SEATBELT_SENSOR", "sbstyp", "SBSTYP 7")) << test::dump(e);
}

}  // namespace
}  // namespace hbm
