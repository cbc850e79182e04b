// *AIRBAG_WANG_NEFSKE OPT 1 with the fabric porosity of *MAT_FABRIC FLC/FAC (a
// constant or a curve), and CV = 0 (temperature-dependent heats from TEXT A B MW
// GASC) for both control-volume airbags: values into Model::airbags, the porous
// groups per material, and bad input named by file, line, keyword and field.

#include <gtest/gtest.h>

#include <algorithm>

#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;
using test::errors_of;
using test::has_error;
using test::read_text;
using test::TempDir;

const char* const kFaces[6][4] = {{"1", "4", "3", "2"}, {"5", "6", "7", "8"}, {"1", "2", "6", "5"},
                                  {"2", "3", "7", "6"}, {"3", "4", "8", "7"}, {"4", "1", "5", "8"}};
int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::string fabric(const std::string& id, const std::string& flc, const std::string& fac, const std::string& fvopt) {
  return "*MAT_FABRIC\n" + cols({id, "1.0e-6", "0.1", "0.1", "", "0.3"}) + cols({"0.04"}) +
         cols({"0.0", flc, fac, "", "", "0", fvopt});
}

// The unit cube's faces as ELFORM 9 membranes: faces 1-2 part 1 (material 1),
// faces 3-6 part 2 (material 2); part set 5; curves 3 and 7; segment set 10.
std::string shells(const std::string& mat1, const std::string& mat2) {
  std::string s = "*KEYWORD\n" + test::cube_nodes() + "*ELEMENT_SHELL\n";
  for (int f = 0; f < 6; ++f)
    s += cols({std::to_string(f + 1), f < 2 ? "1" : "2", kFaces[f][0], kFaces[f][1], kFaces[f][2], kFaces[f][3]}, 8);
  s += "*PART\na\n" + cols({"1", "1", "1"}) + "*PART\nb\n" + cols({"2", "1", "2"}) + "*SECTION_SHELL\n" +
       cols({"1", "9"}) + cols({"0.3", "0.3", "0.3", "0.3"}) + mat1 + mat2 + "*SET_PART_LIST\n" + cols({"5"}) +
       cols({"1", "2"}) + "*SET_SEGMENT\n" + cols({"10"});
  for (const auto& q : kFaces) s += cols({q[0], q[1], q[2], q[3]});
  for (const char* id : {"3", "7"})
    s += "*DEFINE_CURVE\n" + cols({id}) + cols({"0.0", "1.0"}, 20) + cols({"1.0", "2.0"}, 20);
  return s;
}

const std::string kWn2 = cols({"718.0", "1005.0", "600.0", "0", "3"});
const std::string kWn3 = cols({"0.7", "0", "0.002"});
std::string wn(const std::string& sid, const std::string& sidtyp, const std::string& opt,
               const std::string& card3 = kWn3) {
  return "*AIRBAG_WANG_NEFSKE\n" + cols({sid, sidtyp}) + kWn2 + card3 + cols({"1.0e5", "1.2", "1.0", "", "", "", opt});
}

bool warned(const Model& m, const char* text) {
  return std::any_of(m.warnings.begin(), m.warnings.end(),
                     [&](const auto& w) { return w.message.find(text) != std::string::npos; });
}

