// *AIRBAG_SIMPLE_AIRBAG_MODEL, *AIRBAG_WANG_NEFSKE (_ID, _POP, _JETTING):
// fields and defaults into Model::airbags, the surface from a segment set
// checked closed and consistently oriented (inward normals reversed with a
// warning, open or inconsistent surfaces refused), and bad input named by
// file, line, keyword and field.

#include <gtest/gtest.h>

#include <algorithm>

#include "solver/segment_geometry.hpp"
#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;
using test::errors_of;
using test::has_error;
using test::read_text;
using test::TempDir;

// The outward faces of the unit cube of test::cube_nodes.
const char* const kFaces[6][4] = {{"1", "4", "3", "2"}, {"5", "6", "7", "8"}, {"1", "2", "6", "5"},
                                  {"2", "3", "7", "6"}, {"3", "4", "8", "7"}, {"4", "1", "5", "8"}};

// Nodes, the 6-face segment set 10 (face `reverse_one` reversed, `drop` left
// out; -1: none; all reversed with `inward`), curve 3.
std::string base(int reverse_one = -1, int drop = -1, bool inward = false) {
  std::string s = "*KEYWORD\n" + test::cube_nodes() + "*SET_SEGMENT\n" + cols({"10"});
  for (int f = 0; f < 6; ++f) {
    if (f == drop) continue;
    const auto& q = kFaces[f];
    s += (f == reverse_one) != inward ? cols({q[0], q[3], q[2], q[1]}) : cols({q[0], q[1], q[2], q[3]});
  }
  return s + "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "0.0"}, 20) + cols({"1.0", "2.0"}, 20);
}
int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

const std::string kSimple = "*AIRBAG_SIMPLE_AIRBAG_MODEL\n" + cols({"10"}) +
                            cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"});

double volume(const Model& m, const Airbag& ab) {
  double v = 0.0;
  for (const auto& s : ab.segments) v += segment_volume(m.coordinates.data(), s);
  return v;
}

TEST(DeckAirbag, SimpleModelFields) {
  TempDir d;
  const Model m = read_text(d, base() + kSimple + cols({"3"}) + "*END\n");
  ASSERT_EQ(m.airbags.bags.size(), 1u);
  const Airbag& ab = m.airbags.bags[0];
  EXPECT_EQ(ab.kind, Airbag::Kind::simple);
  EXPECT_EQ(ab.id, 1);  // no _ID: the position
  EXPECT_EQ(ab.keyword, "*AIRBAG_SIMPLE_AIRBAG_MODEL");
  EXPECT_EQ(ab.cv, 718.0);
  EXPECT_EQ(ab.cp, 1005.0);
  EXPECT_EQ(ab.t_inflator, 600.0);
  EXPECT_EQ(ab.mdot_curve, 0);
  EXPECT_EQ(ab.vent_coef, 0.7);
  EXPECT_EQ(ab.vent_area, 0.002);
  EXPECT_EQ(ab.vent_coef_curve, -1);
  EXPECT_EQ(ab.pe, 1.0e5);
  EXPECT_EQ(ab.ro, 1.2);
  EXPECT_EQ(ab.outflow_curve, 0);  // LOU 3
  EXPECT_EQ(ab.segments.size(), 6u);
  EXPECT_FALSE(ab.flipped);
  EXPECT_NEAR(volume(m, ab), 1.0, 1e-15);
  EXPECT_EQ(ab.loc.line, lines(base()) + 2);
}

TEST(DeckAirbag, SimpleModelCurvesOfAbsolutePressure) {
  TempDir d;
  const Model m = read_text(d, base() + "*AIRBAG_SIMPLE_AIRBAG_MODEL_ID\n" + "        12driver\n" +
                                   cols({"10"}) + cols({"718.0", "1005.0", "600.0", "3", "-3", "-3.0", "1.0e5", "1.2"}) +
                                   "*END\n");
  const Airbag& ab = m.airbags.bags.at(0);
  EXPECT_EQ(ab.id, 12);
  EXPECT_EQ(ab.title, "driver");
  EXPECT_EQ(ab.vent_coef_curve, 0);
  EXPECT_EQ(ab.vent_area_curve, 0);
}

