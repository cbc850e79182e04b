#include "materials/registry.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace hbm {

namespace {

constexpr const char* kDens = "mass/length^3";

constexpr LawField kElasticFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0"},
    {1, "E", "stress", "Young's modulus, > 0 (E < 0, EFUNC, is rejected)"},
    {1, "PR", "-", "Poisson's ratio, -1 < PR < 0.5"},
    {1, "DA", "-", "axial damping factor (beams only; read, unused for solids)"},
    {1, "DB", "-", "bending damping factor (beams only; read, unused for solids)"},
};

constexpr LawField kViscoelasticFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0"},
    {1, "BULK", "stress", "elastic bulk modulus K, > 0"},
    {1, "G0", "stress", "short-time shear modulus, > 0"},
    {1, "GI", "stress", "long-time (infinite) shear modulus, 0 <= GI <= G0"},
    {1, "BETA", "1/time", "decay constant of G(t) = GI + (G0 - GI) exp(-BETA t), >= 0"},
};

constexpr LawField kPlasticityFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0"},
    {1, "E", "stress", "Young's modulus, > 0"},
    {1, "PR", "-", "Poisson's ratio, -1 < PR < 0.5"},
    {1, "SIGY", "stress", "initial yield stress, > 0 (used when neither LCSS nor EPS/ES is given)"},
    {1, "ETAN", "stress", "tangent modulus of the bilinear curve, 0 <= ETAN < E (with SIGY only)"},
    {1, "FAIL", "-", "effective plastic strain at failure (element erodes); 0: none; < 0 (user subroutine) is rejected"},
    {1, "TDEL", "time", "minimum time step for element deletion, >= 0 (applied by the element)"},
    {2, "C", "1/time", "Cowper-Symonds rate parameter (with P; 0: no rate effect)"},
    {2, "P", "-", "Cowper-Symonds exponent: yield scale 1 + (rate/C)^(1/P)"},
    {2, "LCSS", "curve/table id",
     "curve: yield stress vs effective plastic strain; table: such a curve per strain rate (ln(rate) if the first "
     "value is negative); overrides SIGY, ETAN, EPS/ES (a table also C, P, LCSR)"},
    {2, "LCSR", "curve id", "yield stress scale factor vs strain rate (overrides C, P)"},
    {2, "VP", "-",
     "0 or -1: scale the yield stress with the effective deviatoric strain rate; 1: viscoplastic (rate = plastic "
     "strain rate); other values rejected"},
    {3, "EPS1..EPS8", "-", "effective plastic strains of the yield curve (EPS1 = 0, increasing)"},
    {4, "ES1..ES8", "stress", "yield stresses at EPS1..EPS8"},
};

constexpr LawField kMooneyRivlinFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0"},
    {1, "PR", "-", "Poisson's ratio, 0 < PR < 0.5 (0.49 to 0.4999 recommended); sets D"},
    {1, "A", "stress", "constant of (I1 - 3); A + B > 0"},
    {1, "B", "stress", "constant of (I2 - 3)"},
    {1, "REF", "-", "0 only (a reference geometry is rejected)"},
    {2, "SGL", "length", "specimen gauge length (curve fit)"},
    {2, "SW", "length", "specimen width (curve fit)"},
    {2, "ST", "length", "specimen thickness (curve fit)"},
    {2, "LCID", "curve id", "force vs gauge-length change; fitted by least squares when A = B = 0"},
};

constexpr LawField kNullFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0 (the part's mass)"},
    {1, "PC", "stress", "pressure cut-off (read; no equation of state, so no pressure)"},
    {1, "MU", "stress*time", "viscosity coefficient (read; unused)"},
    {1, "TEROD", "-", "relative volume for erosion in tension (read; unused)"},
    {1, "CEROD", "-", "relative volume for erosion in compression (read; unused)"},
    {1, "YM", "stress", "Young's modulus for the null shell's contact stiffness"},
    {1, "PR", "-", "Poisson's ratio for the null shell's contact stiffness"},
};

