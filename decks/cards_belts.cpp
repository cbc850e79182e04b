// Seat belt keywords (docs/theory/seatbelts.md): *MAT_SEATBELT (*MAT_B01),
// *SECTION_SEATBELT, *ELEMENT_SEATBELT (1D), _SLIPRING, _RETRACTOR, _SENSOR,
// _PRETENSIONER. Card layouts: LS-DYNA Keyword User's Manual (pydyna's
// keyword classes, /work/shared/keyword-spec). Values are checked here, ids
// in decks/resolve_belts.cpp. Definitions: solver/model_belts.hpp.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "decks/card.hpp"
#include "decks/registry.hpp"

namespace hbm::deck {
namespace {

constexpr Field kMat1[] = {{"mid", 10},  {"mpul", 10}, {"llcid", 10}, {"ulcid", 10},
                           {"lmin", 10}, {"cse", 10},  {"damp", 10},  {"e", 10}};

constexpr Field kMat2[] = {{"a", 10}, {"i", 10}, {"j", 10}, {"as", 10}, {"f", 10}, {"m", 10}, {"r", 10}};
constexpr Field kMat3[] = {{"p1doff", 10}, {"form", 10}, {"ecoat", 10}, {"tcoat", 10},
                           {"scoat", 10},  {"eb", 10},   {"prba", 10},  {"prab", 10}};
constexpr Field kMat4[] = {{"gab", 10}};

/// *MAT_SEATBELT_2D cards 2-4 (a missing card keeps its defaults).
void read_mat_seatbelt_2d(Keyword& kw, BeltMaterial& bm) {
  const auto l2 = kw.block.next_card();
  if (!l2) return;
  const Card c2(kw, *l2, kMat2);
  (void)c2;  // A I J AS F M R: the bending/compression card; E on card 1 (refused when non-zero) switches it on
  const auto l3 = kw.block.next_card();
  if (!l3) return;
  const Card c3(kw, *l3, kMat3);
  bm.p1doff = c3.integer(0, 0);
  if (bm.p1doff < 0) c3.error(0, "P1DOFF must not be negative");
  if (c3.integer(1, 0) != 0) c3.error(1, "FORM other than 0 is not supported (2D belts here: FORM 0)");
  for (int k = 2; k < 5; ++k)
    if (c3.real(k, 0.0) != 0.0)
      c3.error(k, "the coating (ECOAT TCOAT SCOAT: bending stiffness of 2D belts) is not computed; leave it blank");
  bm.eb = c3.real(5, -0.1);
  if (bm.eb == 0.0) c3.error(5, "EB must not be 0 (< 0: a fraction of the longitudinal modulus; > 0: the modulus)");
  bm.prba = c3.real(6, 0.3), bm.prab = c3.real(7, 0.3);
  const auto l4 = kw.block.next_card();
  if (!l4) return;
  const Card c4(kw, *l4, kMat4);
  bm.gab = c4.real(0, 0.0);
  if (bm.gab < 0.0) c4.error(0, "GAB must not be negative");
}

void read_mat_seatbelt(Keyword& kw, bool two_d) {
  Context& ctx = kw.ctx;
  BeltMaterial bm;
  bm.two_d = two_d;
  if (kw.title) bm.title = kw.read_title();
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("MID", kw.line);
  const Card c(kw, *l, kMat1);
  bm.loc = ctx.loc(l->number);
  bm.id = c.id(0, IdKind::material);
  if (bm.id <= 0) c.error(0, "missing material id");
  bm.mpul = c.real(1, 0.0);
  if (!(bm.mpul > 0.0)) c.error(1, "MPUL (mass per unit length) must be > 0");
  bm.llcid = c.id(2, IdKind::curve);
  if (bm.llcid <= 0) c.error(2, "LLCID (loading curve, force vs engineering strain) is required");
  bm.ulcid = c.id(3, IdKind::curve);
  if (bm.ulcid < 0) c.error(3, "ULCID must be 0 (unload along LLCID) or a curve id");
  bm.lmin = c.real(4, 0.0);
  if (bm.lmin < 0.0) c.error(4, "LMIN (minimum element length at sliprings and retractors) must not be negative");
  bm.cse = c.real(5, 0.0);  // compressive stress elimination: shell (2D) belts only
  if (two_d && bm.cse != 0.0 && bm.cse != 1.0) c.error(5, "CSE must be 0 or 1");
  bm.damp = c.real(6, 0.0);  // Rayleigh damping: shell (2D) belts only (read, not applied)
  if (c.real(7, 0.0) != 0.0)
    c.error(7,
            "E (the bending and compression card of belts: A I J AS F M R) is not computed; belts here are "
            "tension-only (leave E blank)");
  if (two_d) read_mat_seatbelt_2d(kw, bm);
  ctx.model.belts.materials.push_back(std::move(bm));
  kw.reject_extra_rows();
}

constexpr Field kSec[] = {{"secid", 10}, {"area", 10}, {"thick", 10}};

void read_section_seatbelt(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltSection s;
  if (kw.title) s.title = kw.read_title();
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("SECID", kw.line);
  const Card c(kw, *l, kSec);
  s.loc = ctx.loc(l->number);
  s.id = c.id(0, IdKind::other);
  if (s.id <= 0) c.error(0, "missing section id");
  s.area = c.real(1, 0.0);
  if (s.area < 0.0) c.error(1, "AREA must not be negative");
  s.thick = c.real(2, 0.0);
  if (s.thick < 0.0) c.error(2, "THICK must not be negative");
  ctx.model.belts.sections.push_back(std::move(s));
  kw.reject_extra_rows();
}

constexpr Field kElem[] = {{"eid", 8},   {"pid", 8},   {"n1", 8}, {"n2", 8},
                           {"sbrid", 8}, {"slen", 16}, {"n3", 8}, {"n4", 8}};

void read_element_seatbelt(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltElements& be = ctx.model.belts.elements;
  while (const auto r = kw.block.next_row()) {
    const Card c(kw, *r, kElem);
    const int eid = c.id(0, IdKind::element);
    if (eid <= 0) c.error(0, "missing element id");
    const int pid = c.id(1, IdKind::part);
    if (pid <= 0) c.error(1, "PID (a part with a *SECTION_SEATBELT) is required");
    const int n1 = c.id(2, IdKind::node), n2 = c.id(3, IdKind::node);
    if (n1 <= 0) c.error(2, "N1 is required");
    if (n2 <= 0) c.error(3, "N2 is required");
    if (n1 > 0 && n1 == n2) c.error(3, "N2 must differ from N1");
    const int sbrid = c.integer(4, 0);
    if (sbrid < 0) c.error(4, "SBRID must be 0 or a retractor id");
    const double slen = c.real(5, 0.0);
    if (slen < 0.0) c.error(5, "SLEN (initial slack length) must not be negative");
    const int n3 = c.id(6, IdKind::node), n4 = c.id(7, IdKind::node);
    if (n3 != 0 || n4 != 0) {  // a 2D belt element: a quadrilateral membrane, stored with the shells
      if (n3 <= 0 || n4 <= 0) c.error(n3 <= 0 ? 6 : 7, "a 2D belt element needs both N3 and N4 (a quadrilateral)");
      if (n3 == n4 || n3 == n1 || n3 == n2 || n4 == n1 || n4 == n2)
        c.error(7, "the four nodes of a 2D belt element must differ (triangles are not supported)");
      if (sbrid != 0)
        c.error(4, "SBRID: 2D belt elements do not pass retractors here (end the 2D belt in 1D elements)");
      if (slen != 0.0) c.error(5, "SLEN (initial slack) is not supported on 2D belt elements");
      ShellElements& s = ctx.model.shells;
      ctx.model.belts.shell_elements.push_back(static_cast<int>(s.size()));
      s.id.push_back(eid), s.part_index.push_back(pid), s.nodes.push_back({n1, n2, n3, n4});
      s.thickness.push_back({0.0, 0.0, 0.0, 0.0}), s.loc.push_back(ctx.loc(r->number));
      continue;
    }
    be.id.push_back(eid), be.part_index.push_back(pid), be.nodes.push_back({n1, n2});
    be.sbrid.push_back(sbrid), be.slen.push_back(slen), be.loc.push_back(ctx.loc(r->number));
  }
}

constexpr Field kRing1[] = {{"sbsrid", 10}, {"sbid1", 10}, {"sbid2", 10}, {"fc", 10},
                            {"sbrnid", 10}, {"ltime", 10}, {"fcs", 10},   {"onid", 10}};
constexpr Field kRing2[] = {{"k", 10},      {"funcid", 10}, {"direct", 10}, {"dc", 10},
                            {"unused", 10}, {"lcnffd", 10}, {"lcnffs", 10}};

void read_slipring(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltSlipring s;
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("SBSRID", kw.line);
  const Card c(kw, *l, kRing1);
  s.loc = ctx.loc(l->number);
  s.id = c.integer(0, 0);
  if (s.id <= 0) c.error(0, "missing slipring id");
  s.element1_id = c.id(1, IdKind::element), s.element2_id = c.id(2, IdKind::element);
  if (s.element1_id <= 0) c.error(1, "SBID1 (the first belt element) is required");
  if (s.element2_id <= 0) c.error(2, "SBID2 (the second belt element) is required");
  if (s.element1_id > 0 && s.element1_id == s.element2_id) c.error(2, "SBID2 must differ from SBID1");
  // FC, FCS < 0: |FC|, |FCS| name a curve of the (dynamic, static) coefficient vs time.
  const auto coefficient = [&](std::size_t k, double& value, int& curve_id) {
    value = c.real(k, 0.0);
    if (value >= 0.0) return;
    const double id = std::round(-value);
    value = 0.0;
    if (std::abs(-c.real(k, 0.0) - id) > 1e-6 * std::max(1.0, id) || id > 2e9)
      return c.error(k, fmt::format("{} < 0 names a curve (coefficient vs time) by -{}; {:g} is not an integer id",
                                    k == 3 ? "FC" : "FCS", k == 3 ? "FC" : "FCS", c.real(k, 0.0)));
    // An include's curve id offset, as for the other curve fields.
    curve_id = static_cast<int>(id) + static_cast<int>(ctx.offset(IdKind::curve));
  };
  coefficient(3, s.fc, s.fc_curve_id);
  s.node_id = c.id(4, IdKind::node);
  if (s.node_id == 0) c.error(4, "SBRNID (the slipring node) is required");
  if (s.node_id < 0)
    c.error(4,
            "a negative SBRNID (node set of a 2D belt slipring) is not supported: 2D belts pass sliprings and "
            "retractors as 1D elements here (join them, docs/theory/seatbelts.md)");
  s.ltime = c.real(5, 1e20);
  coefficient(6, s.fcs, s.fcs_curve_id);
  const int onid = c.integer(7, 0);
  if (onid != 0) {
    const auto l2 = kw.block.next_card();
    if (!l2) return kw.missing_card("K FUNCID DIRECT DC", l->number);
    const Card c2(kw, *l2, kRing2);
    if (c2.real(0, 0.0) != 0.0)
      c2.error(0,
               "K (orientation-dependent friction) is not computed (the formula it enters is not given by the "
               "sources hbm follows); leave it blank");
    if (c2.integer(1, 0) != 0)
      c2.error(1,
               "FUNCID (friction vs orientation angle) is not computed (the formula it enters is not given by the "
               "sources hbm follows); leave it blank");
    s.direct = c2.integer(2, 0);
    if (s.direct != 0 && s.direct != 12 && s.direct != 21)
      c2.error(2, fmt::format("DIRECT {} is not known (0 both ways, 12 only 1 to 2, 21 only 2 to 1)", s.direct));
    s.dc = c2.real(3, 0.0);
    if (s.dc < 0.0) c2.error(3, "DC (static-to-dynamic decay constant) must not be negative");
    s.lcnffd = c2.id(5, IdKind::curve), s.lcnffs = c2.id(6, IdKind::curve);
    if (s.lcnffd < 0) c2.error(5, "LCNFFD must be 0 or a curve id (coefficient increment vs normal force)");
    if (s.lcnffs < 0) c2.error(6, "LCNFFS must be 0 or a curve id (coefficient increment vs normal force)");
  }
  ctx.model.belts.sliprings.push_back(s);
  kw.reject_extra_rows();
}

constexpr Field kRet1[] = {{"sbrid", 10}, {"sbrnid", 10}, {"sbid", 10}, {"sid1", 10},
                           {"sid2", 10},  {"sid3", 10},   {"sid4", 10}, {"dsid", 10}};
constexpr Field kRet2[] = {{"tdel", 10}, {"pull", 10}, {"llcid", 10}, {"ulcid", 10},
                           {"lfed", 10}, {"lcfl", 10}, {"flopt", 10}};

void read_retractor(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltRetractor rt;
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("SBRID", kw.line);
  const Card c(kw, *l, kRet1);
  rt.loc = ctx.loc(l->number);
  rt.id = c.integer(0, 0);
  if (rt.id <= 0) c.error(0, "missing retractor id");
  rt.node_id = c.id(1, IdKind::node);
  if (rt.node_id == 0) c.error(1, "SBRNID (the retractor node) is required");
  if (rt.node_id < 0)
    c.error(1,
            "a negative SBRNID (node set of a 2D belt retractor) is not supported: 2D belts pass sliprings and "
            "retractors as 1D elements here (join them, docs/theory/seatbelts.md)");
  rt.element_id = c.id(2, IdKind::element);
  if (rt.element_id <= 0) c.error(2, "SBID (the belt element at the retractor) is required");
  for (int k = 0; k < 4; ++k) {
    rt.sensor_ids[k] = c.integer(3 + k, 0);
    if (rt.sensor_ids[k] < 0) c.error(3 + k, "a sensor id must not be negative");
  }
  if (c.integer(7, 0) != 0)
    c.error(7,
            "DSID (the sensor that deactivates the retractor) is not supported: its behaviour is described only in "
            "the manual's remarks, which hbm's sources do not have");
  const auto l2 = kw.block.next_card();
  if (!l2) return kw.missing_card("TDEL PULL LLCID", l->number);
  const Card c2(kw, *l2, kRet2);
  rt.tdel = c2.real(0, 0.0);
  if (rt.tdel < 0.0) c2.error(0, "TDEL must not be negative");
  rt.pull = c2.real(1, 0.0);
  if (rt.pull < 0.0) c2.error(1, "PULL must not be negative");
  rt.llcid = c2.id(2, IdKind::curve);
  if (rt.llcid <= 0) c2.error(2, "LLCID (loading curve, force vs pull-out) is required");
  rt.ulcid = c2.id(3, IdKind::curve);
  if (rt.ulcid < 0) c2.error(3, "ULCID must be 0 (unload along LLCID) or a curve id");
  rt.lfed = c2.real(4, 0.0);
  if (rt.lfed < 0.0) c2.error(4, "LFED must not be negative");
  rt.lcfl = c2.id(5, IdKind::curve);
  if (rt.lcfl < 0) c2.error(5, "LCFL must be 0 or a curve id (points: *SENSOR_SWITCH id, force limit)");
  rt.flopt = c2.integer(6, 0);
  if (rt.flopt < 0 || rt.flopt > 2)
    c2.error(6, fmt::format("FLOPT {} is not known (0 switches in sequence, 1 the most recently fired, 2 the least "
                            "force of the fired)",
                            rt.flopt));
  ctx.model.belts.retractors.push_back(rt);
  kw.reject_extra_rows();
}

constexpr Field kSen1[] = {{"sbsid", 10}, {"sbstyp", 10}, {"sbsfl", 10}};
constexpr Field kSenAcc[] = {{"nid", 10}, {"dof", 10}, {"acc", 10}, {"atime", 10}};
constexpr Field kSenRate[] = {{"sbrid", 10}, {"pulrat", 10}, {"pultim", 10}};
constexpr Field kSenTime[] = {{"time", 10}};
constexpr Field kSenDist[] = {{"nid1", 10}, {"nid2", 10}, {"dmx", 10}, {"dmn", 10}};
constexpr Field kSenPull[] = {{"sbrid", 10}, {"pulmx", 10}, {"pulmn", 10}};

void read_sensor(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltSensor s;
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("SBSID", kw.line);
  const Card c(kw, *l, kSen1);
  s.loc = ctx.loc(l->number);
  s.id = c.integer(0, 0);
  if (s.id <= 0) c.error(0, "missing sensor id");
  const int type = c.integer(1, 1);
  if (type < 1 || type > 5)
    return c.error(
        1,
        fmt::format("SBSTYP {} is not known (1 acceleration, 2 pull-out rate, 3 time, 4 distance, 5 pull-out)", type));
  s.type = static_cast<BeltSensor::Type>(type);
  s.sbsfl = c.integer(2, 0);
  if (s.sbsfl != 0 && s.sbsfl != 1) c.error(2, "SBSFL must be 0 or 1");
  const auto l2 = kw.block.next_card();
  if (!l2) return kw.missing_card("the type card", l->number);
  switch (s.type) {
    case BeltSensor::Type::acceleration: {
      const Card c2(kw, *l2, kSenAcc);
      s.node_id = c2.id(0, IdKind::node);
      if (s.node_id <= 0) c2.error(0, "NID is required");
      s.dof = c2.integer(1, 1);
      if (s.dof < 1 || s.dof > 4) c2.error(1, fmt::format("DOF {} is not known (1 x, 2 y, 3 z, 4 magnitude)", s.dof));
      s.acc = c2.real(2, 0.0);
      if (!(s.acc > 0.0)) c2.error(2, "ACC (activating acceleration) must be > 0");
      s.atime = c2.real(3, 0.0);
      if (s.atime < 0.0) c2.error(3, "ATIME must not be negative");
      break;
    }
    case BeltSensor::Type::pull_rate: {
      const Card c2(kw, *l2, kSenRate);
      s.retractor_id = c2.integer(0, 0);
      if (s.retractor_id <= 0) c2.error(0, "SBRID (a retractor) is required");
      s.pulrat = c2.real(1, 0.0);
      if (!(s.pulrat > 0.0)) c2.error(1, "PULRAT must be > 0");
      s.pultim = c2.real(2, 0.0);
      if (s.pultim < 0.0) c2.error(2, "PULTIM must not be negative");
      break;
    }
    case BeltSensor::Type::time: {
      const Card c2(kw, *l2, kSenTime);
      s.time = c2.real(0, 0.0);
      if (s.time < 0.0) c2.error(0, "TIME must not be negative");
      break;
    }
    case BeltSensor::Type::distance: {
      const Card c2(kw, *l2, kSenDist);
      s.node1_id = c2.id(0, IdKind::node), s.node2_id = c2.id(1, IdKind::node);
      if (s.node1_id <= 0) c2.error(0, "NID1 is required");
      if (s.node2_id <= 0) c2.error(1, "NID2 is required");
      s.dmx = c2.real(2, 0.0), s.dmn = c2.real(3, 0.0);
      if (s.dmx <= 0.0 && s.dmn <= 0.0) c2.error(2, "give DMX (fires above) or DMN (fires below), > 0");
      break;
    }
    case BeltSensor::Type::pullout: {
      const Card c2(kw, *l2, kSenPull);
      s.retractor_id = c2.integer(0, 0);
      if (s.retractor_id <= 0) c2.error(0, "SBRID (a retractor) is required");
      s.pulmx = c2.real(1, 1e16), s.pulmn = c2.real(2, -1e16);
      break;
    }
  }
  ctx.model.belts.sensors.push_back(s);
  kw.reject_extra_rows();
}

constexpr Field kPre1[] = {{"sbprid", 10}, {"sbprty", 10}, {"sbsid1", 10},
                           {"sbsid2", 10}, {"sbsid3", 10}, {"sbsid4", 10}};
constexpr Field kPre2[] = {{"sbrid", 10}, {"time", 10}, {"ptlcid", 10}, {"lmtfrc", 10}, {"lmtpin", 10}};

void read_pretensioner(Keyword& kw) {
  Context& ctx = kw.ctx;
  BeltPretensioner p;
  const auto l = kw.block.next_card();
  if (!l) return kw.missing_card("SBPRID", kw.line);
  const Card c(kw, *l, kPre1);
  p.loc = ctx.loc(l->number);
  p.id = c.integer(0, 0);
  if (p.id <= 0) c.error(0, "missing pretensioner id");
  const int type = c.integer(1, 1);
  using T = BeltPretensioner::Type;
  switch (type) {
    case 1:
      p.type = T::pull_in;
      break;
    case 2:
      p.type = T::spring_on;
      break;
    case 3:
      p.type = T::spring_off;
      break;
    case 4:
      p.type = T::force;
      break;
    case 5:
      p.type = T::pull_in_limited;
      break;
    case 8:
      p.type = T::energy;
      break;
    case 9:
      p.type = T::energy_spring;
      break;
    default:
      c.error(1, fmt::format("SBPRTY {} is not computed (1, 2, 3, 4, 5, 8 and 9 are; 6 and 7, the combined and "
                             "independent retractor types, are not: their behaviour is described only in the "
                             "manual's remarks, which hbm's sources do not have)",
                             type));
  }
  for (int k = 0; k < 4; ++k) {
    p.sensor_ids[k] = c.integer(2 + k, 0);
    if (p.sensor_ids[k] < 0) c.error(2 + k, "a sensor id must not be negative");
  }
  const auto l2 = kw.block.next_card();
  if (!l2) return kw.missing_card("SBRID TIME PTLCID", l->number);
  const Card c2(kw, *l2, kPre2);
  p.retractor_id = c2.integer(0, 0);
  if (p.retractor_id <= 0)
    c2.error(0, p.acts_on_spring() ? "SBRID (the *ELEMENT_DISCRETE spring of SBPRTY 2, 3 and 9) is required"
                                   : "SBRID (the retractor the pretensioner acts on) is required");
  p.time = c2.real(1, 0.0);
  if (p.time < 0.0) c2.error(1, "TIME must not be negative");
  p.ptlcid = c2.id(2, IdKind::curve);
  if (p.ptlcid <= 0 && !p.switches_spring()) c2.error(2, "PTLCID (pull-in, force or energy vs time curve) is required");
  p.lmtfrc = c2.real(3, 0.0);
  if (p.lmtfrc < 0.0) c2.error(3, "LMTFRC must not be negative");
  if (p.lmtfrc != 0.0 && p.type != T::force && p.type != T::pull_in_limited && p.type != T::energy)
    c2.error(3, "LMTFRC applies to SBPRTY 4, 5 and 8 here (LS-DYNA: types 4 to 8; 6 and 7 are not computed; not 9, "
                "the buckle/anchor spring)");
  p.lmtpin = c2.real(4, 0.0);
  if (p.lmtpin < 0.0) c2.error(4, "LMTPIN must not be negative");
  if (p.lmtpin != 0.0 && p.switches_spring())
    c2.error(4, "LMTPIN (pull-in limit) applies to the retractor types 1, 4, 5, 8 and to 9 (the spring's shortening)");
  ctx.model.belts.pretensioners.push_back(p);
  kw.reject_extra_rows();
}

}  // namespace

void register_belt_cards(Registry& r) {
  r.add({"MAT_SEATBELT", [](Keyword& kw) { read_mat_seatbelt(kw, false); }, kTitleOption});
  r.add({"MAT_B01", [](Keyword& kw) { read_mat_seatbelt(kw, false); }, kTitleOption});
  r.add({"MAT_SEATBELT_2D", [](Keyword& kw) { read_mat_seatbelt(kw, true); }, kTitleOption});
  r.add({"MAT_B01_2D", [](Keyword& kw) { read_mat_seatbelt(kw, true); }, kTitleOption});
  r.add({"SECTION_SEATBELT", read_section_seatbelt, kTitleOption});
  r.add({"ELEMENT_SEATBELT", read_element_seatbelt, 0});
  r.add({"ELEMENT_SEATBELT_SLIPRING", read_slipring, 0});
  r.add({"ELEMENT_SEATBELT_RETRACTOR", read_retractor, 0});
  r.add({"ELEMENT_SEATBELT_SENSOR", read_sensor, 0});
  r.add({"ELEMENT_SEATBELT_PRETENSIONER", read_pretensioner, 0});
}

}  // namespace hbm::deck