TEST(DeckAirbagPorosity, OptOneTakesFlcFacPerMaterial) {
  TempDir d;
  const std::string deck = shells(fabric("1", "0.5", "4.0e-3", ""), fabric("2", "-7", "3.0e-3", "1"));
  {  // part set surface
    const Model m = read_text(d, deck + wn("5", "1", "1") + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.opt, 1);
    ASSERT_EQ(ab.porous.size(), 2u);
    EXPECT_EQ(ab.porous[0].flc, 0.5);
    EXPECT_EQ(ab.porous[0].fac, 4.0e-3);
    EXPECT_EQ(ab.porous[0].flc_curve, -1);
    EXPECT_EQ(ab.porous[1].flc, 0.0);
    EXPECT_EQ(ab.porous[1].flc_curve, 1);  // curve 7, the second curve
    EXPECT_EQ(ab.porous[1].fac, 3.0e-3);
    EXPECT_EQ(ab.segment_porous, (std::vector<int>{0, 0, 1, 1, 1, 1}));
  }
  {  // segment set surface: the segments take the parts of the shells on the same nodes
    const Model m = read_text(d, deck + wn("10", "0", "1") + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    ASSERT_EQ(ab.porous.size(), 2u);
    EXPECT_EQ(ab.segment_porous, (std::vector<int>{0, 0, 1, 1, 1, 1}));
  }
  {  // OPT 0: CP23/AP23 leakage, the FLC/FAC are reported unused
    const Model m = read_text(d, deck + wn("5", "1", "") + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.opt, 0);
    EXPECT_TRUE(ab.porous.empty());
    EXPECT_TRUE(ab.segment_porous.empty());
    EXPECT_TRUE(warned(m, "FLC/FAC of *MAT_FABRIC 1 not used"));
  }
  {  // OPT 1 sets CP23 and AP23 to zero (with a warning)
    const Model m =
        read_text(d, deck + wn("5", "1", "1", cols({"0.7", "0", "0.002", "0", "1.0", "0", "1.0e-4"})) + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_EQ(ab.leak_coef, 0.0);
    EXPECT_EQ(ab.leak_area, 0.0);
    EXPECT_TRUE(warned(m, "CP23 and AP23 are set to zero"));
  }
  {  // FAC 0: that fabric does not leak
    const Model m =
        read_text(d, shells(fabric("1", "0.5", "", ""), fabric("2", "0.5", "1e-3", "")) + wn("5", "1", "1") + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    ASSERT_EQ(ab.porous.size(), 1u);
    EXPECT_EQ(ab.segment_porous, (std::vector<int>{-1, -1, 0, 0, 0, 0}));
    EXPECT_TRUE(warned(m, "FAC is 0, so its fabric does not leak"));
  }
}

TEST(DeckAirbagPorosity, BadPorosityInputNamesTheField) {
  TempDir d;
  const std::string mat1 = fabric("1", "0.5", "4.0e-3", "");
  // The card 3 of material 2 (FLC FAC ... FVOPT): 4 lines below where it starts.
  const auto card3_of = [&](const std::string& mat2) {
    const std::string full = shells(mat1, mat2);
    return lines(full.substr(0, full.find(mat2))) + 4;
  };
  const int card3 = card3_of(fabric("2", "0.5", "1e-3", "3"));
  ASSERT_EQ(card3, card3_of(fabric("2", "-9", "1e-3", "")));
  auto errors = errors_of(d, shells(mat1, fabric("2", "0.5", "1e-3", "3")) + wn("5", "1", "1") + "*END\n");
  EXPECT_TRUE(has_error(errors, card3, "*MAT_FABRIC", "fvopt", "FVOPT 3 is not supported for the porosity"))
      << test::dump(errors);
  errors = errors_of(d, shells(mat1, fabric("2", "-9", "1e-3", "")) + wn("5", "1", "1") + "*END\n");
  EXPECT_TRUE(has_error(errors, card3, "*MAT_FABRIC", "flc", "curve 9 is not defined")) << test::dump(errors);
  errors = errors_of(d, shells(mat1, fabric("2", "0.5", "-2.5", "")) + wn("5", "1", "1") + "*END\n");
  EXPECT_TRUE(has_error(errors, card3, "*MAT_FABRIC", "fac", "must be a curve id")) << test::dump(errors);
}

// CV = 0: SIMPLE card 3 / WN card 6 TEXT A B MW GASC.
TEST(DeckAirbagVariableHeats, FieldsAndRefusals) {
  TempDir d;
  const std::string deck = shells(fabric("1", "", "", ""), fabric("2", "", "", ""));
  const std::string simple = "*AIRBAG_SIMPLE_AIRBAG_MODEL\n" + cols({"5", "1"}) +
                             cols({"0.0", "", "600.0", "3", "0.7", "0.002", "1.0e5", "1.2"});
  const int c2 = lines(deck) + 3, c3 = c2 + 1;
  const std::string k = "*AIRBAG_SIMPLE_AIRBAG_MODEL";
  {
    const Model m = read_text(d, deck + simple + cols({"", "290.67", "29.0", "0.012", "0.029", "8.314"}) + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_TRUE(ab.variable_heats);
    EXPECT_EQ(ab.text, 290.67);
    EXPECT_EQ(ab.heat_a, 29.0);
    EXPECT_EQ(ab.heat_b, 0.012);
    EXPECT_EQ(ab.mw, 0.029);
    EXPECT_EQ(ab.gasc, 8.314);
    EXPECT_FALSE(warned(m, "differs from the ambient gas temperature"));  // PE MW / (RO GASC) = 290.67
  }
  {
    const Model m = read_text(d, deck + simple + cols({"", "400.0", "29.0", "0.012", "0.029", "8.314"}) + "*END\n");
    EXPECT_TRUE(warned(m, "TEXT 400 differs from the ambient gas temperature"));
  }
  auto errors = errors_of(d, deck + simple + "*END\n");
  EXPECT_TRUE(has_error(errors, c2, k, "cv", "CV = 0 needs card 3")) << test::dump(errors);
  errors = errors_of(d, deck + simple + cols({"", "", "29.0", "0.012", "", "8.314"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c3, k, "mw", "must be > 0")) << test::dump(errors);
  errors = errors_of(d, deck + simple + cols({"", "", "8.0", "0.012", "0.029", "8.314"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c3, k, "a", "must exceed GASC")) << test::dump(errors);
  errors = errors_of(d, deck + simple + cols({"", "", "29.0", "-0.01", "0.029", "8.314"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c3, k, "b", "B < 0 is not supported")) << test::dump(errors);

  // Wang-Nefske: card 6 (after card 5), or refused without them.
  const std::string w = "*AIRBAG_WANG_NEFSKE\n" + cols({"5", "1"}) + cols({"0.0", "", "600.0", "0", "3"}) + kWn3 +
                        cols({"1.0e5", "1.2", "1.0"});
  {
    const Model m = read_text(d, deck + w + "\n" + cols({"290.67", "30.0", "0.0", "0.029", "8.314"}) + "*END\n");
    const Airbag& ab = m.airbags.bags.at(0);
    EXPECT_TRUE(ab.variable_heats);
    EXPECT_EQ(ab.heat_a, 30.0);
    EXPECT_EQ(ab.heat_b, 0.0);
  }
  errors = errors_of(d, deck + w + "*END\n");
  EXPECT_TRUE(has_error(errors, c2, "*AIRBAG_WANG_NEFSKE", "cv", "CV = 0 needs cards 5 and 6")) << test::dump(errors);
  errors = errors_of(d, deck + "*AIRBAG_WANG_NEFSKE\n" + cols({"5", "1"}) +
                            cols({"718.0", "1005.0", "600.0", "0", "3", "0.01"}) + kWn3 +
                            cols({"1.0e5", "1.2", "1.0"}) + "*END\n");
  EXPECT_TRUE(has_error(errors, c2, "*AIRBAG_WANG_NEFSKE", "tvol", "tank pressure")) << test::dump(errors);
}

}  // namespace
}  // namespace hbm