constexpr LawField kFabricFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density, > 0"},
    {1, "EA", "stress", "Young's modulus in the a direction, > 0"},
    {1, "EB", "stress", "Young's modulus in the b direction, > 0"},
    {1, "PRBA", "-", "Poisson's ratio ba"},
    {2, "GAB", "stress", "shear modulus ab, > 0"},
    {2, "CSE", "-", "compressive stress elimination: 0 off, 1 on"},
    {3, "AOPT", "-", "material axes option"},
    {3, "FORM", "-", "formulation (0, 1, 12, 14 read; linear orthotropic kernel)"},
};

constexpr LawField kSpringElasticFields[] = {
    {1, "MID", "-", "material id"},
    {1, "K", "force/length", "stiffness (moment/rad for torsional springs), > 0"},
};

constexpr LawField kDamperViscousFields[] = {
    {1, "MID", "-", "material id"},
    {1, "DC", "force*time/length", "damping constant, > 0"},
};

constexpr LawField kSpringNonlinearElasticFields[] = {
    {1, "MID", "-", "material id"},
    {1, "LCD", "curve id", "force vs deflection (moment vs rotation)"},
    {1, "LCR", "curve id", "optional scale factor vs deflection rate"},
};

constexpr LawField kSpringGeneralNonlinearFields[] = {
    {1, "MID", "-", "material id"},
    {1, "LCDL", "curve id", "loading force vs deflection"},
    {1, "LCDU", "curve id", "unloading force vs deflection"},
    {1, "BETA", "-", "hardening: 0 kinematic, 1 isotropic, between: mixed"},
    {1, "TYI", "length", "initial yield deflection in tension"},
    {1, "CYI", "length", "initial yield deflection in compression (<= 0)"},
};

constexpr LawField kCableFields[] = {
    {1, "MID", "-", "material id"},
    {1, "RO", kDens, "density (mass = RO * VOL of *SECTION_BEAM ELFORM 6)"},
    {1, "E", "stress", "> 0: modulus, K = E A / L0; <= 0: LCID gives force vs engineering strain"},
    {1, "LCID", "curve id", "force vs engineering strain (when E <= 0)"},
    {1, "F0", "force", "initial tensile force"},
    {1, "TMAXF0", "time", "time for which F0 is held"},
    {1, "TRAMP", "time", "ramp time of F0"},
    {1, "IREAD", "-", "1: optional card 2 follows"},
};

constexpr std::array<LawInfo, 11> kLaws = {{
    {"*MAT_ELASTIC", 1, Elastic::name,
     "Isotropic hypoelastic law: sigma += lambda tr(D dt) I + 2 mu D dt on the rotated stress.", kElasticFields},
    {"*MAT_VISCOELASTIC", 6, Viscoelastic::name,
     "Elastic bulk, deviatoric hereditary integral with G(t) = GI + (G0 - GI) exp(-BETA t).", kViscoelasticFields},
    {"*MAT_PIECEWISE_LINEAR_PLASTICITY", 24, PiecewiseLinearPlasticity::name,
     "J2 plasticity, isotropic piecewise-linear hardening, strain-rate scaling, plastic-strain failure.",
     kPlasticityFields},
    {"*MAT_MOONEY-RIVLIN_RUBBER", 27, MooneyRivlin::name,
     "Compressible two-parameter Mooney-Rivlin rubber (LS-DYNA's form), optional fit of A, B to a uniaxial test.",
     kMooneyRivlinFields},
    {"*MAT_NULL", 9, "null", "No stiffness: a contact skin or a mass carrier (shells; solids in a later issue).",
     kNullFields, "*MAT_009", "shells"},
    {"*MAT_FABRIC", 34, "fabric", "Orthotropic elastic fabric with compressive stress elimination (membranes).",
     kFabricFields, "*MAT_034", "membranes"},
    {"*MAT_SPRING_ELASTIC", 0, "spring_elastic", "Linear spring F = K dl.", kSpringElasticFields, "*MAT_S01",
     "discrete elements"},
    {"*MAT_DAMPER_VISCOUS", 0, "damper_viscous", "Linear damper F = DC dl/dt.", kDamperViscousFields, "*MAT_S02",
     "discrete elements"},
    {"*MAT_SPRING_NONLINEAR_ELASTIC", 0, "spring_nonlinear_elastic", "Nonlinear elastic spring F = LCD(dl).",
     kSpringNonlinearElasticFields, "*MAT_S04", "discrete elements"},
    {"*MAT_SPRING_GENERAL_NONLINEAR", 0, "spring_general_nonlinear",
     "Nonlinear spring with separate loading and unloading curves.", kSpringGeneralNonlinearFields, "*MAT_S06",
     "discrete elements"},
    {"*MAT_CABLE_DISCRETE_BEAM", 71, "cable", "Tension-only cable with pre-tension (discrete beams ELFORM 6).",
     kCableFields, "*MAT_071", "discrete beams"},
}};

