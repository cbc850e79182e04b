#pragma once
// Resolution after every file is read: ids -> indices, set expansion,
// per-node records, cross-reference validation, include transforms.

#include <string>
#include <string_view>
#include <vector>

#include "decks/context.hpp"
#include "decks/id_map.hpp"

namespace hbm::deck {

/// Resolves everything pending in ctx into ctx.model; errors go to ctx.errors.
void resolve(Context& ctx);

/// Lookup tables and helpers shared by the resolution steps.
struct Resolver {
  explicit Resolver(Context& c) : ctx(c), m(c.model) {}
  Context& ctx;
  Model& m;
  IdMap nodes, elements, parts, sections, materials, hourglasses, curves_tables, node_sets, part_sets, segment_sets;
  IdMap shell_elements, beam_elements, discrete_elements;  ///< one id space per element kind, as in LS-DYNA
  IdMap coordinate_systems;  ///< *DEFINE_COORDINATE_NODES/_SYSTEM/_VECTOR share one id space (built by resolve_coordinates)

  /// Error at an entity location with an explicit keyword name.
  void error(SourceLoc loc, std::string_view keyword, std::string_view field, std::string message);
  /// Curve index for a referenced id (0 allowed when `optional`), -1 with an error when missing
  /// (or when it is a *DEFINE_CURVE_FUNCTION: see function_curve_refused).
  int curve(int id, const Ref& ref, std::string_view field, bool optional = false);
  /// True (with an error) when curve index k is a *DEFINE_CURVE_FUNCTION: the solver
  /// does not evaluate curve functions in place of load or material curves yet.
  bool function_curve_refused(int k, const Ref& ref, std::string_view field);
  /// Node index of a node id, -1 with an error when missing.
  int node(int id, const Ref& ref, std::string_view field);
  /// Part index of a part id, -1 with an error when missing.
  int part(int id, const Ref& ref, std::string_view field);
  /// Members of a node set (indices), nullptr with an error when missing.
  const std::vector<int>* node_set(int id, const Ref& ref, std::string_view field);
  /// Members of a part set (indices), nullptr with an error when missing.
  const std::vector<int>* part_set(int id, const Ref& ref, std::string_view field);
  /// Index into Model::rigid.coordinate_systems of a coordinate system id (0
  /// allowed when `optional`: -1), -1 with an error when missing. Valid once
  /// resolve_coordinates has run.
  int coordinate_system(int id, const Ref& ref, std::string_view field, bool optional = false);
  /// Nodes of the elements of the given parts (sorted indices).
  std::vector<int> nodes_of_parts(const std::vector<int>& part_indices) const;
};

/// A section of any kind by its position in the shared section id map
/// (solid, then shell, beam and discrete sections).
struct SectionRef {
  SectionKind kind = SectionKind::solid;
  int index = -1;  ///< into the vector of that kind
  SourceLoc loc;
  const char* keyword = "";
};
SectionRef section_ref(const Model& m, int k);

// Steps, in the order resolve() runs them.
void apply_include_transforms(Resolver& r);
void build_id_maps(Resolver& r);
void resolve_mesh_and_parts(Resolver& r);
/// Curve indices of the discrete-beam laws (MAT_119, MAT_121) from MaterialRaw::curves.
void resolve_discrete_beam_curves(Resolver& r, const MaterialRaw& raw, Material& mat);
/// *DEFINE_COORDINATE_*: ids, nodes, CIDL, t = 0 axes; *SECTION_BEAM CID (decks/resolve_coordinates.cpp).
void resolve_coordinates(Resolver& r);
void resolve_structural_elements(Resolver& r);  ///< shells, beams, discretes; element/section kind checks
void resolve_sets(Resolver& r);
/// Shell sets, *SET_SEGMENT_GENERAL, *CONTACT_ sides (decks/resolve_contact.cpp; after resolve_sets).
void resolve_contact(Resolver& r);
void resolve_nodal_masses(Resolver& r);         ///< *ELEMENT_MASS(_NODE_SET), *ELEMENT_INERTIA (after sets)
void resolve_boundary_conditions(Resolver& r);
void resolve_loads_and_initial(Resolver& r);
void resolve_output(Resolver& r);
/// *DATABASE_CROSS_SECTION_*: part sets, node and element sets (decks/resolve_cross_sections.cpp).
void resolve_cross_sections(Resolver& r);
void resolve_add_erosion(Resolver& r);
/// Rigid bodies, joints, constraints (issue 4; decks/resolve_rigid.cpp). Runs last:
/// it needs parts, sets, curves and coordinate systems resolved.
void resolve_rigid(Resolver& r);
/// Functions and sensors: ids, references, links of every compiled function, evaluation
/// orders (decks/resolve_functions.cpp). Runs after resolve_rigid (joints, contacts, elements).
void resolve_functions(Resolver& r);
/// *HBM_CONTROLLER_PID / _MUSCLES: parts, checks (decks/resolve_controllers.cpp; after the parts).
void resolve_controllers(Resolver& r);
/// *HBM_CONTROLLER_TORQUE: ids, rigid parts (decks/resolve_actuators.cpp; after the parts).
void resolve_actuators(Resolver& r);
/// *AIRBAG_SIMPLE_AIRBAG_MODEL, *AIRBAG_WANG_NEFSKE: curves, closed outward surface (decks/resolve_airbags.cpp; after the sets).
void resolve_airbags(Resolver& r);
/// Whether part index i is a seat-belt part (its SECID a *SECTION_SEATBELT); then its
/// MID must be a *MAT_SEATBELT (decks/resolve_belts.cpp; called by resolve_mesh_and_parts).
bool belt_part(Resolver& r, int i, const PartRaw& raw);
/// Seat belts, sliprings, retractors, sensors, pretensioners (decks/resolve_belts.cpp; after the parts).
void resolve_belts(Resolver& r);

}  // namespace hbm::deck
