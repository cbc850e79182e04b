#pragma once
// The Model: a plain, validated description of what a deck asks for.
//
// decks/ builds it (parsing, id resolution, validation); solver/ consumes it.
// Nothing here parses text. Units are the deck's own (LS-DYNA does not impose
// a unit system); our examples use mm, ms, kg, kN, GPa.
//
// Conventions:
//  * Entities keep their deck id (`id`) and are stored in vectors; references
//    between entities are resolved to vector indices by the reader (fields
//    ending in `_index`). A negative index means "none".
//  * Nodes are referred to by their dense index into Model::nodes.
//  * Every entity carries the SourceLoc of the card that defined it so that
//    late errors (model check, inverted element at start) still point at text.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "solver/model_airbags.hpp"
#include "solver/model_belts.hpp"
#include "solver/model_contact.hpp"
#include "solver/model_controllers.hpp"
#include "solver/model_functions.hpp"
#include "solver/model_rigid.hpp"
#include "materials/law_params.hpp"
#include "solver/model_structural.hpp"
#include "solver/source_loc.hpp"

namespace hbm {


/// A load curve (*DEFINE_CURVE) with its offsets and scale factors already
/// applied to the stored abscissa/ordinate, offsets first as LS-DYNA does:
/// x = SFA (a + OFFA), y = SFO (o + OFFO).
struct Curve {
  int id = 0;
  std::string title;
  int sidr = 0;               ///< 0: transient, 1: stress initialisation, 2: both
  std::vector<double> x, y;   ///< non-decreasing x (a repeated abscissa is a jump)
  SourceLoc loc;
  /// *DEFINE_CURVE_FUNCTION: index into Model::functions.curve_functions (x, y
  /// empty: the value comes from the function each cycle); -1 for a tabulated curve.
  int function = -1;
  /// Piecewise-linear value; constant extrapolation beyond both ends (LS-DYNA
  /// extrapolates linearly for some uses; users are told in docs/keywords.md).
  double operator()(double t) const;
  /// Slope dy/dx of the segment containing t (0 outside the range).
  double slope(double t) const;
};

/// *DEFINE_TABLE: for each value (e.g. strain rate) a curve index.
struct Table {
  int id = 0;
  std::vector<double> values;       ///< after SFA/OFFA, strictly increasing
  std::vector<int> curve_index;     ///< index into Model::curves, same length
  SourceLoc loc;
};

/// Sets. Members are resolved to dense indices (nodes, parts) or to node
/// index tuples (segments).
struct NodeSet {
  int id = 0;
  std::vector<int> nodes;
  SourceLoc loc;
};
/// *SET_BEAM / *SET_DISCRETE / *SET_SOLID (_GENERATE): indices into Model::beams / discretes / solids.
struct ElementSet {
  int id = 0;
  std::vector<int> elements;
  SourceLoc loc;
};
struct PartSet {
  int id = 0;
  std::vector<int> parts;  ///< indices into Model::parts
  SourceLoc loc;
};
struct SegmentSet {
  int id = 0;
  std::vector<std::array<int, 4>> segments;  ///< node indices; triangles repeat n3 as n4
  SourceLoc loc;
};

// ---------------------------------------------------------------- materials
// Parameter sets of the material laws, exactly as the deck gives them (after
// defaults). The kernels live in materials/; each law's struct there is built
// from one of these.

/// *MAT_ELASTIC (001).
struct MatElasticParams {
  double rho = 0, E = 0, nu = 0;
  double da = 0, db = 0;  ///< axial/bending damping (beams only; read, unused for solids)
};

/// *MAT_VISCOELASTIC (006): G(t) = GI + (G0 - GI) exp(-beta t), elastic bulk.
struct MatViscoelasticParams {
  double rho = 0, K = 0, G0 = 0, GI = 0, beta = 0;
};

/// *MAT_PIECEWISE_LINEAR_PLASTICITY (024).
struct MatPiecewiseLinearPlasticityParams {
  double rho = 0, E = 0, nu = 0, sigy = 0, etan = 0;
  double fail = 1e21;       ///< effective plastic strain at failure (erosion); <0 user subroutine (unsupported)
  double tdel = 0;          ///< minimum time step for element deletion
  double c = 0, p = 0;      ///< Cowper-Symonds; 0 = rate independent
  int lcss_curve = -1;      ///< index into Model::curves (yield stress vs plastic strain), or
  int lcss_table = -1;      ///< index into Model::tables (strain rate -> curve)
  int lcsr_curve = -1;      ///< curve scaling the yield stress vs strain rate
  double vp = 0;            ///< 0: scale yield stress (default), 1: viscoplastic
  std::vector<double> eps, es;  ///< up to 8 (plastic strain, yield stress) pairs when no LCSS
};

/// *MAT_MOONEY-RIVLIN_RUBBER (027).
struct MatMooneyRivlinParams {
  double rho = 0, nu = 0, A = 0, B = 0;
  double ref = 0;
  // Curve-fit option (used when A = B = 0 and a curve is given).
  double sgl = 0, sw = 0, st = 0;
  int lcid_curve = -1;
};

/// Every law's parameters. Alternative i matches row i of the law registry
/// (materials/registry.cpp). The laws in their own folder (materials/<law>/,
/// included through materials/law_params.hpp) follow the older ones.
using MaterialParams =
    std::variant<MatElasticParams, MatViscoelasticParams, MatPiecewiseLinearPlasticityParams, MatMooneyRivlinParams,
                 MatNullParams, MatFabricParams, MatSpringElasticParams, MatDamperViscousParams,
                 MatSpringNonlinearElasticParams, MatSpringGeneralNonlinearParams, MatCableDiscreteBeamParams,
                 MatGeneralNonlinear6dofParams, MatGeneralNonlinear1dofParams, MatRigidParams,
                 MatPlasticKinematicParams, MatPlasticityCompressionTensionParams, MatOgdenRubberParams,
                 MatHyperelasticRubberParams, MatFuChangFoamParams, MatLowDensityFoamParams, MatSimplifiedRubberParams,
                 MatHillFoamParams, MatKelvinMaxwellParams, MatElasticFluidParams, MatMuscleParams,
                 MatSpringMuscleParams>;

/// *MAT_ADD_EROSION: failure criteria added to the elements of material MID
/// (LS-DYNA Keyword Manual Vol. II). A field left 0 (or equal to EXCL) is off;
/// the reader stores it as 0. Fields the solver does not compute are rejected
/// by the reader when non-zero (docs/keywords.md).
struct AddErosion {
  int mid = 0;              ///< material id as read (include offset applied)
  int material_index = -1;  ///< into Model::materials (resolved)
  // card 1
  double excl = 0, mxpres = 0, mneps = 0, effeps = 0, voleps = 0, numfip = 1, ncs = 1;
  // card 2
  double mnpres = 0, sigp1 = 0, sigvm = 0, mxeps = 0, epssh = 0, sigth = 0, impulse = 0, failtm = 0;
  // card 3 (optional)
  int idam = 0, lcregd = 0;
  // card 4 (optional)
  int lcfld = 0, nsff = 10, lceps12 = 0, lceps13 = 0, lcepsmx = 0;
  double epsthin = 0, engcrt = 0, radcrt = 0;
  // card 5 (optional)
  double dteflt = 0, volfrac = 0.5, mxtmp = 0, dtmin = 0, diagr = 0, edger = 0;
  int ffunc = 0;
  SourceLoc loc;
};

struct Material {
  int id = 0;
  std::string keyword;  ///< e.g. "*MAT_ELASTIC"
  std::string title;
  MaterialParams params;
  SourceLoc loc;
  double density() const;
};

// ------------------------------------------------------------ parts, sections
struct SectionSolid {
  int id = 0;
  int elform = 1;  ///< 1: constant stress hex, 2: selectively reduced hex, 10: 1-point tet (others rejected by the reader)
  int aet = 0;
  SourceLoc loc;
};

/// *HOURGLASS or the *CONTROL_HOURGLASS default. ihq 0 is resolved to 1.
struct Hourglass {
  int id = 0;
  int ihq = 1;
  double qm = 0.1;
  int ibq = 0;
  double q1 = 1.5, q2 = 0.06;
  double qb = 0.1, qw = 0.1;
  SourceLoc loc;
};

/// Which section vector Part::section_index points into.
enum class SectionKind : std::uint8_t { solid, shell, beam, discrete };

struct Part {
  int id = 0;
  std::string title;
  int section_index = -1;    ///< into Model::solid_sections, shell_sections, beam_sections or discrete_sections
  int material_index = -1;   ///< into Model::materials
  int hourglass_index = -1;  ///< into Model::hourglasses; -1: *CONTROL_HOURGLASS default
  SourceLoc loc;
  SectionKind section_kind = SectionKind::solid;  ///< which vector section_index points into
  PartContact contact = {};  ///< *PART_CONTACT values (given = false for *PART)
  bool averaged = false;     ///< *PART_AVERAGED: the part's trusses are one muscle (elements/muscle_line.hpp)
};

// ------------------------------------------------------------------- elements
/// *ELEMENT_SOLID, stored as 8 node indices in LS-DYNA order. Degenerate
/// shapes are written the LS-DYNA way: tet = n1 n2 n3 n4 n4 n4 n4 n4,
/// wedge (pentahedron) = n1 n2 n3 n4 n5 n5 n6 n6, pyramid = n1..n5 n5 n5 n5.
struct SolidElements {
  std::vector<int> id;
  std::vector<int> part_index;
  std::vector<std::array<int, 8>> nodes;
  std::vector<SourceLoc> loc;
  std::size_t size() const { return id.size(); }
};

// -------------------------------------------------------- boundary conditions
/// Translational DOF mask bit for x, y, z (rotations are bits 3-5).
enum DofBits : std::uint8_t { kDofX = 1, kDofY = 2, kDofZ = 4, kDofRx = 8, kDofRy = 16, kDofRz = 32 };

/// *BOUNDARY_SPC_NODE/_SET and *NODE TC/RC, merged per node.
struct Spc {
  int node = 0;
  std::uint8_t dofs = 0;  ///< DofBits
  SourceLoc loc;
};

/// *BOUNDARY_PRESCRIBED_MOTION_NODE/_SET, one record per node.
struct PrescribedMotion {
  enum class Kind { velocity = 0, acceleration = 1, displacement = 2 };
  int node = 0;
  int dof = 1;  ///< 1, 2, 3 (x, y, z); 4 (vector, unsupported) is rejected by the reader
  Kind kind = Kind::velocity;
  int curve_index = -1;
  double sf = 1.0;
  double birth = 0.0;
  double death = 1e28;
  SourceLoc loc;
};

/// *LOAD_BODY_X/Y/Z. Positive value accelerates the body toward -axis
/// (LS-DYNA convention: gravity in -z is *LOAD_BODY_Z with +9.81e-3).
struct BodyLoad {
  int axis = 2;  ///< 0, 1, 2
  int curve_index = -1;
  double sf = 1.0;
  std::vector<int> parts;  ///< empty: all parts; else part indices (*LOAD_BODY_PARTS)
  SourceLoc loc;
};

/// *LOAD_NODE_POINT/_SET, one record per node.
struct NodalLoad {
  int node = 0;
  int dof = 1;  ///< 1, 2, 3
  int curve_index = -1;
  double sf = 1.0;
  SourceLoc loc;
};

/// *LOAD_SEGMENT/_SET: pressure p(t) = sf * curve(t - at) on a segment.
/// Positive pressure acts against the right-hand normal of n1-n2-n3(-n4).
struct PressureLoad {
  std::array<int, 4> nodes{};  ///< triangle: n4 == n3
  int curve_index = -1;
  double sf = 1.0;
  double arrival = 0.0;
  SourceLoc loc;
};

/// Initial nodal velocity (all *INITIAL_VELOCITY* keywords resolve to this).
struct InitialVelocity {
  int node = 0;
  std::array<double, 3> v{};
  SourceLoc loc;
  std::array<double, 3> w{};  ///< angular velocity (VXR VYR VZR) of a node with rotational DOFs (the reader leaves it 0)
};

// -------------------------------------------------------------------- damping
/// *DAMPING_GLOBAL and *DAMPING_PART_MASS: nodal force -d(t) m v per DOF.
struct MassDamping {
  std::vector<int> parts;  ///< empty: global (all nodes)
  int curve_index = -1;    ///< damping coefficient vs time; -1: constant `value`
  double value = 0.0;      ///< constant coefficient (DAMPING_GLOBAL VALDMP) or scale (PART_MASS SF)
  std::array<double, 3> scale{1.0, 1.0, 1.0};  ///< STX, STY, STZ (1 when not given)
  SourceLoc loc;
};

// --------------------------------------------------------------------- control
struct Control {
  // *CONTROL_TERMINATION
  double end_time = 0.0;
  long end_cycle = 0;  ///< 0: none
  double dt_min = 0.0; ///< DTMIN factor of the initial step (0: none)
  // *CONTROL_TIMESTEP
  double dt_init = 0.0;
  double tssfac = 0.9;
  double dt2ms = 0.0;
  int lctm_curve = -1;  ///< curve limiting the maximum step
  int erode = 0;
  // *CONTROL_HOURGLASS (default hourglass for parts without HGID)
  int ihq = 1;
  double qh = 0.1;
  // *CONTROL_BULK_VISCOSITY
  double q1 = 1.5, q2 = 0.06;
  int bulk_type = 1;
  // *CONTROL_SHELL (the fields the solver honours; the reader rejects the
  // others when they are not at their default)
  int esort = 0;         ///< ESORT 0: triangles of ELFORM 2 parts run as degenerate BT; 1 (and 2): as C0 triangles
  int istupd = 0;        ///< ISTUPD 0 (and 2): constant thickness; 1 (and 3): membrane straining changes it
  int intgrd = 0;        ///< INTGRD 0: Gauss, 1: Lobatto through the thickness
  double rotascl = 1.0;  ///< ROTASCL: factor on the shell rotational inertia
};

/// *DATABASE_CROSS_SECTION_PLANE / _SET, resolved (solver/cross_sections.hpp,
/// docs/theory/cross-sections.md). A plane section keeps its geometry; the
/// solver finds the cut elements at t = 0. A set section lists its nodes and
/// elements (indices into the Model arrays).
struct CrossSection {
  int id = 0;
  bool plane = true;
  std::vector<int> parts;                ///< plane: part indices of PSID (empty: every part)
  std::array<double, 3> point{}, normal{};  ///< plane: (XCT, YCT, ZCT) and the unit normal toward (XCH, YCH, ZCH)
  double radius = 0.0;                   ///< plane: > 0 limits the section to a circle
  std::array<double, 3> edge{};          ///< plane: unit L edge (XHEV... projected on the plane), with lenl, lenm > 0
  double lenl = 0.0, lenm = 0.0;         ///< plane: rectangle lengths (0: unbounded)
  std::vector<int> nodes, solids, shells, beams, discretes;  ///< set: NSID nodes, HSID/SSID/BSID/DSID elements
  SourceLoc loc;
};

struct OutputControl {
  double d3plot_dt = 0.0;  ///< *DATABASE_BINARY_D3PLOT DT (0: first and last state only)
  int d3plot_curve = -1;   ///< LCDT: interval vs time
  double glstat_dt = 0.0;  ///< *DATABASE_GLSTAT DT (0: no glstat requested; the solver then uses d3plot_dt)
  double nodout_dt = 0.0;  ///< *DATABASE_NODOUT DT
  std::vector<int> history_nodes;  ///< *DATABASE_HISTORY_NODE(_ID/_SET), node indices, in deck order
  std::vector<std::string> history_node_headings;  ///< same length; empty strings when none
  /// *DATABASE_HISTORY_BEAM(_SET) / _DISCRETE(_SET): element indices (Model::beams / discretes), deck order.
  std::vector<int> history_beams, history_discretes;
  /// *DATABASE_HISTORY_SOLID(_ID/_SET) / _SHELL(_ID/_SET): element indices (Model::solids / shells), deck order.
  std::vector<int> history_solids, history_shells;
  /// *DATABASE_ELOUT DT: interval of history.h5 /elout (0: the glstat interval, as /nodout).
  double elout_dt = 0.0;
  double secforc_dt = 0.0;  ///< *DATABASE_SECFORC DT (0: the glstat interval)
  std::vector<CrossSection> cross_sections;  ///< deck order
};

/// A diagnostic the reader wants the user to see (unknown keyword, ignored option).
struct Warning {
  std::string message;
  SourceLoc loc;
};

struct Model {
  std::string title;
  std::vector<std::string> files;  ///< files read, by SourceLoc::file

