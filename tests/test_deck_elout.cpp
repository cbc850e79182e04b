// *DATABASE_ELOUT, *DATABASE_HISTORY_SOLID / _SHELL (_SET, _ID) and *SET_SOLID:
// the elements of history.h5 /elout, and bad input named by line, keyword and field.

#include <gtest/gtest.h>

#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;
using test::dump;
using test::errors_of;
using test::has_error;
using test::read_text;
using test::TempDir;

// Solid 1 (part 1, the unit cube) and shells 21, 22 (part 2) on its top and bottom faces.
std::string base() {
  return "*KEYWORD\n" + test::cube_deck_body() + "*ELEMENT_SHELL\n" + cols({"21", "2", "5", "6", "7", "8"}, 8) +
         cols({"22", "2", "1", "2", "3", "4"}, 8) + "*PART\nskin\n" + cols({"2", "2", "1"}) + "*SECTION_SHELL\n" +
         cols({"2"}) + cols({"0.1"});
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(DeckElout, ElementsSetsAndInterval) {
  TempDir d;
  const std::string deck = base() + "*SET_SOLID_TITLE\nbone\n" + cols({"40"}) + cols({"1"}) + "*SET_SOLID_GENERATE\n" +
                           cols({"41"}) + cols({"1", "5"}) + "*SET_SHELL_LIST\n" + cols({"30"}) + cols({"22", "21"}) +
                           "*DATABASE_ELOUT\n" + cols({"2.5e-4", "3", "0", "1"}) + "*DATABASE_HISTORY_SHELL\n" +
                           cols({"21"}) + "*DATABASE_HISTORY_SHELL_SET\n" + cols({"30"}) +
                           "*DATABASE_HISTORY_SOLID_SET\n" + cols({"40", "41"}) + "*DATABASE_HISTORY_SOLID_ID\n" +
                           "         1rib 4 left, cortical\n" + "*END\n";
  const Model m = read_text(d, deck);
  EXPECT_DOUBLE_EQ(m.output.elout_dt, 2.5e-4);
  ASSERT_EQ(m.solid_sets.size(), 2u);
  EXPECT_EQ(m.solid_sets[0].id, 40);
  EXPECT_EQ(m.solid_sets[0].elements, std::vector<int>{0});
  EXPECT_EQ(m.solid_sets[1].elements, std::vector<int>{0});  // range 1-5 holds solid 1 only
  // Each element once, at its first mention (shell 21 directly, then 22 from the set).
  EXPECT_EQ(m.output.history_solids, std::vector<int>{0});
  EXPECT_EQ(m.output.history_shells, (std::vector<int>{0, 1}));
  EXPECT_TRUE(m.output.history_beams.empty());
}

TEST(DeckElout, OptionsThatOnlyShapeOutputWarn) {
  TempDir d;
  // LCUR and OPTION1-4 (extra history variables): read, ignored with a warning each.
  const Model m = read_text(d, base() + "*DATABASE_ELOUT\n" + cols({"1e-3", "0", "7", "1", "2", "0", "0", "3"}) +
                                   "*END\n");
  EXPECT_DOUBLE_EQ(m.output.elout_dt, 1e-3);
  int lcur = 0, options = 0;
  for (const Warning& w : m.warnings) {
    lcur += w.message.find("LCUR ignored") != std::string::npos;
    options += w.message.find("ignored: /elout holds no extra history variables") != std::string::npos;
  }
  EXPECT_EQ(lcur, 1);
  EXPECT_EQ(options, 2);  // OPTION1 and OPTION4
}

TEST(DeckEloutErrors, UndefinedElementsAndSetsOfTheWrongKind) {
  TempDir d;
  const std::string b = base() + "*SET_SHELL_LIST\n" + cols({"30"}) + cols({"21"}) + "*SET_SOLID\n" + cols({"40"}) +
                        cols({"1"});
  const int l0 = lines(b);
  // Line l0+2: shell 99 in field ID3; l0+4: shell set 40 is a *SET_SOLID; l0+6: solid 21 (a shell id);
  // l0+8: solid set 30 is a *SET_SHELL; l0+11: set member 7 is not a solid.
  const std::string deck = b + "*DATABASE_HISTORY_SHELL\n" + cols({"21", "22", "99"}) +
                           "*DATABASE_HISTORY_SHELL_SET\n" + cols({"40"}) + "*DATABASE_HISTORY_SOLID\n" +
                           cols({"", "21"}) + "*DATABASE_HISTORY_SOLID_SET\n" + cols({"30"}) + "*SET_SOLID\n" +
                           cols({"41"}) + cols({"7"}) + "*END\n";
  const auto e = errors_of(d, deck);
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_HISTORY_SHELL", "id3", "shell element 99 is not defined")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 4, "*DATABASE_HISTORY_SHELL_SET", "id1",
                        "shell element set 40 is not defined (set 40 is a *SET_SOLID)"))
      << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 6, "*DATABASE_HISTORY_SOLID", "id2", "solid element 21 is not defined")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 8, "*DATABASE_HISTORY_SOLID_SET", "id1",
                        "solid element set 30 is not defined (set 30 is a *SET_SHELL)"))
      << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 11, "*SET_SOLID", "k1", "solid element 7 is not defined")) << dump(e);
  EXPECT_EQ(e.size(), 5u) << dump(e);
  for (const auto& x : e) EXPECT_NE(x.file.find("main.k"), std::string::npos) << x.format();  // file named
}

TEST(DeckEloutErrors, NegativeIdsAndDt) {
  TempDir d;
  const int l0 = lines(base());
  const auto e = errors_of(d, base() + "*DATABASE_ELOUT\n" + cols({"-1.0"}) + "*DATABASE_HISTORY_SOLID\n" +
                                  cols({"1", "-3"}) + "*DATABASE_HISTORY_SHELL_ID\n" + "         0heading\n" + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_ELOUT", "dt", "DT must be >= 0")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 4, "*DATABASE_HISTORY_SOLID", "id2", "id must be positive")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 6, "*DATABASE_HISTORY_SHELL_ID", "id", "missing element id")) << dump(e);
}

}  // namespace
}  // namespace hbm
