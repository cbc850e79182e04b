// *MAT_ELASTIC (001), *MAT_VISCOELASTIC (006), *MAT_PIECEWISE_LINEAR_PLASTICITY
// (024), *MAT_MOONEY-RIVLIN_RUBBER (027), *MAT_NULL (009), *MAT_FABRIC (034),
// *MAT_CABLE_DISCRETE_BEAM (071) and the discrete-element laws S01, S02, S04,
// S06, *MAT_RIGID (020), each with _TITLE. Range checks that make a law meaningless (density,
// moduli, Poisson ratio, stiffness) are errors here.

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "decks/card.hpp"
#include "decks/cards_rigid.hpp"
#include "decks/include_tree.hpp"
#include "decks/material_card.hpp"
#include "materials/law_cards.hpp"
#include "decks/registry.hpp"

namespace hbm::deck {

std::optional<Card> first_material_card(Keyword& kw, std::span<const Field> layout, Material& mat, const char* keyword) {
  mat.keyword = keyword;
  if (kw.title) mat.title = kw.read_title();
  const auto l = kw.block.next_card();
  if (!l) {
    kw.missing_card("material", kw.line);
    return std::nullopt;
  }
  Card c(kw, *l, layout);
  mat.id = c.id(0, IdKind::material);
  mat.loc = kw.ctx.loc(l->number);
  if (mat.id <= 0) c.error(0, "missing material id");
  return c;
}

std::optional<Card> next_material_card(Keyword& kw, std::span<const Field> layout) {
  const auto l = kw.block.next_card();
  if (!l) return std::nullopt;
  return Card(kw, *l, layout);
}

double read_density(const Card& c, std::size_t i) {
  const double rho = c.real(i);
  if (rho <= 0.0) c.error(i, "density must be > 0");
  return rho;
}

double read_modulus(const Card& c, std::size_t i, const char* what) {
  const double v = c.real(i);
  if (v <= 0.0) c.error(i, std::string(what) + " must be > 0");
  return v;
}

double read_poisson(const Card& c, std::size_t i) {
  const double nu = c.real(i);
  if (!(nu > -1.0 && nu < 0.5)) c.error(i, "Poisson ratio must be in (-1, 0.5)");
  return nu;
}

void read_curve_id(const Card& c, std::size_t i, CurveRef& ref) { ref.id = c.id(i, IdKind::curve); }

void add_material(Keyword& kw, Material mat, MaterialRaw raw) {
  raw.ref = kw.ctx.ref(mat.loc.line);
  kw.ctx.model.materials.push_back(std::move(mat));
  kw.ctx.pending.materials.push_back(raw);
}

namespace {

std::optional<Card> first_card(Keyword& kw, std::span<const Field> layout, Material& mat, const char* keyword) {
  return first_material_card(kw, layout, mat, keyword);
}
std::optional<Card> next_card(Keyword& kw, std::span<const Field> layout) { return next_material_card(kw, layout); }
double density(const Card& c, std::size_t i) { return read_density(c, i); }
double modulus(const Card& c, std::size_t i, const char* what) { return read_modulus(c, i, what); }
double poisson(const Card& c, std::size_t i) { return read_poisson(c, i); }
void add(Keyword& kw, Material mat, MaterialRaw raw = {}) { add_material(kw, std::move(mat), std::move(raw)); }

constexpr Field kElastic[] = {{"mid", 10}, {"ro", 10}, {"e", 10},  {"pr", 10},
                              {"da", 10},  {"db", 10}, {"k", 10}, {"unused", 10}};

void read_elastic(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kElastic, mat, "*MAT_ELASTIC");
  if (!c) return;
  MatElasticParams p;
  p.rho = density(*c, 1);
  p.E = modulus(*c, 2, "Young's modulus E");
  p.nu = poisson(*c, 3);
  p.da = c->real(4);
  p.db = c->real(5);
  mat.params = p;
  add(kw, std::move(mat));
}

constexpr Field kViscoelastic[] = {{"mid", 10}, {"ro", 10}, {"bulk", 10}, {"g0", 10}, {"gi", 10}, {"beta", 10}};

void read_viscoelastic(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kViscoelastic, mat, "*MAT_VISCOELASTIC");
  if (!c) return;
  MatViscoelasticParams p;
  p.rho = density(*c, 1);
  p.K = modulus(*c, 2, "bulk modulus BULK");
  p.G0 = modulus(*c, 3, "short-time shear modulus G0");
  p.GI = c->real(4);
  p.beta = c->real(5);
  if (p.GI < 0.0) c->error(4, "long-time shear modulus GI must be >= 0");
  if (p.beta < 0.0) c->error(5, "decay constant BETA must be >= 0");
  mat.params = p;
  add(kw, std::move(mat));
}