  // Nodes: dense arrays; coordinates interleaved x0 y0 z0 x1 ...
  std::vector<int> node_ids;
  std::vector<double> coordinates;
  std::vector<SourceLoc> node_loc;

  std::vector<Part> parts;
  std::vector<SectionSolid> solid_sections;
  std::vector<SectionShell> shell_sections;
  std::vector<SectionBeam> beam_sections;
  std::vector<SectionDiscrete> discrete_sections;
  std::vector<Material> materials;
  std::vector<Hourglass> hourglasses;
  std::vector<AddErosion> erosions;  ///< *MAT_ADD_EROSION, at most one per material
  SolidElements solids;
  ShellElements shells;
  ReferenceGeometry airbag_reference;  ///< *AIRBAG_REFERENCE_GEOMETRY
  BeamElements beams;
  DiscreteElements discretes;
  std::vector<SdOrientation> sd_orientations;  ///< *DEFINE_SD_ORIENTATION (VID of discretes)
  std::vector<NodalMass> nodal_masses;
  std::vector<NodalInertia> nodal_inertias;

  std::vector<Curve> curves;
  std::vector<Table> tables;
  std::vector<NodeSet> node_sets;
  std::vector<PartSet> part_sets;
  std::vector<ElementSet> beam_sets, discrete_sets;
  std::vector<ElementSet> solid_sets;  ///< *SET_SOLID(_GENERATE): indices into Model::solids
  std::vector<SegmentSet> segment_sets;
  std::vector<ShellSet> shell_sets;  ///< *SET_SHELL_LIST
  // Contact (solver/model_contact.hpp; contact/ computes it).
  std::vector<ContactInterface> contacts;
  ControlContact control_contact;