TEST(DeckAirbag, WangNefskeWithOptionalCardsPopAndJetting) {
  TempDir d;
  const std::string wn2 = cols({"718.0", "1005.0", "600.0", "0", "3"});
  const std::string wn3 = cols({"0.7", "0", "0.002", "0", "1.0", "0", "1.0e-4"});
  // OPT blank: CP23 AP23 apply (OPT 1 would set them to zero: tests/test_deck_airbag_porosity.cpp).
  const std::string wn4 = cols({"1.0e5", "1.2", "1.0", "0", "0", "2.0e4", ""});
  {  // the four cards only
    const Model m = read_text(d, base() + "*AIRBAG_WANG_NEFSKE\n" + cols({"10"}) + wn2 + wn3 + wn4 + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.kind, Airbag::Kind::wang_nefske);
    EXPECT_EQ(ab.vent_coef, 0.7);
    EXPECT_EQ(ab.vent_area, 0.002);
    EXPECT_EQ(ab.leak_coef, 1.0);
    EXPECT_EQ(ab.leak_area, 1.0e-4);
    EXPECT_EQ(ab.gc, 1.0);
    EXPECT_EQ(ab.ppop, 2.0e4);
    EXPECT_EQ(ab.opt, 0);
    EXPECT_FALSE(ab.pop_time);
    EXPECT_EQ(ab.mdot_curve, 0);
    EXPECT_EQ(ab.t_curve, -1);
  }
  {  // blank IOC and TEXT cards, then the POP card
    const Model m = read_text(d, base() + "*AIRBAG_WANG_NEFSKE_POP_ID\n" + cols({"4"}) + cols({"10"}) + wn2 + wn3 +
                                     wn4 + "\n\n" + cols({"0.015"}) + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.id, 4);
    EXPECT_TRUE(ab.pop_time);
    EXPECT_EQ(ab.tdp, 0.015);
  }
  {  // jetting: read and reported as ignored
    const Model m = read_text(d, base() + "*AIRBAG_WANG_NEFSKE_JETTING\n" + cols({"10"}) + wn2 + wn3 + wn4 +
                                     cols({"0.5", "0.5", "0.0", "0.5", "0.5", "1.0", "30.0"}) +
                                     cols({"", "", "", "0", "", "1", "2", "3"}) + "*END\n");
    ASSERT_EQ(m.airbags.bags.size(), 1u);
    bool warned = false;
    for (const auto& w : m.warnings) warned = warned || w.message.find("jetting cards read and ignored") != std::string::npos;
    EXPECT_TRUE(warned);
  }
  {  // a wrong number of trailing cards
    const auto errors =
        errors_of(d, base() + "*AIRBAG_WANG_NEFSKE_POP\n" + cols({"10"}) + wn2 + wn3 + wn4 + "\n" + cols({"0.015"}) + "*END\n");
    EXPECT_TRUE(has_error(errors, lines(base()) + 6, "*AIRBAG_WANG_NEFSKE_POP", "", "2 cards after card 4, expected 1"))
        << test::dump(errors);
  }
}