constexpr Field kPlp1[] = {{"mid", 10},  {"ro", 10},   {"e", 10},    {"pr", 10},
                           {"sigy", 10}, {"etan", 10}, {"fail", 10}, {"tdel", 10}};
constexpr Field kPlp2[] = {{"c", 10},  {"p", 10},      {"lcss", 10},   {"lcsr", 10},
                           {"vp", 10}, {"unused", 10}, {"rfiltf", 10}};
constexpr Field kPlpEps[] = {{"eps1", 10}, {"eps2", 10}, {"eps3", 10}, {"eps4", 10},
                             {"eps5", 10}, {"eps6", 10}, {"eps7", 10}, {"eps8", 10}};
constexpr Field kPlpEs[] = {{"es1", 10}, {"es2", 10}, {"es3", 10}, {"es4", 10},
                            {"es5", 10}, {"es6", 10}, {"es7", 10}, {"es8", 10}};

void read_piecewise_linear_plasticity(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kPlp1, mat, "*MAT_PIECEWISE_LINEAR_PLASTICITY");
  if (!c) return;
  MatPiecewiseLinearPlasticityParams p;
  MaterialRaw raw;
  p.rho = density(*c, 1);
  p.E = modulus(*c, 2, "Young's modulus E");
  p.nu = poisson(*c, 3);
  p.sigy = c->real(4);
  p.etan = c->real(5);
  p.fail = c->real(6, 1e21);
  if (p.fail == 0.0) p.fail = 1e21;
  if (p.fail < 0.0) c->error(6, "FAIL < 0 (user failure subroutine) is not supported");
  p.tdel = c->real(7);
  if (const auto c2 = next_card(kw, kPlp2)) {
    p.c = c2->real(0);
    p.p = c2->real(1);
    raw.lcss = c2->id(2, IdKind::curve);
    raw.lcsr = c2->id(3, IdKind::curve);
    p.vp = c2->real(4);
    if (p.vp != 0.0 && p.vp != 1.0) c2->error(4, "VP must be 0 or 1");
    if (c2->real(6) != 0.0) c2->error(6, "RFILTF (strain-rate filtering) is not supported");
    if (p.c < 0.0 || p.p < 0.0) c2->error(p.c < 0.0 ? 0 : 1, "Cowper-Symonds C and P must be >= 0");
  }
  const auto c3 = next_card(kw, kPlpEps);
  const auto c4 = next_card(kw, kPlpEs);
  std::size_t n = 0;
  for (std::size_t i = 0; i < 8; ++i)
    if (c4 && c4->real(i) != 0.0) n = i + 1;
  for (std::size_t i = 0; i < n; ++i) {
    p.eps.push_back(c3 ? c3->real(i) : 0.0);
    p.es.push_back(c4->real(i));
    if (i > 0 && p.eps[i] < p.eps[i - 1]) c3->error(i, "EPS values must be non-decreasing");
  }
  if (raw.lcss != 0) {  // LCSS overrides EPS/ES and SIGY
    p.eps.clear();
    p.es.clear();
  } else if (n == 1) {
    c4->error(0, "EPS/ES need at least two points");
  } else if (n == 0 && p.sigy <= 0.0) {
    c->error(4, "yield stress SIGY must be > 0 when neither LCSS nor EPS/ES is given");
  }
  mat.params = p;
  add(kw, std::move(mat), raw);
}

constexpr Field kMooney1[] = {{"mid", 10}, {"ro", 10}, {"pr", 10}, {"a", 10}, {"b", 10}, {"ref", 10}};
constexpr Field kMooney2[] = {{"sgl", 10}, {"sw", 10}, {"st", 10}, {"lcid", 10}};

