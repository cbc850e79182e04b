#pragma once
// Seat belt systems (LS-DYNA semantics, docs/theory/seatbelts.md): *MAT_SEATBELT,
// *SECTION_SEATBELT, 1D *ELEMENT_SEATBELT, *ELEMENT_SEATBELT_SLIPRING,
// _RETRACTOR, _SENSOR and _PRETENSIONER. Read in decks/cards_belts.cpp,
// resolved in decks/resolve_belts.cpp, run by elements/seatbelt.hpp and
// solver/belts.hpp.

#include <array>
#include <string>
#include <vector>

#include "solver/source_loc.hpp"

namespace hbm {

/// *MAT_SEATBELT (*MAT_B01), 1D belts, and *MAT_SEATBELT_2D (shell belts:
/// docs/theory/seatbelts.md, "2D belts").
struct BeltMaterial {
  int id = 0;
  std::string title;
  double mpul = 0.0;             ///< mass per unit length
  int llcid = 0, ulcid = 0;      ///< loading / unloading curves: force vs engineering strain (as read)
  int load_curve = -1, unload_curve = -1;  ///< into Model::curves (resolved; unload -1: unload along LLCID)
  double lmin = 0.0;             ///< minimum unstretched length of elements at sliprings and retractors
  double cse = 0.0, damp = 0.0;  ///< shell-belt (2D) options: CSE eliminates transverse compression; DAMP read
  // *MAT_SEATBELT_2D cards 3 and 4.
  bool two_d = false;
  int p1doff = 0;                ///< part id offset of the internal 1D elements (read; hbm keeps them in the 2D part)
  double eb = -0.1;              ///< transverse modulus; < 0: |EB| times the longitudinal modulus of LLCID
  double prba = 0.3, prab = 0.3; ///< read; the internal fabric has no longitudinal stiffness to couple to
  double gab = 0.0;              ///< in-plane shear modulus (0: EB / (2 (1 + PRBA)))
  int fabric_material = -1;      ///< 2D: the internal *MAT_FABRIC-like membrane material, into Model::materials (resolved)
  SourceLoc loc;
};

/// *SECTION_SEATBELT.
struct BeltSection {
  int id = 0;
  std::string title;
  double area = 0.0, thick = 0.0;  ///< read; the 1D belt force comes from the curves (area only for contact)
  SourceLoc loc;
};

/// *ELEMENT_SEATBELT (1D: N3 = N4 = 0), and the internal 1D elements along the
/// longitudinal edges of 2D belts (generated at resolution, `internal` set).
struct BeltElements {
  std::vector<int> id, part_index;  ///< part index into Model::parts (resolved; the part id before)
  std::vector<std::array<int, 2>> nodes;  ///< node indices (resolved; ids before)
  std::vector<int> sbrid;           ///< retractor id as read (0: none)
  std::vector<double> slen;         ///< initial slack: the unstretched length is |x2 - x1| + SLEN
  std::vector<SourceLoc> loc;
  /// Internal edge elements of a 2D belt: the fraction of the belt's force
  /// curve the edge carries (its width share), and no mass of their own (the
  /// membrane carries the belt's mass). Empty: every element is a 1D belt (1, with mass).
  std::vector<double> share;
  std::vector<char> internal;
  std::size_t size() const { return id.size(); }
  double share_of(std::size_t e) const { return share.empty() ? 1.0 : share[e]; }
  bool is_internal(std::size_t e) const { return !internal.empty() && internal[e] != 0; }
};

/// *ELEMENT_SEATBELT_SENSOR.
struct BeltSensor {
  enum class Type { acceleration = 1, pull_rate = 2, time = 3, distance = 4, pullout = 5 };
  int id = 0;
  Type type = Type::time;
  int sbsfl = 0;
  // Type 1: |a . DOF| >= ACC held for ATIME.
  int node_id = 0, node = -1, dof = 1;
  double acc = 0.0, atime = 0.0;
  // Types 2 and 5: retractor.
  int retractor_id = 0, retractor = -1;  ///< into ModelBelts::retractors (resolved)
  double pulrat = 0.0, pultim = 0.0;     ///< type 2: pull-out rate above PULRAT for PULTIM
  double pulmx = 1e16, pulmn = -1e16;    ///< type 5: pull-out above PULMX or below PULMN
  // Type 3.
  double time = 0.0;
  // Type 4: distance between two nodes above DMX or below DMN.
  int node1_id = 0, node2_id = 0, node1 = -1, node2 = -1;
  double dmx = 0.0, dmn = 0.0;
  SourceLoc loc;
};

/// *ELEMENT_SEATBELT_RETRACTOR.
struct BeltRetractor {
  int id = 0;
  int node_id = 0, node = -1;        ///< SBRNID, the retractor node
  int element_id = 0, element = -1;  ///< SBID, into ModelBelts::elements (resolved)
  std::array<int, 4> sensor_ids{};   ///< SID1-SID4 as read
  std::vector<int> sensors;          ///< into ModelBelts::sensors (resolved)
  double tdel = 0.0, pull = 0.0;     ///< delay after a sensor fires; pull-out between then and locking
  int llcid = 0, ulcid = 0;          ///< force vs pull-out curves as read (LS-DYNA: pull-out vs force)
  int load_curve = -1, unload_curve = -1;
  double lfed = 0.0;                 ///< fed length: each stored element comes off the spool with this length
  std::vector<int> stored;           ///< LFED > 0: the zero-length belt elements chained from the retractor node
                                     ///< (stored on the spool), in feed order, into ModelBelts::elements (resolved)
  /// LCFL: the adaptive multi-level load limiter, a curve of points (*SENSOR_SWITCH id, force
  /// limit); FLOPT: 0 the points' switches in sequence, 1 the most recently fired switch, 2 the
  /// least force of the fired switches (docs/theory/seatbelts.md, "Load limiter").
  int lcfl = 0, flopt = 0;           ///< as read (0: no limiter)
  std::vector<int> limit_switches;   ///< per LCFL point: into ModelFunctions::switches (resolved)
  std::vector<double> limit_forces;  ///< per LCFL point: the force limit (resolved)
  SourceLoc loc;
};

/// *ELEMENT_SEATBELT_SLIPRING.
struct BeltSlipring {
  int id = 0;
  int element1_id = 0, element2_id = 0, element1 = -1, element2 = -1;  ///< SBID1, SBID2
  int node_id = 0, node = -1;  ///< SBRNID, the ring node (shared by the two elements)
  double fc = 0.0, fcs = 0.0;  ///< dynamic and static Coulomb coefficients (0 when given by a curve)
  int fc_curve_id = 0, fcs_curve_id = 0;  ///< FC, FCS < 0: |FC|, |FCS|, curves of the coefficient vs time (as read)
  int fc_curve = -1, fcs_curve = -1;      ///< into Model::curves (resolved; -1: the constant)
  int lcnffd = 0, lcnffs = 0;             ///< card 2: coefficient increments vs normal force (as read; 0: none)
  int nffd_curve = -1, nffs_curve = -1;   ///< into Model::curves (resolved; -1: none)
  double ltime = 1e20;         ///< lock-up time
  double dc = 0.0;             ///< decay constant between static and dynamic friction (card 2)
  int direct = 0;              ///< 0 both ways, 12 only 1 -> 2, 21 only 2 -> 1 (card 2)
  SourceLoc loc;
};

/// *ELEMENT_SEATBELT_PRETENSIONER.
struct BeltPretensioner {
  /// SBPRTY: 1 pull-in vs time, 2 pre-loaded spring becomes active, 3 lock spring
  /// removed, 4 force vs time, 5 pull-in vs time with force limiter LMTFRC,
  /// 8 energy vs time with force limiter, 9 energy vs time buckle or anchor
  /// (a spring shortens its free length) (docs/theory/seatbelts.md).
  enum class Type {
    pull_in = 1,
    spring_on = 2,
    spring_off = 3,
    force = 4,
    pull_in_limited = 5,
    energy = 8,
    energy_spring = 9
  };
  int id = 0;
  Type type = Type::pull_in;
  std::array<int, 4> sensor_ids{};
  std::vector<int> sensors;           ///< into ModelBelts::sensors (resolved; empty: fires at TIME)
  int retractor_id = 0, retractor = -1;  ///< SBRID: the retractor (types 1, 4, 5, 8) ...
  int discrete = -1;                  ///< ... or the *ELEMENT_DISCRETE spring (types 2, 3, 9), into Model::discretes
  double time = 0.0;                  ///< delay after a sensor fires (no sensor: the firing time)
  int ptlcid = 0, curve = -1;         ///< pull-in (1, 5), force (4) or energy (8, 9) vs time; unused by 2, 3
  double lmtfrc = 0.0;                ///< types 4, 5, 8: force limit (0: none)
  double lmtpin = 0.0;                ///< types 1, 4, 5, 8: pull-in limit; 9: shortening limit (0: none)
  bool acts_on_spring() const { return switches_spring() || type == Type::energy_spring; }
  /// Types 2 and 3: the spring is switched on or off at firing, and that is all.
  bool switches_spring() const { return type == Type::spring_on || type == Type::spring_off; }
  SourceLoc loc;
};

struct ModelBelts {
  std::vector<BeltMaterial> materials;
  std::vector<BeltSection> sections;
  BeltElements elements;
  std::vector<BeltSensor> sensors;
  std::vector<BeltRetractor> retractors;
  std::vector<BeltSlipring> sliprings;
  std::vector<BeltPretensioner> pretensioners;
  /// 2D belt elements (*ELEMENT_SEATBELT with N3, N4): stored as shells, into Model::shells.
  std::vector<int> shell_elements;
  /// Per seat-belt part (a *PART whose SECID is a *SECTION_SEATBELT): the part
  /// index and its material index into `materials` (resolved).
  std::vector<std::pair<int, int>> parts;
  bool empty() const { return elements.size() == 0; }
  /// The belt material of part index p, -1 when p is not a belt part.
  int material_of_part(int p) const {
    for (const auto& [part, mat] : parts)
      if (part == p) return mat;
    return -1;
  }
};

}  // namespace hbm