/// Laws 0..kSolidLaws-1 have a SolidLaw kernel (same position as in MaterialParams).
constexpr std::size_t kSolidLaws = std::variant_size_v<SolidLaw>;
static_assert(std::variant_size_v<MaterialParams> == kLaws.size());

std::string context(const Model& model, const Material& mat, const LawInfo& info) {
  std::string s = (mat.keyword.empty() ? std::string(info.keyword) : mat.keyword) + " id " + std::to_string(mat.id);
  if (mat.loc.file >= 0) s += " (" + model.where(mat.loc) + ")";
  return s;
}

}  // namespace

std::span<const LawInfo> solid_law_table() { return kLaws; }

const LawInfo* find_solid_law(std::string_view keyword) {
  constexpr std::string_view title = "_TITLE";
  if (keyword.ends_with(title)) keyword.remove_suffix(title.size());
  for (const LawInfo& row : kLaws) {
    char num[16];
    if (row.alias[0] != '\0') std::snprintf(num, sizeof num, "%s", row.alias);
    else std::snprintf(num, sizeof num, "*MAT_%03d", row.number);
    if (keyword == row.keyword || keyword == num) return &row;
  }
  return nullptr;
}

std::string solid_law_parameter_table_markdown() {
  std::string out;
  for (const LawInfo& row : kLaws) {
    char head[160];
    if (row.alias[0] == 'S' || std::string_view(row.alias).starts_with("*MAT_S"))
      std::snprintf(head, sizeof head, "### %s (%s), `%s`\n\n", row.keyword, row.alias + 5, row.name);
    else
      std::snprintf(head, sizeof head, "### %s (%03d), `%s`\n\n", row.keyword, row.number, row.name);
    out += head;
    out += row.description;
    out += "\n\n| Card | Field | Units | Meaning |\n| --- | --- | --- | --- |\n";
    for (const LawField& f : row.fields)
      out += "| " + std::to_string(f.card) + " | " + f.name + " | " + f.units + " | " + f.meaning + " |\n";
    out += "\n";
  }
  return out;
}

SolidLaw make_solid_law(const Model& model, const Material& mat, std::string& note) {
  note.clear();
  const LawInfo& info = kLaws[mat.params.index()];
  try {
    return std::visit(
        [&](const auto& p) -> SolidLaw {
          using P = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<P, MatElasticParams>) return Elastic(p);
          else if constexpr (std::is_same_v<P, MatViscoelasticParams>) return Viscoelastic(p);
          else if constexpr (std::is_same_v<P, MatPiecewiseLinearPlasticityParams>)
            return PiecewiseLinearPlasticity(p, model);
          else if constexpr (!std::is_same_v<P, MatMooneyRivlinParams>) {
            throw std::invalid_argument(std::string("this material applies to ") + info.applies +
                                        " only, not to solid elements");
          } else {
            std::string n;
            MooneyRivlin law(p, model, &n);
            if (!n.empty()) note = context(model, mat, info) + ": " + n;
            return law;
          }
        },
        mat.params);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(context(model, mat, info) + ": " + e.what());
  }
}

SolidLaw make_solid_law(const Model& model, const Material& mat) {
  std::string note;
  return make_solid_law(model, mat, note);
}

}  // namespace hbm