void read_mooney_rivlin(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kMooney1, mat, "*MAT_MOONEY-RIVLIN_RUBBER");
  if (!c) return;
  MatMooneyRivlinParams p;
  MaterialRaw raw;
  p.rho = density(*c, 1);
  p.nu = poisson(*c, 2);
  p.A = c->real(3);
  p.B = c->real(4);
  p.ref = c->real(5);
  if (p.ref != 0.0) c->error(5, "REF = 1 (reference geometry) is not supported");
  if (const auto c2 = next_card(kw, kMooney2)) {
    p.sgl = c2->real(0);
    p.sw = c2->real(1);
    p.st = c2->real(2);
    raw.lcid = c2->id(3, IdKind::curve);
  }
  if (raw.lcid == 0 && p.A + p.B <= 0.0) c->error(3, "A + B (half the shear modulus) must be > 0");
  if (raw.lcid != 0 && (p.sgl <= 0.0 || p.sw <= 0.0 || p.st <= 0.0))
    c->error(3, "the curve fit (LCID) needs SGL, SW and ST > 0");
  mat.params = p;
  add(kw, std::move(mat), raw);
}

constexpr Field kNull[] = {{"mid", 10},   {"ro", 10},    {"pc", 10}, {"mu", 10},
                           {"terod", 10}, {"cerod", 10}, {"ym", 10}, {"pr", 10}};

void read_null(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kNull, mat, "*MAT_NULL");
  if (!c) return;
  MatNullParams p;
  p.rho = density(*c, 1);
  p.pc = c->real(2);
  p.mu = c->real(3);
  p.terod = c->real(4);
  p.cerod = c->real(5);
  p.ym = c->real(6);
  p.pr = c->real(7);
  if (p.mu < 0.0) c->error(3, "viscosity MU must be >= 0");
  if (p.terod < 0.0) c->error(4, "TEROD must be >= 0");
  if (p.cerod < 0.0) c->error(5, "CEROD must be >= 0");
  if (p.ym < 0.0) c->error(6, "YM must be >= 0");
  if (!(p.pr > -1.0 && p.pr < 0.5)) c->error(7, "Poisson ratio must be in (-1, 0.5)");
  mat.params = p;
  add(kw, std::move(mat));
}

constexpr Field kFabric1[] = {{"mid", 10},  {"ro", 10},   {"ea", 10},   {"eb", 10},
                              {"ec", 10},   {"prba", 10}, {"prca", 10}, {"prcb", 10}};
constexpr Field kFabric2[] = {{"gab", 10}, {"gbc", 10}, {"gca", 10},    {"cse", 10},
                              {"el", 10},  {"prl", 10}, {"lratio", 10}, {"damp", 10}};
constexpr Field kFabric3[] = {{"aopt", 10}, {"flc", 10},  {"fac", 10},   {"ela", 10},
                              {"lnrc", 10}, {"form", 10}, {"fvopt", 10}, {"tsrfac", 10}};
constexpr Field kFabric5[] = {{"unused", 10}, {"rgbrth", 10}, {"a0ref", 10}, {"a1", 10},
                              {"a2", 10},     {"a3", 10},     {"x0", 10},    {"x1", 10}};
constexpr Field kFabric6[] = {{"v1", 10}, {"v2", 10}, {"v3", 10},   {"d1", 10},
                              {"d2", 10}, {"d3", 10}, {"beta", 10}, {"isrefg", 10}};
constexpr Field kFabric7[] = {{"lca", 10},  {"lcb", 10},   {"lcab", 10}, {"lcua", 10},
                              {"lcub", 10}, {"lcuab", 10}, {"rl", 10}};
constexpr Field kFabric8[] = {{"lcaa", 10},  {"lcbb", 10},  {"h", 10},     {"dt", 10},
                              {"unused", 10}, {"ecoat", 10}, {"scoat", 10}, {"tcoat", 10}};