  std::vector<Spc> spcs;
  std::vector<PrescribedMotion> prescribed;
  std::vector<BodyLoad> body_loads;
  std::vector<NodalLoad> nodal_loads;
  std::vector<PressureLoad> pressure_loads;
  std::vector<InitialVelocity> initial_velocities;
  std::vector<MassDamping> damping;
  RigidModel rigid;  ///< rigid bodies, joints, coordinate systems, interpolation (solver/model_rigid.hpp)
  ModelFunctions functions;  ///< curve functions, functions, sensors (solver/model_functions.hpp)
  ModelControllers controllers;  ///< *HBM_CONTROLLER_* (solver/model_controllers.hpp)
  ModelAirbags airbags;  ///< *AIRBAG_SIMPLE_AIRBAG_MODEL, *AIRBAG_WANG_NEFSKE (solver/model_airbags.hpp)
  ModelBelts belts;  ///< seat belts, sliprings, retractors, sensors, pretensioners (solver/model_belts.hpp)

  Control control;
  OutputControl output;

  /// Keyword counts as read (for `hbm check`), in first-seen order.
  std::vector<std::pair<std::string, long>> keyword_counts;
  std::vector<Warning> warnings;
  std::vector<Warning> unknown_keywords;  ///< "*KEYWORD" + location, one per occurrence

  std::size_t num_nodes() const { return node_ids.size(); }
  /// "file:line" for messages; "<unknown>" when loc is unset.
  std::string where(SourceLoc loc) const;
};

/// Whether a part's material is *MAT_RIGID (its elements form a rigid body and are not computed).
inline bool part_is_rigid(const Model& m, int part_index) {
  const Part& p = m.parts[static_cast<std::size_t>(part_index)];
  return p.material_index >= 0 && std::holds_alternative<MatRigidParams>(m.materials[p.material_index].params);
}

}  // namespace hbm
