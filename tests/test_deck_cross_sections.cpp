// *DATABASE_CROSS_SECTION_PLANE / _SET (_ID) and *DATABASE_SECFORC: fields into
// Model::output.cross_sections, and bad input named by line, keyword and field.

#include <gtest/gtest.h>

#include <cmath>

#include "test_deck_util.hpp"

namespace hbm {
namespace {

using test::cols;
using test::dump;
using test::errors_of;
using test::has_error;
using test::read_text;
using test::TempDir;

std::string base() {
  return "*KEYWORD\n" + test::cube_deck_body() + "*SET_PART_LIST\n" + cols({"3"}) + cols({"1"}) + "*SET_NODE_LIST\n" +
         cols({"4"}) + cols({"1", "2"});
}

TEST(DeckCrossSections, PlaneSetAndSecforcFields) {
  TempDir d;
  const std::string deck = base() + "*DATABASE_SECFORC\n" + cols({"1.0e-4"}) + "*DATABASE_CROSS_SECTION_PLANE\n" +
                           cols({"3", "0.5", "0.0", "0.0", "2.5", "0.0", "0.0", "0.25"}) + cols({""}) +
                           "*DATABASE_CROSS_SECTION_PLANE_ID\n" + cols({"17"}) +
                           cols({"0", "0.0", "0.5", "0.0", "0.0", "1.5", "0.0"}) +
                           cols({"2.0", "0.5", "0.0", "0.8", "0.6"}) + "*END\n";
  const Model m = read_text(d, deck);
  EXPECT_DOUBLE_EQ(m.output.secforc_dt, 1e-4);
  ASSERT_EQ(m.output.cross_sections.size(), 2u);
  const CrossSection& a = m.output.cross_sections[0];
  EXPECT_EQ(a.id, 1);  // without _ID: numbered in deck order
  EXPECT_TRUE(a.plane);
  EXPECT_EQ(a.parts, std::vector<int>{0});
  EXPECT_DOUBLE_EQ(a.point[0], 0.5);
  EXPECT_DOUBLE_EQ(a.normal[0], 1.0);  // toward (XCH, YCH, ZCH), unit
  EXPECT_DOUBLE_EQ(a.radius, 0.25);
  const CrossSection& b = m.output.cross_sections[1];
  EXPECT_EQ(b.id, 17);
  EXPECT_TRUE(b.parts.empty());  // PSID 0: every part
  EXPECT_DOUBLE_EQ(b.normal[1], 1.0);
  // Edge (2, 0.5, 0) - point (0, 0.5, 0) = (2, 0, 0): L along x.
  EXPECT_NEAR(b.edge[0], 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(b.lenl, 0.8);
  EXPECT_DOUBLE_EQ(b.lenm, 0.6);
  // Card 2 left out at the end of the keyword: its defaults.
  const Model m2 = read_text(d, base() + "*DATABASE_CROSS_SECTION_PLANE\n" + cols({"0", "0", "0", "0", "0", "0", "-2"}) + "*END\n");
  ASSERT_EQ(m2.output.cross_sections.size(), 1u);
  EXPECT_DOUBLE_EQ(m2.output.cross_sections[0].normal[2], -1.0);
  EXPECT_EQ(m2.output.cross_sections[0].lenl, 0.0);
}

TEST(DeckCrossSections, BadInputNamedByField) {
  TempDir d;
  const std::string b = base();
  const int l0 = static_cast<int>(std::count(b.begin(), b.end(), '\n'));
  const std::string plane = "*DATABASE_CROSS_SECTION_PLANE\n";
  // Zero normal; local output frame (ID, ITYPE); undefined PSID.
  auto e = errors_of(d, b + plane + cols({"0", "1.0", "1.0", "1.0", "1.0", "1.0", "1.0"}) + cols({""}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_PLANE", "xch", "normal")) << dump(e);
  e = errors_of(d, b + plane + cols({"0", "0", "0", "0", "1"}) + cols({"", "", "", "", "", "5", "1"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 3, "*DATABASE_CROSS_SECTION_PLANE", "id", "local frame")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 3, "*DATABASE_CROSS_SECTION_PLANE", "itype", "not computed")) << dump(e);
  e = errors_of(d, b + plane + cols({"9", "0", "0", "0", "1"}) + cols({""}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_PLANE", "psid", "")) << dump(e);
  // LENL without an edge vector off the normal.
  e = errors_of(d, b + plane + cols({"0", "0", "0", "0", "1"}) + cols({"1", "0", "0", "1.0"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 3, "*DATABASE_CROSS_SECTION_PLANE", "xhev", "edge vector")) << dump(e);
  // SET: solid sets (HSID) and thick shells (TSID) are refused, NSID required and defined.
  const std::string set = "*DATABASE_CROSS_SECTION_SET\n";
  e = errors_of(d, b + set + cols({"4", "1"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "hsid", "*SET_SOLID")) << dump(e);
  e = errors_of(d, b + set + cols({"4", "", "", "", "2"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "tsid", "thick shell")) << dump(e);
  e = errors_of(d, b + set + cols({"", "", "", "5"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "nsid", "required")) << dump(e);
  e = errors_of(d, b + set + cols({"8", "", "", "5"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "nsid", "")) << dump(e);
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "ssid", "not defined")) << dump(e);
  e = errors_of(d, b + set + cols({"4"}) + "*END\n");
  EXPECT_TRUE(has_error(e, l0 + 2, "*DATABASE_CROSS_SECTION_SET", "bsid", "element set")) << dump(e);
  // _ID: duplicate CSID.
  const std::string pid = "*DATABASE_CROSS_SECTION_PLANE_ID\n" + cols({"3"}) + cols({"0", "0", "0", "0", "1"}) + cols({""});
  e = errors_of(d, b + pid + pid + "*END\n");
  EXPECT_TRUE(has_error(e, 0, "*DATABASE_CROSS_SECTION_PLANE_ID", "csid", "twice")) << dump(e);
}

}  // namespace
}  // namespace hbm