void read_fabric(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kFabric1, mat, "*MAT_FABRIC");
  if (!c) return;
  MatFabricParams p;
  p.rho = density(*c, 1);
  p.ea = modulus(*c, 2, "Young's modulus EA");
  p.eb = modulus(*c, 3, "Young's modulus EB");
  p.ec = c->real(4);
  p.prba = c->real(5);
  p.prca = c->real(6);
  p.prcb = c->real(7);
  if (!(p.prba > -1.0 && p.prba < 1.0)) c->error(5, "Poisson ratio PRBA must be in (-1, 1)");
  if (!(p.prca > -1.0 && p.prca < 1.0)) c->error(6, "Poisson ratio PRCA must be in (-1, 1)");
  const auto c2 = next_card(kw, kFabric2);
  if (!c2) {
    c->error(0, "missing card 2 (GAB ...): the shear modulus GAB is required");
  } else {
    p.gab = modulus(*c2, 0, "shear modulus GAB");
    p.gbc = c2->real(1);
    p.gca = c2->real(2);
    p.cse = c2->real(3);
    p.el = c2->real(4);
    p.prl = c2->real(5);
    p.lratio = c2->real(6);
    p.damp = c2->real(7);
    if (p.cse != 0.0 && p.cse != 1.0) c2->error(3, "CSE must be 0 or 1");
    if (p.el < 0.0) c2->error(4, "liner modulus EL must be >= 0");
    if (p.el > 0.0 && !(p.prl > -1.0 && p.prl < 0.5)) c2->error(5, "liner Poisson ratio PRL must be in (-1, 0.5)");
    if (p.lratio < 0.0) c2->error(6, "LRATIO must be >= 0");
    if (p.damp < 0.0) c2->error(7, "DAMP must be >= 0");
  }
  int fvopt = 0;
  if (const auto c3 = next_card(kw, kFabric3)) {
    p.aopt = c3->real(0);
    p.flc = c3->real(1);
    p.fac = c3->real(2);
    p.ela = c3->real(3);
    p.lnrc = c3->real(4);
    p.form = c3->whole(5, 0);
    fvopt = c3->whole(6, 0);
    p.fvopt = fvopt;
    p.tsrfac = c3->real(7);
    if (p.aopt != 0.0 && p.aopt != 2.0 && p.aopt != 3.0)
      c3->error(0, p.aopt < 0.0 ? "AOPT < 0 (coordinate system id) is not supported"
                                : "AOPT must be 0, 2 or 3 (1 and 4 are for solids)");
    p.card3_loc = kw.ctx.loc(c3->line());
    // FLC < 0: |FLC| is a curve of time; FAC < 0: |FAC| a curve of absolute pressure
    // (used by *AIRBAG_WANG_NEFSKE OPT 1, resolved in decks/resolve_airbags.cpp).
    for (const std::size_t i : {1u, 2u}) {
      double& v = i == 1 ? p.flc : p.fac;
      if (v >= 0.0) continue;
      if (v != std::floor(v)) {
        c3->error(i, fmt::format("{} < 0 must be a curve id (a whole number)", i == 1 ? "FLC" : "FAC"));
      } else {
        (i == 1 ? p.flc_curve_id : p.fac_curve_id) =
            static_cast<int>(-v) + static_cast<int>(kw.ctx.offset(IdKind::curve));
      }
      v = 0.0;
    }
    if (p.ela < 0.0) c3->error(3, "ELA must be >= 0");
    if (p.lnrc != 0.0 && p.lnrc != 1.0) c3->error(4, "LNRC must be 0 or 1");
    const int form = static_cast<int>(p.form);
    if (form != 0 && form != 1 && form != 4 && form != 12 && form != 14 && form != -14)
      c3->error(5, "FORM " + std::to_string(form) + " is not supported (supported: 0, 1, 4, 12, 14, -14)");
    if (fvopt < 0) c3->error(6, "FVOPT < 0 (Anagonye-Wang porosity) is not supported");
    if (fvopt > 7) c3->error(6, "FVOPT must be 0-7");
    if (p.tsrfac < 0.0) c3->error(7, "TSRFAC < 0 (curve id) is not supported");
    else if (p.tsrfac >= 1.0) c3->error(7, "TSRFAC must be in [0, 1)");
  }
  if (fvopt < 0) next_card(kw, kFabric1);  // card 4 (L R C1 C2 C3), refused above
  if (const auto c5 = next_card(kw, kFabric5)) {
    if (c5->real(1) != 0.0)
      c5->error(1, "RGBRTH (birth time of an airbag reference geometry) is not supported");
    p.a0ref = c5->whole(2, 0);
    if (p.a0ref != 0 && p.a0ref != 1) c5->error(2, "A0REF must be 0 or 1");
    p.a = {c5->real(3), c5->real(4), c5->real(5)};
    if (c5->real(6) != 0.0 || c5->real(7) != 0.0)
      c5->error(c5->real(6) != 0.0 ? 6 : 7, "X0/X1 (*MAT_FABRIC_MAP coefficients) are not supported");
  }
  if (const auto c6 = next_card(kw, kFabric6)) {
    p.v = {c6->real(0), c6->real(1), c6->real(2)};
    p.d = {c6->real(3), c6->real(4), c6->real(5)};
    p.beta = c6->real(6);
    if (c6->whole(7, 0) != 0) c6->error(7, "ISREFG (initial stress from the reference geometry) is not supported");
  }
  const int form = static_cast<int>(p.form);
  MaterialRaw raw;
  if (form == 4 || form == 14 || form == -14)
    if (const auto c7 = next_card(kw, kFabric7)) {
      raw.lca = c7->id(0, IdKind::curve);
      raw.lcb = c7->id(1, IdKind::curve);
      raw.lcab = c7->id(2, IdKind::curve);
      for (std::size_t i = 0; i < 3; ++i)
        if (c7->integer(i) < 0) c7->error(i, "LCA/LCB/LCAB must be curve ids (or 0); tables are not supported");
      for (std::size_t i = 3; i < 6; ++i)
        if (c7->integer(i) != 0) {
          c7->error(i, "unloading curves (LCUA LCUB LCUAB) are not supported: unloading follows the loading curves");
          break;
        }
      if (c7->real(6) != 0.0) c7->error(6, "RL is not supported (must be 0)");
    }
  if (form == -14)
    if (const auto c8 = next_card(kw, kFabric8)) {
      if (c8->integer(0) != 0 || c8->integer(1) != 0)
        c8->error(c8->integer(0) != 0 ? 0 : 1, "LCAA/LCBB (rate-dependent curves) are not supported");
      if (c8->real(2) != 0.0) c8->error(2, "H (hysteresis) is not supported (must be 0)");
      p.dt = c8->real(3);
      for (std::size_t i = 5; i < 8; ++i)
        if (c8->real(i) != 0.0) {
          c8->error(i, "the coat (ECOAT SCOAT TCOAT) is not supported (must be 0)");
          break;
        }
    }
  if (p.aopt == 2.0) {
    const auto& a = p.a;
    const auto& d = p.d;
    if (a[0] * a[0] + a[1] * a[1] + a[2] * a[2] == 0.0 || d[0] * d[0] + d[1] * d[1] + d[2] * d[2] == 0.0)
      c->error(0, "AOPT = 2 needs nonzero vectors A (A1-A3) and D (D1-D3)");
  }
  if (p.aopt == 3.0 && p.v[0] * p.v[0] + p.v[1] * p.v[1] + p.v[2] * p.v[2] == 0.0)
    c->error(0, "AOPT = 3 needs a nonzero vector V (V1-V3)");
  if (p.aopt == 2.0 || p.aopt == 3.0) note_directional(kw.ctx, kw.ctx.ref(mat.loc.line));
  mat.params = p;
  add(kw, std::move(mat), raw);
}

