#pragma once
// Control-volume airbags (*AIRBAG_SIMPLE_AIRBAG_MODEL, *AIRBAG_WANG_NEFSKE and
// its _POP / _JETTING variants; docs/theory/airbags.md): a closed fabric surface
// holding an ideal gas at uniform pressure, fed by an inflator mass-flow curve
// and emptied through vents and fabric leakage. Read in decks/cards_airbags.cpp,
// resolved in decks/resolve_airbags.cpp, run by solver/airbags.hpp.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/source_loc.hpp"

namespace hbm {

struct Airbag {
  enum class Kind : std::uint8_t { simple, wang_nefske };
  Kind kind = Kind::simple;
  int id = 0;  ///< the _ID card's ID, else the position among the airbags (1, 2, ...)
  std::string title;
  std::string keyword;  ///< "*AIRBAG_..." as written (for messages)

  // Card 1: the surface.
  int sid = 0;      ///< segment set (SIDTYP 0) or part set (SIDTYP 1) id, as read
  int sidtyp = 0;   ///< 0: *SET_SEGMENT, 1: *SET_PART (the shells of its parts)
  int set_index = -1;  ///< into Model::segment_sets or Model::part_sets (resolved)

  // The gas: ideal, constant heat capacities (per unit mass), gamma = cp / cv.
  double cv = 0.0, cp = 0.0;
  double t_inflator = 0.0;   ///< temperature of the inflator gas (T)
  int t_curve_id = 0;        ///< WN LCT: inflator gas temperature vs time (0: T constant)
  int t_curve = -1;          ///< its index (resolved)
  int mdot_curve_id = 0;     ///< LCID / LCMT: inflator mass flow rate vs time
  int mdot_curve = -1;

  // Vent orifice: mdot = coef * area * (isentropic orifice flux). SIMPLE: MU, A
  // (each a constant or, given negative, a curve vs absolute pressure); WN: C23, A23.
  double vent_coef = 0.0, vent_area = 0.0;
  int vent_coef_curve_id = 0, vent_coef_curve = -1;  ///< SIMPLE MU < 0: |MU| vs absolute pressure
  int vent_area_curve_id = 0, vent_area_curve = -1;  ///< SIMPLE A < 0: |A| vs absolute pressure
  // Fabric leakage (WN CP23, AP23): the same orifice law, always open.
  double leak_coef = 0.0, leak_area = 0.0;
  // Extra outflow: mass flow rate vs gauge pressure (SIMPLE LOU, WN LCEFR).
  int outflow_curve_id = 0, outflow_curve = -1;

  // Fabric porosity (WN OPT 1): the bag's segments on parts whose *MAT_FABRIC has
  // FLC and FAC leak through FLC(t) FAC(p) times their current area, with the vent's
  // orifice law. One entry per material (FLC, FAC are material constants).
  int opt = 0;  ///< WN OPT as read (0: CP23/AP23 leakage; 1: *MAT_FABRIC porosity)
  struct PorousFabric {
    int material = -1;         ///< index into Model::materials
    double flc = 0.0, fac = 0.0;
    int flc_curve = -1;        ///< FLC < 0: |FLC| vs time (index)
    int fac_curve = -1;        ///< FAC < 0: |FAC| vs absolute pressure (index)
  };
  std::vector<PorousFabric> porous;
  std::vector<int> segment_porous;  ///< per segment: index into porous, -1 not porous (empty: none)

  // CV = 0: temperature-dependent heats from SIMPLE card 3 / WN card 6 (per mole:
  // cp = A + B T, cv = cp - GASC; per unit mass divided by MW).
  bool variable_heats = false;
  double heat_a = 0.0, heat_b = 0.0, mw = 0.0, gasc = 0.0, text = 0.0;

  // Ambient gas (also the initial content of the bag).
  double pe = 0.0, ro = 0.0;
  double gc = 1.0;  ///< WN GC: gravitational conversion constant (1 in consistent units)

  // Vent opening (WN): the vents open, for good, once the gauge pressure reaches
  // PPOP (PPOP > 0) or the time reaches TDP (_POP option); with neither they are open.
  double ppop = 0.0;
  bool pop_time = false;  ///< _POP given: TDP applies
  double tdp = 0.0;

  // The resolved surface: node indices of quads and triangles (n4 == n3),
  // ordered so that the normals point out of the gas.
  std::vector<std::array<int, 4>> segments;
  bool flipped = false;  ///< the set's segments were given with inward normals and were reversed

  SourceLoc loc;      ///< card 1 (SID SIDTYP)
  SourceLoc gas_loc;  ///< card 2 (CV CP T ...)
  SourceLoc vent_loc;  ///< the card of the vents (SIMPLE card 2, WN card 3)
  SourceLoc ambient_loc;  ///< the card of PE, RO (SIMPLE card 2, WN card 4)
};

struct ModelAirbags {
  std::vector<Airbag> bags;
};

}  // namespace hbm
