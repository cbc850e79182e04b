#pragma once
// Records the card handlers collect for resolution after every file is read
// (LS-DYNA allows forward references). Ids here are deck ids with include
// offsets applied; resolve turns them into Model indices.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <unordered_map>
#include <vector>

#include "solver/model.hpp"

namespace hbm::deck {

/// Where a record came from: source line and keyword (index into Model::keyword_counts).
struct Ref {
  SourceLoc loc;
  int kw = -1;
};

/// *PART references, parallel to Model::parts.
struct PartRaw {
  int secid = 0, mid = 0, hgid = 0;
  Ref ref;
};

/// Curve references of a material, parallel to Model::materials.
struct MaterialRaw {
  int lcss = 0, lcsr = 0, lcid = 0;
  int lcd = 0, lcr = 0, lcdl = 0, lcdu = 0;  ///< *MAT_SPRING_NONLINEAR_ELASTIC / _GENERAL_NONLINEAR
  std::vector<std::pair<std::string_view, int>> curves;  ///< discrete-beam laws: (field, curve id) in card order
  int lca = 0, lcb = 0, lcab = 0;            ///< *MAT_FABRIC FORM 4/14/-14
  Ref ref;
};

/// One *AIRBAG_REFERENCE_GEOMETRY row before the node id is resolved.
struct ReferenceNodeRaw {
  int id = 0;
  double x = 0, y = 0, z = 0;
  Ref ref;
};

/// *ELEMENT_MASS(_NODE_SET) before resolution (node or node set id).
struct NodalMassRaw {
  int id = 0;
  bool set = false;
  int target = 0;
  double mass = 0.0;
  Ref ref;
};


/// A node or part set before expansion: explicit members are in the Model
/// set (as ids, with their lines here); _GENERATE ranges are kept apart.
struct SetRaw {
  Ref ref;
  std::vector<int> member_lines;
  struct Range {
    int first = 0, last = 0, line = 0;
  };
  std::vector<Range> ranges;
};

/// One data row of a *SET_..._GENERAL keyword that hbm expands.
struct SetGeneralRow {
  enum class Option : std::uint8_t { all, part, element } option = Option::all;
  std::vector<int> ids;  ///< E1..E7 (part or element ids)
  int line = 0;
};

/// Segment set rows (node ids in Model::segment_sets), with their lines;
/// *SET_SEGMENT_GENERAL rows are expanded after the mesh is resolved.
struct SegmentSetRaw {
  Ref ref;
  std::vector<int> lines;
  std::vector<SetGeneralRow> general;
};

/// *SET_SHELL_LIST / _GENERATE / _GENERAL / _ADD before expansion, parallel to
/// Model::shell_sets: listed element ids are in ShellSet::elements (lines here).
struct ShellSetRaw {
  Ref ref;
  std::vector<int> member_lines;
  std::vector<SetRaw::Range> ranges;
  std::vector<SetGeneralRow> general;
  std::vector<int> add, add_lines;  ///< *SET_SHELL_ADD: member set ids
};

/// *CONTACT_... references, parallel to Model::contacts.
struct ContactRaw {
  Ref ref;          ///< card 1 (SSID, MSID)
  int id_line = 0;  ///< the _ID/_TITLE card (CID)
};

/// Whom a per-node record addresses.
enum class Target : std::uint8_t { node_index, node_id, node_set, all_nodes, part_id, part_set };

struct SpcRaw {
  Target target = Target::node_id;
  int id = 0;
  std::uint8_t dofs = 0;
  Ref ref;
};

struct MotionRaw {
  Target target = Target::node_id;
  int id = 0, dof = 0, vad = 0, lcid = 0;
  double sf = 1.0, birth = 0.0, death = 1e28;
  Ref ref;
};

struct BodyLoadRaw {
  int axis = 0, lcid = 0;
  double sf = 1.0;
  Ref ref;
};

struct NodalLoadRaw {
  Target target = Target::node_id;
  int id = 0, dof = 0, lcid = 0;
  double sf = 1.0;
  Ref ref;
};

struct PressureRaw {
  bool set = false;
  int ssid = 0;
  std::array<int, 4> nodes{};
  int lcid = 0;
  double sf = 1.0, at = 0.0;
  Ref ref;
};

/// Initial velocities; precedence at resolve: node > generation > set/all.
struct VelocityRaw {
  enum class Kind : std::uint8_t { set_or_all, node, generation } kind = Kind::set_or_all;
  Target target = Target::all_nodes;
  int id = 0, exempt_set = 0;
  std::array<double, 3> v{}, v_exempt{};
  double omega = 0.0;
  std::array<double, 3> center{}, axis{};
  Ref ref;
};

struct DampingRaw {
  Target target = Target::all_nodes;  // all_nodes (global), part_id or part_set
  int id = 0, lcid = 0;
  double value = 0.0;
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  Ref ref;
};

struct HistoryRaw {
  bool set = false;
  int id = 0;
  std::string heading;
  Ref ref;
};

/// One id of *DATABASE_HISTORY_BEAM(_SET) / _DISCRETE(_SET).
/// *DATABASE_HISTORY_BEAM / _DISCRETE / _SOLID / _SHELL (_SET, _ID): one id.
struct ElementHistoryRaw {
  enum class Kind : std::uint8_t { beam, discrete, solid, shell };
  Kind kind = Kind::beam;
  bool set = false;
  int id = 0;
  Ref ref;
  int field = 0;  ///< 0-based position on its card (ID1..ID8)
};

/// Set and part-set ids of a *DATABASE_CROSS_SECTION_*, parallel to Model::output.cross_sections.
struct CrossSectionRaw {
  int psid = 0, nsid = 0, hsid = 0, bsid = 0, ssid = 0, tsid = 0, dsid = 0;
  Ref ref;      ///< the card with the set ids
};

/// One *DEFINE_TRANSFORMATION operation.
struct TransformOp {
  enum class Kind : std::uint8_t { scale, translate, rotate } kind = Kind::translate;
  std::array<double, 7> a{};
  int line = 0;
};

struct Transformation {
  std::vector<TransformOp> ops;
  Ref ref;
  bool rotates() const {
    for (const auto& op : ops)
      if (op.kind == TransformOp::Kind::rotate) return true;
    return false;
  }
};

/// Coordinates of the nodes an *INCLUDE_TRANSFORM read (and its children's):
/// scaled by fctlen, then transformed by tranid. Applied innermost first.
struct TransformJob {
  int node_begin = 0, node_end = 0;
  double fctlen = 1.0;
  int tranid = 0;
  Ref ref;
  int parent = -1;                ///< enclosing transformed include
  std::vector<Ref> directional;   ///< direction-dependent data read inside (refused when tranid rotates)
};

/// *DEFINE_COORDINATE_NODES / _SYSTEM / _VECTOR before resolution, parallel
/// to Model::rigid.coordinate_systems (decks/cards_coordinates.cpp).
struct CoordinateRaw {
  std::array<int, 3> nodes{};          ///< _NODES: N1 N2 N3 (ids)
  int nid = 0;                         ///< _VECTOR: NID (id, 0: none)
  int cidl = 0;                        ///< _SYSTEM: CIDL (id, 0: global)
  std::array<double, 9> points{};      ///< _SYSTEM: O, L, P; _VECTOR: X vector, XY-plane vector
  Ref ref;
};

/// Everything waiting for resolution.
struct Pending {
  std::vector<CoordinateRaw> coordinates;
  std::vector<PartRaw> parts;
  std::vector<MaterialRaw> materials;
  std::vector<NodalMassRaw> nodal_masses;
  std::vector<ReferenceNodeRaw> reference_nodes;  ///< *AIRBAG_REFERENCE_GEOMETRY
  std::vector<SetRaw> node_sets, part_sets;
  std::vector<SegmentSetRaw> segment_sets;
  std::vector<ShellSetRaw> shell_sets;
  std::vector<ContactRaw> contacts;
  std::vector<SpcRaw> spcs;
  std::vector<MotionRaw> motions;
  std::vector<BodyLoadRaw> body_loads;
  std::vector<NodalLoadRaw> nodal_loads;
  std::vector<PressureRaw> pressures;
  std::vector<VelocityRaw> velocities;
  std::vector<DampingRaw> damping;
  std::vector<HistoryRaw> history;
  std::vector<ElementHistoryRaw> element_history;
  std::vector<CrossSectionRaw> cross_sections;
  std::vector<SetRaw> beam_sets, discrete_sets, solid_sets;
  std::vector<Ref> curve_refs, table_refs;
  /// *DEFINE_TABLE_2D curve ids (one per value) by table index, resolved after all curves are read.
  struct Table2dCurves {
    int table = -1;
    std::vector<int> curve_ids;
    std::vector<Ref> refs;
  };
  std::vector<Table2dCurves> table2d;
  std::unordered_map<int, Transformation> transformations;
  std::vector<TransformJob> transform_jobs;

  int body_parts_psid = 0;  ///< *LOAD_BODY_PARTS
  Ref body_parts_ref;
  int d3plot_lcdt = 0, d3plot_npltc = 0;
  Ref d3plot_ref;
  int lctm = 0;
  Ref control_timestep_ref;

  /// Ids of *MAT_/*SECTION_ keywords we do not read, for clearer reference errors.
  std::unordered_map<int, std::string> unsupported_materials, unsupported_sections;

  /// A *DEFINE_TABLE still waiting for the curves that must follow it.
  struct OpenTable {
    int table = -1;
    std::size_t expected = 0;
    Ref ref;
  } open_table;
};

}  // namespace hbm::deck