constexpr Field kSpringElastic[] = {{"mid", 10}, {"k", 10}};

void read_spring_elastic(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kSpringElastic, mat, "*MAT_SPRING_ELASTIC");
  if (!c) return;
  MatSpringElasticParams p;
  p.k = modulus(*c, 1, "stiffness K");
  mat.params = p;
  add(kw, std::move(mat));
}

constexpr Field kDamperViscous[] = {{"mid", 10}, {"dc", 10}};

void read_damper_viscous(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kDamperViscous, mat, "*MAT_DAMPER_VISCOUS");
  if (!c) return;
  MatDamperViscousParams p;
  p.dc = modulus(*c, 1, "damping constant DC");
  mat.params = p;
  add(kw, std::move(mat));
}

constexpr Field kSpringNonlinear[] = {{"mid", 10}, {"lcd", 10}, {"lcr", 10}};

void read_spring_nonlinear_elastic(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kSpringNonlinear, mat, "*MAT_SPRING_NONLINEAR_ELASTIC");
  if (!c) return;
  MaterialRaw raw;
  raw.lcd = c->id(1, IdKind::curve);
  raw.lcr = c->id(2, IdKind::curve);
  if (raw.lcd <= 0) c->error(1, "missing force-deflection curve LCD");
  if (raw.lcr < 0) c->error(2, "LCR must be a curve id (or 0)");
  mat.params = MatSpringNonlinearElasticParams{};
  add(kw, std::move(mat), raw);
}