TEST(DeckAirbag, InwardNormalsAreReversed) {
  TempDir d;
  const Model m = read_text(d, base(-1, -1, true) + kSimple + "*END\n");
  const Airbag& ab = m.airbags.bags.at(0);
  EXPECT_TRUE(ab.flipped);
  EXPECT_NEAR(volume(m, ab), 1.0, 1e-15);
  bool warned = false;
  for (const auto& w : m.warnings) warned = warned || w.message.find("normals point into the bag") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(DeckAirbag, OpenOrInconsistentSurfaceIsRefused) {
  TempDir d;
  const int card1 = lines(base(-1, 2)) + 2;
  auto errors = errors_of(d, base(-1, 2) + kSimple + "*END\n");
  EXPECT_TRUE(has_error(errors, card1, "*AIRBAG_SIMPLE_AIRBAG_MODEL", "sid", "the surface is open")) << test::dump(errors);
  errors = errors_of(d, base(3) + kSimple + "*END\n");
  EXPECT_TRUE(has_error(errors, lines(base(3)) + 2, "*AIRBAG_SIMPLE_AIRBAG_MODEL", "sid", "inconsistent normals"))
      << test::dump(errors);
}

TEST(DeckAirbag, PartSetSurface) {
  TempDir d;
  const std::string bag = "*AIRBAG_SIMPLE_AIRBAG_MODEL\n" + cols({"5", "1"}) +
                          cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"});
  const std::string curve = "*DEFINE_CURVE\n" + cols({"3"}) + cols({"0.0", "0.0"}, 20) + cols({"1.0", "2.0"}, 20);
  // Part 1 of the cube deck is one hex: its six outer faces, outward, are the bag surface.
  const std::string solid = "*KEYWORD\n" + test::cube_deck_body() + "*SET_PART_LIST\n" + cols({"5"}) + cols({"1"}) + curve;
  {
    const Model m = read_text(d, solid + bag + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.segments.size(), 6u);
    EXPECT_FALSE(ab.flipped);  // outward from the solid already
    EXPECT_NEAR(volume(m, ab), 1.0, 1e-15);
  }
  // A skin: a shell of part 2 (in the set) on the face x = 1, given inward; it is that face once, outward.
  const std::string skin = "*KEYWORD\n" + test::cube_deck_body() + "*ELEMENT_SHELL\n" +
                           cols({"1", "2", "2", "6", "7", "3"}, 8) + "*PART\nskin\n" + cols({"2", "2", "1"}) +
                           "*SECTION_SHELL\n" + cols({"2", "2"}) + cols({"0.1", "0.1", "0.1", "0.1"}) +
                           "*SET_PART_LIST\n" + cols({"5"}) + cols({"1", "2"}) + curve;
  {
    const Model m = read_text(d, skin + bag + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.segments.size(), 6u);
    EXPECT_NEAR(volume(m, ab), 1.0, 1e-15);
  }
  // Two hexes side by side (x in [0, 2]): their shared face is inside, 10 outer faces enclose 2.
  const std::string two = "*KEYWORD\n" + test::cube_deck_body() + test::cube_nodes(9, 1.0) + "*ELEMENT_SOLID\n" +
                          cols({"2", "1", "2", "10", "11", "3", "6", "14", "15", "7"}, 8) + "*SET_PART_LIST\n" +
                          cols({"5"}) + cols({"1"}) + curve;
  {
    const Model m = read_text(d, two + bag + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.segments.size(), 10u);
    EXPECT_NEAR(volume(m, ab), 2.0, 1e-14);
  }
  // Two separate hexes: two closed surfaces, refused (a solid bag wall would have an outside and a cavity).
  const std::string apart = "*KEYWORD\n" + test::cube_deck_body() + test::cube_nodes(9, 3.0) + "*ELEMENT_SOLID\n" +
                            cols({"2", "1", "9", "10", "11", "12", "13", "14", "15", "16"}, 8) + "*SET_PART_LIST\n" +
                            cols({"5"}) + cols({"1"}) + curve;
  auto errors = errors_of(d, apart + bag + "*END\n");
  EXPECT_TRUE(has_error(errors, lines(apart) + 2, "*AIRBAG_SIMPLE_AIRBAG_MODEL", "sid", "2 separate closed surfaces"))
      << test::dump(errors);
  errors = errors_of(d, base() + bag + "*END\n");
  EXPECT_TRUE(has_error(errors, lines(base()) + 2, "*AIRBAG_SIMPLE_AIRBAG_MODEL", "sid", "part set 5 is not defined"))
      << test::dump(errors);
}

TEST(DeckAirbag, BadInputNamesTheField) {
  TempDir d;
  const int c1 = lines(base()) + 2, c2 = c1 + 1, c3 = c1 + 2, c4 = c1 + 3;
  const std::string head = base() + "*AIRBAG_SIMPLE_AIRBAG_MODEL\n";
  const std::string kw = "*AIRBAG_SIMPLE_AIRBAG_MODEL";
  struct Case {
    std::string card1, card2;
    int line;
    const char* field;
    const char* text;
  };
  const Case cases[] = {
      {cols({"10", "0", "5"}), cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c1, "rbid",
       "not supported"},
      {cols({"10", "0", "", "2.0"}), cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c1, "vsca",
       "not supported"},
      {cols({"10", "2"}), cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c1, "sidtyp",
       "not known"},
      {cols({"11"}), cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c1, "sid",
       "segment set 11 is not defined"},
      {cols({"10"}), cols({"0.0", "1005.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c2, "cv", "CV = 0"},
      {cols({"10"}), cols({"718.0", "700.0", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"}), c2, "cp", "must exceed"},
      {cols({"10"}), cols({"718.0", "1005.0", "600.0", "9", "0.7", "0.002", "1.0e5", "1.2"}), c2, "lcid",
       "curve 9 is not defined"},
      {cols({"10"}), cols({"718.0", "1005.0", "600.0", "3", "-4", "0.002", "1.0e5", "1.2"}), c2, "mu",
       "curve 4 is not defined"},
      {cols({"10"}), cols({"718.0", "1005.0", "600.0", "3", "0.7", "0.002", "", "1.2"}), c2, "pe", "must be > 0"},
      {cols({"10"}), cols({"718.0", "1005.0", "", "3", "0.7", "0.002", "1.0e5", "1.2"}), c2, "t", "must be > 0"},
  };
  for (const Case& c : cases) {
    const auto errors = errors_of(d, head + c.card1 + c.card2 + "*END\n");
    EXPECT_TRUE(has_error(errors, c.line, kw, c.field, c.text)) << c.field << "\n" << test::dump(errors);
  }
  // Wang-Nefske refusals.
  const std::string wn = base() + "*AIRBAG_WANG_NEFSKE\n" + cols({"10"});
  const std::string wn2 = cols({"718.0", "1005.0", "600.0", "0", "3"});
  const std::string wn3 = cols({"0.7", "0", "0.002"});
  const std::string wn4 = cols({"1.0e5", "1.2", "1.0"});
  const std::string k = "*AIRBAG_WANG_NEFSKE";
  auto errors = errors_of(d, wn + cols({"718.0", "1005.0", "600.0", "0", "0"}) + wn3 + wn4 + "*END\n");
  EXPECT_TRUE(has_error(errors, c2, k, "lcmt", "inflator tank model")) << test::dump(errors);
  errors = errors_of(d, wn + wn2 + cols({"0.7", "5", "0.002"}) + wn4 + "*END\n");
  EXPECT_TRUE(has_error(errors, c3, k, "lcc23", "not supported")) << test::dump(errors);
  errors = errors_of(d, wn + wn2 + wn3 + cols({"1.0e5", "1.2", "1.0", "", "", "", "3"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c4, k, "opt", "OPT 3 is not supported")) << test::dump(errors);
  errors = errors_of(d, wn + wn2 + wn3 + cols({"1.0e5", "1.2", "1.0", "", "0.1"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c4, k, "pover", "not supported")) << test::dump(errors);
  errors = errors_of(d, wn + wn2 + wn3 + cols({"1.0e5", "1.2"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c4, k, "gc", "must be > 0")) << test::dump(errors);
  errors = errors_of(d, wn + wn2 + "*END\n");
  EXPECT_TRUE(has_error(errors, c2, k, "", "missing 3")) << test::dump(errors);
}

}  // namespace
}  // namespace hbm
