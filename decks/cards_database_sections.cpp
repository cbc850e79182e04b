// *DATABASE_CROSS_SECTION_PLANE(_ID), *DATABASE_CROSS_SECTION_SET(_ID) and
// *DATABASE_SECFORC: section forces in history.h5 /secforc
// (solver/cross_sections.hpp, docs/theory/cross-sections.md).

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "decks/card.hpp"
#include "decks/registry.hpp"
#include "decks/text.hpp"

namespace hbm::deck {
namespace {

constexpr Field kIdCard[] = {{"csid", 10}};
constexpr Field kPlane1[] = {{"psid", 10}, {"xct", 10}, {"yct", 10}, {"zct", 10},
                             {"xch", 10},  {"ych", 10}, {"zch", 10}, {"radius", 10}};
constexpr Field kPlane2[] = {{"xhev", 10}, {"yhev", 10}, {"zhev", 10}, {"lenl", 10},
                             {"lenm", 10}, {"id", 10},   {"itype", 10}};
constexpr Field kSet[] = {{"nsid", 10}, {"hsid", 10}, {"bsid", 10}, {"ssid", 10},
                          {"tsid", 10}, {"dsid", 10}, {"id", 10},   {"itype", 10}};
constexpr Field kSecforc[] = {{"dt", 10}, {"binary", 10}, {"lcur", 10}, {"ioopt", 10}};

// ID (a rigid body, accelerometer or coordinate system for local output) and ITYPE:
// the resultants are written in the global frame only.
void refuse_local(const Card& c, std::size_t id_field) {
  if (c.integer(id_field) != 0)
    c.error(id_field, "output in a local frame (rigid body, accelerometer or coordinate system ID) is not computed; "
                      "leave ID blank (global frame)");
  if (c.integer(id_field + 1) != 0) c.error(id_field + 1, "ITYPE other than 0 is not computed");
}

// _ID: CSID in columns 1-10, a heading after it. Without _ID: numbered 1, 2, ... in deck order.
int section_id(Keyword& kw, bool& ok) {
  Model& m = kw.ctx.model;
  const int next = static_cast<int>(m.output.cross_sections.size()) + 1;
  if (!kw.id) return next;
  const auto h = kw.block.next_row();
  if (!h) {
    kw.missing_card("CSID", kw.line);
    ok = false;
    return next;
  }
  const std::string_view t = h->text;
  const std::size_t comma = t.find(',');
  const std::size_t split = comma < 10 ? comma : std::min<std::size_t>(10, t.size());
  const Card c(kw, Line{t.substr(0, split), h->number}, kIdCard);
  const int id = c.id(0, IdKind::other);
  if (id <= 0) c.error(0, "CSID must be > 0"), ok = false;
  return id;
}

void read_plane(Keyword& kw) {
  while (kw.block.more_rows()) {
    bool ok = true;
    CrossSection cs;
    cs.id = section_id(kw, ok);
    const auto l1 = kw.block.next_card();
    if (!l1) return kw.missing_card("PSID XCT YCT ZCT XCH YCH ZCH RADIUS", kw.line);
    const Card c1(kw, *l1, kPlane1);
    CrossSectionRaw raw;
    raw.psid = c1.id(0, IdKind::set);
    raw.ref = kw.ref(l1->number);
    cs.loc = raw.ref.loc;
    if (raw.psid < 0) c1.error(0, "PSID must be >= 0"), ok = false;
    double n[3];
    for (int k = 0; k < 3; ++k) {
      cs.point[k] = c1.real(1 + k);
      n[k] = c1.real(4 + k) - cs.point[k];
    }
    const double nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(nn > 0.0)) c1.error(4, "the normal (XCH, YCH, ZCH) - (XCT, YCT, ZCT) is zero"), ok = false;
    else for (int k = 0; k < 3; ++k) cs.normal[k] = n[k] / nn;
    cs.radius = c1.real(7);
    if (cs.radius < 0.0) c1.error(7, "RADIUS must be >= 0"), ok = false;
    const auto l2 = kw.block.next_card();
    if (!l2) {  // card 2 left out at the end of the keyword: its defaults (unbounded plane, global frame)
      if (ok) {
        kw.ctx.model.output.cross_sections.push_back(std::move(cs));
        kw.ctx.pending.cross_sections.push_back(raw);
      }
      return;
    }
    const Card c2(kw, *l2, kPlane2);
    cs.lenl = c2.real(3);
    cs.lenm = c2.real(4);
    if (cs.lenl < 0.0) c2.error(3, "LENL must be >= 0"), ok = false;
    if (cs.lenm < 0.0) c2.error(4, "LENM must be >= 0"), ok = false;
    refuse_local(c2, 5);
    if (cs.radius == 0.0 && (cs.lenl > 0.0 || cs.lenm > 0.0)) {
      // L edge: the edge vector (head XHEV.. minus the tail XCT..), its part in the plane.
      double e[3] = {c2.real(0) - cs.point[0], c2.real(1) - cs.point[1], c2.real(2) - cs.point[2]};
      const double e0 = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      const double en = e[0] * cs.normal[0] + e[1] * cs.normal[1] + e[2] * cs.normal[2];
      for (int k = 0; k < 3; ++k) e[k] -= en * cs.normal[k];
      const double el = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      if (!(el > 1e-9 * e0)) {
        c2.error(0, "the edge vector (XHEV, YHEV, ZHEV) - (XCT, YCT, ZCT) is zero or along the normal; "
                    "LENL/LENM need an L edge");
        ok = false;
      } else {
        for (int k = 0; k < 3; ++k) cs.edge[k] = e[k] / el;
      }
    }
    if (!ok) continue;
    kw.ctx.model.output.cross_sections.push_back(std::move(cs));
    kw.ctx.pending.cross_sections.push_back(raw);
  }
}

void read_set(Keyword& kw) {
  while (kw.block.more_rows()) {
    bool ok = true;
    CrossSection cs;
    cs.plane = false;
    cs.id = section_id(kw, ok);
    const auto l = kw.block.next_card();
    if (!l) return kw.missing_card("NSID HSID BSID SSID TSID DSID ID ITYPE", kw.line);
    const Card c(kw, *l, kSet);
    CrossSectionRaw raw;
    raw.ref = kw.ref(l->number);
    cs.loc = raw.ref.loc;
    int* ids[] = {&raw.nsid, &raw.hsid, &raw.bsid, &raw.ssid, &raw.tsid, &raw.dsid};
    for (std::size_t k = 0; k < 6; ++k) {
      *ids[k] = c.id(k, IdKind::set);
      if (*ids[k] < 0) c.error(k, "set id must be >= 0"), ok = false;
    }
    if (raw.nsid == 0) c.error(0, "NSID (the section's nodes) is required"), ok = false;
    if (raw.tsid != 0) c.error(4, "thick shell sets are not computed (hbm has no thick shells)"), ok = false;
    refuse_local(c, 6);
    if (!ok) continue;
    kw.ctx.model.output.cross_sections.push_back(std::move(cs));
    kw.ctx.pending.cross_sections.push_back(raw);
  }
}

void read_secforc(Keyword& kw) {
  const auto l = kw.block.next_card();
  if (!l) return;
  const Card c(kw, *l, kSecforc);
  kw.ctx.model.output.secforc_dt = c.real(0);
  if (c.real(0) < 0.0) c.error(0, "DT must be >= 0");
  if (c.integer(2) != 0) kw.ctx.warn(kw.ref(l->number), "LCUR ignored: output every DT");
}

}  // namespace

void register_cross_section_cards(Registry& r) {
  r.add({"DATABASE_CROSS_SECTION_PLANE", read_plane, kIdOption | kLengthFree});
  r.add({"DATABASE_CROSS_SECTION_SET", read_set, kIdOption | kLengthFree});
  r.add({"DATABASE_SECFORC", read_secforc, kLengthFree});
}

}  // namespace hbm::deck