constexpr Field kSpringGeneral[] = {{"mid", 10},  {"lcdl", 10}, {"lcdu", 10},
                                    {"beta", 10}, {"tyi", 10},  {"cyi", 10}};

void read_spring_general_nonlinear(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kSpringGeneral, mat, "*MAT_SPRING_GENERAL_NONLINEAR");
  if (!c) return;
  MatSpringGeneralNonlinearParams p;
  MaterialRaw raw;
  raw.lcdl = c->id(1, IdKind::curve);
  raw.lcdu = c->id(2, IdKind::curve);
  p.beta = c->real(3);
  p.tyi = c->real(4);
  p.cyi = c->real(5);
  if (raw.lcdl <= 0) c->error(1, "missing loading curve LCDL");
  if (raw.lcdu <= 0) c->error(2, "missing unloading curve LCDU");
  if (p.beta < 0.0 || p.beta > 1.0) c->error(3, "BETA must be in [0, 1]");
  if (p.tyi < 0.0) c->error(4, "initial yield in tension TYI must be >= 0");
  if (p.cyi > 0.0) c->error(5, "initial yield in compression CYI must be <= 0");
  mat.params = p;
  add(kw, std::move(mat), raw);
}

constexpr Field kCable1[] = {{"mid", 10},    {"ro", 10},    {"e", 10},     {"lcid", 10},
                             {"f0", 10},     {"tmaxf0", 10}, {"tramp", 10}, {"iread", 10}};
constexpr Field kCable2[] = {{"output", 10}, {"tstart", 10}, {"fracl0", 10}, {"mxeps", 10}, {"mxfrc", 10}};

void read_cable_discrete_beam(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kCable1, mat, "*MAT_CABLE_DISCRETE_BEAM");
  if (!c) return;
  MatCableDiscreteBeamParams p;
  MaterialRaw raw;
  p.rho = density(*c, 1);
  p.e = c->real(2);
  raw.lcid = c->id(3, IdKind::curve);
  p.f0 = c->real(4);
  p.tmaxf0 = c->real(5);
  p.tramp = c->real(6);
  p.iread = c->whole(7, 0);
  if (p.e == 0.0 && raw.lcid <= 0) c->error(2, "E (modulus if > 0, stiffness if < 0) or a curve LCID is required");
  if (p.tmaxf0 < 0.0) c->error(5, "TMAXF0 must be >= 0");
  if (p.tramp < 0.0) c->error(6, "TRAMP must be >= 0");
  if (p.iread != 0 && p.iread != 1) c->error(7, "IREAD must be 0 or 1");
  if (p.iread == 1) {
    if (const auto c2 = next_card(kw, kCable2)) {
      p.output = c2->whole(0, 0);
      if (p.output != 0 && p.output != 1) c2->error(0, "OUTPUT must be 0 or 1");
      if (c2->real(1) != 0.0) c2->error(1, "TSTART (cable birth time) is not supported");
      if (c2->real(2) != 0.0) c2->error(2, "FRACL0 (initial length fraction) is not supported");
      const double mxeps = c2->real(3, 1e20), mxfrc = c2->real(4, 1e20);
      if ((mxeps != 0.0 && mxeps < 1e20) || (mxfrc != 0.0 && mxfrc < 1e20))
        c2->error(mxeps != 0.0 && mxeps < 1e20 ? 3 : 4, "cable failure (MXEPS, MXFRC) is not supported");
    }
  }
  mat.params = p;
  add(kw, std::move(mat), raw);
}


constexpr Field kRigid1[] = {{"mid", 10}, {"ro", 10},     {"e", 10}, {"pr", 10},
                             {"n", 10},   {"couple", 10}, {"m", 10}, {"alias", 10}};
constexpr Field kRigid2[] = {{"cmo", 10},  {"con1", 10}, {"con2", 10}, {"spcnid", 10},
                             {"xspc", 10}, {"yspc", 10}, {"zspc", 10}};
constexpr Field kRigid3[] = {{"lco", 10}, {"a2", 10}, {"a3", 10}, {"v1", 10}, {"v2", 10}, {"v3", 10}, {"bndlco", 10}};

