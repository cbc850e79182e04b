// Control-volume airbags (docs/theory/airbags.md): *AIRBAG_SIMPLE_AIRBAG_MODEL,
// *AIRBAG_WANG_NEFSKE, _POP, _JETTING (each also _ID). What hbm does not model
// is refused by field name; the jetting cards are read and reported as ignored.
// Values are checked here, ids and the surface in decks/resolve_airbags.cpp.
// Definitions: solver/model_airbags.hpp.

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "decks/card.hpp"
#include "decks/registry.hpp"
#include "decks/text.hpp"

namespace hbm::deck {
namespace {

constexpr Field kCard1[] = {{"sid", 10},  {"sidtyp", 10}, {"rbid", 10}, {"vsca", 10},
                            {"psca", 10}, {"vini", 10},   {"mwd", 10},  {"spsf", 10}};
constexpr Field kSimple2[] = {{"cv", 10}, {"cp", 10}, {"t", 10},  {"lcid", 10},
                              {"mu", 10}, {"a", 10},  {"pe", 10}, {"ro", 10}};
constexpr Field kSimple3[] = {{"lou", 10}, {"text", 10}, {"a", 10}, {"b", 10}, {"mw", 10}, {"gasc", 10}};
constexpr Field kWang2[] = {{"cv", 10},   {"cp", 10},   {"t", 10},    {"lct", 10},
                            {"lcmt", 10}, {"tvol", 10}, {"lcdt", 10}, {"iabt", 10}};
constexpr Field kWang3[] = {{"c23", 10},  {"lcc23", 10},  {"a23", 10},  {"lca23", 10},
                            {"cp23", 10}, {"lccp23", 10}, {"ap23", 10}, {"lcap23", 10}};
constexpr Field kWang4[] = {{"pe", 10},    {"ro", 10},   {"gc", 10},  {"lcefr", 10},
                            {"pover", 10}, {"ppop", 10}, {"opt", 10}, {"knkdn", 10}};
constexpr Field kWang5[] = {{"ioc", 10}, {"ioa", 10}, {"ivol", 10}, {"iro", 10}, {"it", 10}, {"lcbf", 10}};
constexpr Field kWang6[] = {{"text", 10}, {"a", 10}, {"b", 10}, {"mw", 10}, {"gasc", 10}, {"hconv", 10}};
constexpr Field kPop[] = {{"tdp", 10},   {"axp", 10},   {"ayp", 10}, {"azp", 10},
                          {"amagp", 10}, {"tdurp", 10}, {"tda", 10}, {"rbidp", 10}};
constexpr Field kJet1[] = {{"xjfp", 10}, {"yjfp", 10}, {"zjfp", 10}, {"xjvh", 10},
                           {"yjvh", 10}, {"zjvh", 10}, {"ca", 10},   {"beta", 10}};
constexpr Field kJet2[] = {{"xsjfp", 10}, {"ysjfp", 10}, {"zsjfp", 10}, {"psid", 10},
                           {"angle", 10}, {"node1", 10}, {"node2", 10}, {"node3", 10}};

/// A card kept as text: the Block reuses its line buffer.
struct SavedLine {
  std::string text;
  int number = 0;
  Line line() const { return {text, number}; }
};

/// Non-default value of a real field that hbm does not model: an error naming it.
void refuse_real(const Card& c, std::size_t i, double def, std::string_view what) {
  if (!c.blank(i) && c.real(i, def) != def)
    c.error(i, fmt::format("{} is not supported by hbm (leave it {})", what, def));
}
void refuse_curve(const Card& c, std::size_t i, std::string_view what) {
  if (!c.blank(i) && c.integer(i, 0) != 0) c.error(i, fmt::format("{} is not supported by hbm (leave it 0)", what));
}
/// Fields that LS-DYNA reads only in a case hbm refuses elsewhere: a warning when given.
void ignored_if_given(Keyword& kw, const Card& c, std::size_t first, std::size_t last, std::string_view why) {
  for (std::size_t i = first; i <= last && i < c.size(); ++i)
    if (!c.blank(i) && c.real(i, 0.0) != 0.0)
      kw.ctx.warn(kw.ref(c.line()), fmt::format("{} ignored: {}", to_upper(std::string(c.name(i))), why));
}

/// A real field that holds a constant (>= 0) or, negative, a curve id (|value|).
void constant_or_curve(Keyword& kw, const Card& c, std::size_t i, double& value, int& curve_id) {
  const double v = c.real(i, 0.0);
  if (v >= 0.0) {
    value = v;
    return;
  }
  if (v != std::floor(v)) return c.error(i, fmt::format("{} < 0 must be a curve id (a whole number)", v));
  curve_id = static_cast<int>(-v) + static_cast<int>(kw.ctx.offset(IdKind::curve));
}

int read_id_card(Keyword& kw, Airbag& ab) {
  const auto l = kw.block.next_card();
  if (!l) {
    kw.missing_card("ID (ID TITLE)", kw.line);
    return kw.line;
  }
  static constexpr Field kId[] = {{"id", 10}};
  const std::string_view t = l->text;
  const Line first{t.substr(0, std::min<std::size_t>(t.size(), 10)), l->number};
  const Card c(kw, first, kId);
  ab.id = c.integer(0, 0);
  if (ab.id <= 0) c.error(0, "ID must be > 0");
  if (t.size() > 10) ab.title = std::string(trim(t.substr(10, std::min<std::size_t>(t.size() - 10, 70))));
  return l->number;
}

/// Card 1 (SID SIDTYP RBID VSCA PSCA VINI MWD SPSF), shared by every *AIRBAG_.
bool read_card1(Keyword& kw, Airbag& ab) {
  if (kw.id) read_id_card(kw, ab);
  const auto l = kw.block.next_card();
  if (!l) {
    kw.missing_card("1 (SID SIDTYP RBID ...)", kw.line);
    return false;
  }
  const Card c(kw, *l, kCard1);
  ab.loc = kw.ctx.loc(l->number);
  ab.keyword = kw.ctx.keyword_name(kw.ctx.kw);
  ab.sid = c.id(0, IdKind::set);
  if (ab.sid <= 0) c.error(0, "SID (the segment or part set of the bag surface) is required");
  ab.sidtyp = c.integer(1, 0);
  if (ab.sidtyp != 0 && ab.sidtyp != 1)
    c.error(1, fmt::format("SIDTYP {} is not known (0: segment set, 1: part set)", ab.sidtyp));
  refuse_curve(c, 2, "RBID (a rigid body carrying the inflator sensor)");
  refuse_real(c, 3, 1.0, "VSCA (volume scale factor)");
  refuse_real(c, 4, 1.0, "PSCA (pressure scale factor)");
  refuse_real(c, 5, 0.0, "VINI (initial filled volume)");
  refuse_real(c, 6, 0.0, "MWD (mass-weighted damping)");
  refuse_real(c, 7, 0.0, "SPSF (stagnation pressure scale factor)");
  return true;
}

/// CV and CP: constant heat capacities, 0 < CV < CP; CV = 0 selects the
/// temperature-dependent heats of the TEXT A B MW GASC card (CP then unused).
void read_heats(const Card& c, Airbag& ab) {
  ab.cv = c.real(0, 0.0), ab.cp = c.real(1, 0.0);
  ab.variable_heats = ab.cv == 0.0;
  if (ab.variable_heats) return;
  if (ab.cv < 0.0) c.error(0, "CV must be > 0 (or 0: heat capacities from A, B, MW, GASC)");
  if (!(ab.cp > ab.cv)) c.error(1, fmt::format("CP {} must exceed CV {} (gamma = CP/CV > 1)", ab.cp, ab.cv));
}

/// TEXT A B MW GASC from fields first..first+4 (CV = 0): per mole cp = A + B T,
/// cv = cp - GASC, so cv > 0 needs A > GASC; B < 0 (cv falling with T) is refused.
void read_variable_heats(Keyword& kw, const Card& c, std::size_t first, Airbag& ab) {
  ab.text = c.real(first, 0.0), ab.heat_a = c.real(first + 1, 0.0), ab.heat_b = c.real(first + 2, 0.0);
  ab.mw = c.real(first + 3, 0.0), ab.gasc = c.real(first + 4, 0.0);
  if (ab.text < 0.0) c.error(first, "TEXT (ambient temperature) must not be negative");
  if (!(ab.mw > 0.0)) c.error(first + 3, "MW (molecular weight of the gas) must be > 0 when CV = 0");
  if (!(ab.gasc > 0.0)) c.error(first + 4, "GASC (universal gas constant) must be > 0 when CV = 0");
  if (!(ab.heat_a > ab.gasc))
    c.error(first + 1, fmt::format("A {} must exceed GASC {} (the molar cv = A - GASC + B T must be > 0)", ab.heat_a,
                                   ab.gasc));
  if (ab.heat_b < 0.0)
    c.error(first + 2, "B < 0 is not supported by hbm (cv = (A - GASC + B T)/MW would fall to 0 at high T)");
  // The bag starts with the ambient gas PE, RO, so at T = PE MW / (RO GASC); TEXT is that temperature.
  if (ab.text > 0.0 && ab.pe > 0.0 && ab.ro > 0.0 && ab.mw > 0.0 && ab.gasc > 0.0) {
    const double t0 = ab.pe * ab.mw / (ab.ro * ab.gasc);
    if (std::abs(ab.text / t0 - 1.0) > 1e-3)
      kw.ctx.warn(kw.ref(c.line()), fmt::format("TEXT {} differs from the ambient gas temperature PE MW / (RO GASC) = "
                                                "{:.6g}: hbm starts the bag from PE and RO",
                                                ab.text, t0));
  }
}

void read_ambient(const Card& c, std::size_t pe, std::size_t ro, Airbag& ab) {
  ab.pe = c.real(pe, 0.0), ab.ro = c.real(ro, 0.0);
  if (!(ab.pe > 0.0)) c.error(pe, "PE (ambient pressure) must be > 0");
  if (!(ab.ro > 0.0)) c.error(ro, "RO (ambient density) must be > 0");
}

void read_simple(Keyword& kw) {
  Context& ctx = kw.ctx;
  Airbag ab;
  ab.kind = Airbag::Kind::simple;
  if (!read_card1(kw, ab)) return;
  const auto l2 = kw.block.next_card();
  if (!l2) return kw.missing_card("2 (CV CP T LCID MU A PE RO)", ab.loc.line);
  const Card c2(kw, *l2, kSimple2);
  ab.gas_loc = ab.vent_loc = ab.ambient_loc = ctx.loc(l2->number);
  read_heats(c2, ab);
  ab.t_inflator = c2.real(2, 0.0);
  if (!(ab.t_inflator > 0.0)) c2.error(2, "T (inflator gas temperature) must be > 0");
  ab.mdot_curve_id = c2.id(3, IdKind::curve);
  if (ab.mdot_curve_id <= 0) c2.error(3, "LCID (inflator mass flow rate vs time) is required");
  constant_or_curve(kw, c2, 4, ab.vent_coef, ab.vent_coef_curve_id);
  constant_or_curve(kw, c2, 5, ab.vent_area, ab.vent_area_curve_id);
  read_ambient(c2, 6, 7, ab);
  if (const auto l3 = kw.block.next_card()) {  // optional: LOU TEXT A B MW GASC
    const Card c3(kw, *l3, kSimple3);
    ab.outflow_curve_id = c3.id(0, IdKind::curve);
    if (ab.outflow_curve_id < 0) c3.error(0, "LOU must be a curve id (mass flow out vs gauge pressure) or 0");
    if (ab.variable_heats)
      read_variable_heats(kw, c3, 1, ab);
    else
      ignored_if_given(kw, c3, 1, 5, "used only with CV = 0 (hbm takes CV and CP of card 2)");
  } else if (ab.variable_heats) {
    c2.error(0, "CV = 0 needs card 3 (LOU TEXT A B MW GASC) with the heat capacity data");
  }
  ctx.model.airbags.bags.push_back(std::move(ab));
  kw.reject_extra_rows();
}

enum Variant : unsigned { kPlain = 0, kPopCard = 1, kJetting = 2 };

template <unsigned V>
void read_wang_nefske(Keyword& kw) {
  Context& ctx = kw.ctx;
  Airbag ab;
  ab.kind = Airbag::Kind::wang_nefske;
  if (!read_card1(kw, ab)) return;
  const auto l2 = kw.block.next_card();
  if (!l2) return kw.missing_card("2 (CV CP T LCT LCMT TVOL LCDT IABT)", ab.loc.line);
  const Card c2(kw, *l2, kWang2);
  ab.gas_loc = ctx.loc(l2->number);
  read_heats(c2, ab);
  ab.t_inflator = c2.real(2, 0.0);
  ab.t_curve_id = c2.id(3, IdKind::curve);
  if (ab.t_curve_id < 0) c2.error(3, "LCT must be a curve id (inflator gas temperature vs time) or 0");
  if (ab.t_curve_id == 0 && !(ab.t_inflator > 0.0))
    c2.error(2, "T (inflator gas temperature) must be > 0 when LCT is 0");
  ab.mdot_curve_id = c2.id(4, IdKind::curve);
  if (ab.mdot_curve_id == 0)
    c2.error(4, "LCMT 0 (the inflator tank model of card IOC IOA IVOL IRO IT LCBF) is not supported by hbm; "
                "give the mass flow rate curve");
  else if (ab.mdot_curve_id < 0)
    c2.error(4, "LCMT must be a curve id (inflator mass flow rate vs time)");
  refuse_real(c2, 5, 0.0, "TVOL (inflator tank volume: LCMT would be a tank pressure curve)");
  refuse_curve(c2, 6, "LCDT (inflator temperature rate curve)");
  refuse_real(c2, 7, 0.0, "IABT (initial bag temperature; hbm starts from the ambient gas PE, RO)");

  const auto l3 = kw.block.next_card();
  if (!l3) return kw.missing_card("3 (C23 LCC23 A23 LCA23 CP23 LCCP23 AP23 LCAP23)", l2->number);
  const Card c3(kw, *l3, kWang3);
  ab.vent_loc = ctx.loc(l3->number);
  ab.vent_coef = c3.real(0, 0.0), ab.vent_area = c3.real(2, 0.0);
  ab.leak_coef = c3.real(4, 0.0), ab.leak_area = c3.real(6, 0.0);
  for (const std::size_t i : {0u, 2u, 4u, 6u})
    if (c3.real(i, 0.0) < 0.0) c3.error(i, "must not be negative (negative values select options hbm does not model)");
  refuse_curve(c3, 1, "LCC23 (vent orifice coefficient curve)");
  refuse_curve(c3, 3, "LCA23 (vent area curve)");
  refuse_curve(c3, 5, "LCCP23 (leakage coefficient curve)");
  refuse_curve(c3, 7, "LCAP23 (leakage area curve)");

  const auto l4 = kw.block.next_card();
  if (!l4) return kw.missing_card("4 (PE RO GC LCEFR POVER PPOP OPT KNKDN)", l3->number);
  const Card c4(kw, *l4, kWang4);
  ab.ambient_loc = ctx.loc(l4->number);
  read_ambient(c4, 0, 1, ab);
  ab.gc = c4.real(2, 0.0);
  if (!(ab.gc > 0.0)) c4.error(2, "GC (gravitational conversion constant, 1 in consistent units) must be > 0");
  ab.outflow_curve_id = c4.id(3, IdKind::curve);
  if (ab.outflow_curve_id < 0) c4.error(3, "LCEFR must be a curve id (exit mass flow rate vs gauge pressure) or 0");
  refuse_real(c4, 4, 0.0, "POVER (initial overpressure)");
  ab.ppop = c4.real(5, 0.0);
  if (ab.ppop < 0.0) c4.error(5, "PPOP (gauge pressure opening the vents) must not be negative");
  const int opt = c4.whole(6, 0);
  ab.opt = opt;
  if (opt != 0 && opt != 1)
    c4.error(6, fmt::format("OPT {} is not supported by hbm (1: Wang-Nefske orifice without blockage; 2 blockage, "
                            "3-6 Graefe-Krummheuer-Siejak or porous-medium leakage, 7-8 volume outflow curve)",
                            opt));
  // OPT 1: the fabric leaks through *MAT_FABRIC FLC FAC, and CP23, AP23 are set to zero.
  if (opt == 1 && (ab.leak_coef != 0.0 || ab.leak_area != 0.0)) {
    ctx.warn(kw.ref(l4->number), "OPT 1: CP23 and AP23 are set to zero (the fabric leakage comes from the "
                                 "*MAT_FABRIC FLC and FAC of the bag's parts)");
    ab.leak_coef = ab.leak_area = 0.0;
  }
  refuse_curve(c4, 7, "KNKDN (knock-down pressure scale curve)");

  // What follows: the inflator card (IOC ...) and the CV = 0 card (TEXT ...),
  // which hbm does not use (LCMT > 0, CV > 0), then the _POP card and the two
  // _JETTING cards. Decks give the first two or leave them out: the count decides.
  std::vector<SavedLine> rest;
  while (const auto l = kw.block.next_card()) rest.push_back({std::string(l->text), l->number});
  const std::size_t tail = (V & kPopCard ? 1u : 0u) + (V & kJetting ? 2u : 0u);
  auto blank_line = [](const SavedLine& s) { return trim(s.text).empty(); };
  while (rest.size() > tail + 2 && blank_line(rest.back())) rest.pop_back();
  while (rest.size() > tail && rest.size() != tail + 2 && blank_line(rest.back())) rest.pop_back();
  std::size_t k = 0;
  if (rest.size() == tail + 2) {
    const SavedLine s5 = rest[k++], s6 = rest[k++];
    const Card c5(kw, s5.line(), kWang5);
    ignored_if_given(kw, c5, 0, 5, "the inflator tank model is used only with LCMT 0 (hbm takes the LCMT curve)");
    const Card c6(kw, s6.line(), kWang6);
    if (ab.variable_heats)
      read_variable_heats(kw, c6, 0, ab);
    else
      ignored_if_given(kw, c6, 0, 4, "used only with CV = 0 (hbm takes CV and CP of card 2)");
    refuse_real(c6, 5, 0.0, "HCONV (convective heat loss)");
  } else if (ab.variable_heats && rest.size() == tail) {
    c2.error(0, "CV = 0 needs cards 5 and 6 (IOC ... and TEXT A B MW GASC HCONV) with the heat capacity data");
  } else if (rest.size() != tail) {
    const int at = rest.empty() ? l4->number : rest.front().number;
    ctx.error(at, "",
              fmt::format("{} cards after card 4, expected {} ({}) or {} with the IOC and TEXT cards", rest.size(), tail,
                          tail == 0 ? "none" : (V & kJetting ? (V & kPopCard ? "POP, 2 jetting" : "2 jetting") : "POP"),
                          tail + 2));
    ctx.model.airbags.bags.push_back(std::move(ab));
    return;
  }
  if (V & kPopCard) {
    const SavedLine s = rest[k++];
    const Card c(kw, s.line(), kPop);
    ab.pop_time = true;
    ab.tdp = c.real(0, 0.0);
    if (ab.tdp < 0.0) c.error(0, "TDP (time the vents open) must not be negative");
    for (std::size_t i = 1; i <= 6; ++i) refuse_real(c, i, 0.0, "the acceleration-triggered vent opening");
    refuse_curve(c, 7, "RBIDP (rigid body of the acceleration-triggered vent opening)");
  }
  if (V & kJetting) {
    const SavedLine s1 = rest[k++], s2 = rest[k++];
    const Card j1(kw, s1.line(), kJet1);
    const Card j2(kw, s2.line(), kJet2);
    for (std::size_t i = 0; i < j1.size(); ++i) (void)j1.real(i, 0.0);  // malformed fields are still errors
    for (std::size_t i = 0; i < 3; ++i) (void)j2.real(i, 0.0);
    (void)j2.id(3, IdKind::set), (void)j2.real(4, 0.0);
    for (std::size_t i = 5; i < 8; ++i) (void)j2.id(i, IdKind::node);
    ctx.warn(kw.ref(s1.number),
             "jetting cards read and ignored: hbm applies the uniform bag pressure only (no jet pressure on the "
             "segments in the jet cone)");
  }
  ctx.model.airbags.bags.push_back(std::move(ab));
}

}  // namespace

void register_airbag_cards(Registry& r) {
  r.add({"AIRBAG_SIMPLE_AIRBAG_MODEL", read_simple, kIdOption});
  r.add({"AIRBAG_WANG_NEFSKE", read_wang_nefske<kPlain>, kIdOption});
  r.add({"AIRBAG_WANG_NEFSKE_POP", read_wang_nefske<kPopCard>, kIdOption});
  r.add({"AIRBAG_WANG_NEFSKE_JETTING", read_wang_nefske<kJetting>, kIdOption});
  r.add({"AIRBAG_WANG_NEFSKE_JETTING_POP", read_wang_nefske<kJetting | kPopCard>, kIdOption});
}

}  // namespace hbm::deck
