#pragma once
// The solid-law registry: one row per law maps the *MAT_ keyword to its deck
// fields (units, meaning) and to its kernel type in SolidLaw. The same rows
// generate the parameter tables in docs/theory/materials.md.
//
// Adding a law: its header in materials/, one alternative in SolidLaw (same
// position as its parameter struct in hbm::MaterialParams), one row in
// registry.cpp, one tests/test_material_<law>.cpp.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "materials/elastic.hpp"
#include "materials/mooney_rivlin.hpp"
#include "materials/piecewise_linear_plasticity.hpp"
#include "materials/viscoelastic.hpp"
#include "solver/model.hpp"

namespace hbm {

/// Every solid law; element blocks dispatch on it once per block (std::visit).
/// Alternative i is built from alternative i of MaterialParams.
using SolidLaw = std::variant<Elastic, Viscoelastic, PiecewiseLinearPlasticity, MooneyRivlin>;

/// One deck field of a law, as on the keyword card.
struct LawField {
  int card = 1;              ///< card (line) number, 1-based, after the optional title line
  const char* name = "";     ///< field name as LS-DYNA prints it (e.g. "PR")
  const char* units = "";    ///< dimensions in the deck's units ("stress", "1/time", "-")
  const char* meaning = "";  ///< what it is, its valid range and how hbm uses it
};

/// One registry row.
struct LawInfo {
  const char* keyword = "";      ///< e.g. "*MAT_ELASTIC"
  int number = 0;                ///< LS-DYNA material number (1 for *MAT_001)
  const char* name = "";         ///< the law's `name` (e.g. "elastic")
  const char* description = "";  ///< one sentence
  std::span<const LawField> fields;
  const char* alias = "";    ///< other keyword form ("*MAT_S01"); empty: "*MAT_%03d" of number
  const char* applies = "solids, shells";  ///< element kinds the law acts on
};

/// The rows, in MaterialParams order (the first variant_size<SolidLaw> have a solid kernel).
std::span<const LawInfo> solid_law_table();

/// The row for a keyword ("*MAT_ELASTIC", "*MAT_001", with or without _TITLE), or nullptr.
const LawInfo* find_solid_law(std::string_view keyword);

/// The parameter tables of all laws in Markdown (one section per law).
std::string solid_law_parameter_table_markdown();

/// Builds the kernel of a solid material. Throws std::invalid_argument naming
/// the keyword, material id, source location and field when a parameter is
/// invalid or unsupported.
SolidLaw make_solid_law(const Model& model, const Material& mat);

/// As above; `note` receives a message for the user when the law derived
/// parameters (e.g. the Mooney-Rivlin curve fit), and is cleared otherwise.
SolidLaw make_solid_law(const Model& model, const Material& mat, std::string& note);

}  // namespace hbm