void read_rigid(Keyword& kw) {
  Material mat;
  const auto c = first_card(kw, kRigid1, mat, "*MAT_RIGID");
  if (!c) return;
  MatRigidParams p;
  p.rho = density(*c, 1);
  p.E = modulus(*c, 2, "Young's modulus E");
  p.nu = poisson(*c, 3);
  p.n = c->real(4);
  p.couple = c->real(5);
  p.m = c->real(6);
  if (p.n != 0.0) c->error(4, "coupling with MADYMO/CAL3D (N != 0) is not supported");
  if (!c->blank(7) && c->text(7) != "0" && c->text(7) != "0.")
    c->error(7, "ALIAS (VDA surface name) is not supported");
  if (const auto c2 = next_card(kw, kRigid2)) {
    p.cmo = c2->real(0);
    p.con1 = c2->real(1);
    p.con2 = c2->real(2);
    // CMO -1: CON1 (id, include offset applied) kept in local_cid until decks/resolve_rigid.cpp makes it an index.
    if (const int cid = check_cmo(kw, *c2, 0, p.cmo, p.con1, p.con2); cid > 0) p.local_cid = cid;
    if (p.cmo == 1.0 && (p.con1 != 0.0 || p.con2 != 0.0)) note_directional(kw.ctx, kw.ctx.ref(c2->line()));
    for (std::size_t k = 3; k < 7; ++k)
      if (c2->real(k) != 0.0) c2->error(k, "SPCNID/XSPC/YSPC/ZSPC (constraint at a point) are not supported");
  }
  if (const auto c3 = next_card(kw, kRigid3)) {
    bool any = false;
    for (std::size_t k = 0; k < 6; ++k) {
      p.lco[k] = c3->real(k);
      any = any || p.lco[k] != 0.0;
    }
    if (any) kw.ctx.warn(kw.ctx.ref(c3->line()), "LCO/A1-V3 ignored: /rbdout is written in global axes");
    if (c3->integer(6) != 0) c3->error(6, "BNDLCO != 0 (local system of prescribed motion and SPC) is not supported");
  }
  mat.params = p;
  add(kw, std::move(mat));
}

}  // namespace

void register_material_cards(Registry& r) {
  r.add({"MAT_ELASTIC", read_elastic, kTitleOption});
  r.add({"MAT_001", read_elastic, kTitleOption});
  r.add({"MAT_VISCOELASTIC", read_viscoelastic, kTitleOption});
  r.add({"MAT_006", read_viscoelastic, kTitleOption});
  r.add({"MAT_PIECEWISE_LINEAR_PLASTICITY", read_piecewise_linear_plasticity, kTitleOption});
  r.add({"MAT_024", read_piecewise_linear_plasticity, kTitleOption});
  r.add({"MAT_MOONEY-RIVLIN_RUBBER", read_mooney_rivlin, kTitleOption});
  r.add({"MAT_027", read_mooney_rivlin, kTitleOption});
  r.add({"MAT_NULL", read_null, kTitleOption});
  r.add({"MAT_009", read_null, kTitleOption});
  r.add({"MAT_FABRIC", read_fabric, kTitleOption});
  r.add({"MAT_034", read_fabric, kTitleOption});
  r.add({"MAT_SPRING_ELASTIC", read_spring_elastic, kTitleOption});
  r.add({"MAT_S01", read_spring_elastic, kTitleOption});
  r.add({"MAT_DAMPER_VISCOUS", read_damper_viscous, kTitleOption});
  r.add({"MAT_S02", read_damper_viscous, kTitleOption});
  r.add({"MAT_SPRING_NONLINEAR_ELASTIC", read_spring_nonlinear_elastic, kTitleOption});
  r.add({"MAT_S04", read_spring_nonlinear_elastic, kTitleOption});
  r.add({"MAT_SPRING_GENERAL_NONLINEAR", read_spring_general_nonlinear, kTitleOption});
  r.add({"MAT_S06", read_spring_general_nonlinear, kTitleOption});
  r.add({"MAT_CABLE_DISCRETE_BEAM", read_cable_discrete_beam, kTitleOption});
  r.add({"MAT_071", read_cable_discrete_beam, kTitleOption});
  r.add({"MAT_RIGID", read_rigid, kTitleOption});
  r.add({"MAT_020", read_rigid, kTitleOption});
  register_law_folder_cards(r);  // materials/<law>/card.cpp
}

}  // namespace hbm::deck
