#pragma once
// Result files of a run: states.h5 + states.xdmf, history.h5, summary.json.
// The schema is documented in docs/hdf5-schema.md; files carry
// the attribute `hbm_schema_version` on their root group.
//
// The solver hands the writers plain views of its arrays; writers copy what
// they need and never keep the pointers after a call returns.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hbm {

inline constexpr int kResultSchemaVersion = 1;

/// Static description of the mesh, written once to states.h5:/mesh.
struct ResultMesh {
  std::vector<int> node_ids;
  std::vector<double> initial_coordinates;  ///< N*3
  struct Block {
    std::string name;          ///< e.g. "solid_hex8_part1"
    std::string element_type;  ///< "hex8" or "tet4"
    int nodes_per_element = 8;
    std::vector<int> element_ids;
    std::vector<int> part_ids;
    std::vector<int> connectivity;  ///< E * nodes_per_element, 0-based node indices
    std::vector<std::string> history_names;  ///< one per history column
    bool has_stress = true;                  ///< continuum blocks: stress, plastic_strain (and history)
    std::vector<std::string> cell_scalars;   ///< extra per-element scalars (e.g. "axial_force" of trusses, springs)
  };
  std::vector<Block> blocks;
};

/// One output state; pointer sizes follow ResultMesh (N nodes, E elements per block).
struct StateView {
  double time = 0.0;
  const double* coordinates = nullptr;   ///< N*3
  const double* displacement = nullptr;  ///< N*3
  const double* velocity = nullptr;      ///< N*3
  struct Block {
    const double* stress = nullptr;          ///< E*6, xx yy zz xy yz zx (element average)
    const double* plastic_strain = nullptr;  ///< E
    const double* history = nullptr;         ///< E*H (H = history_names.size()); may be null when H = 0
    const std::uint8_t* deleted = nullptr;   ///< E, 1 = eroded
    std::vector<const double*> scalars;      ///< E each, one per ResultMesh::Block::cell_scalars entry
  };
  std::vector<Block> blocks;
};

/// Writes DIR/states.h5 and DIR/states.xdmf. Each write() leaves both files
/// complete and readable (flushed) so a run killed later keeps every state
/// written so far. finish() marks the file complete (attribute `complete` = 1).
class StatesWriter {
 public:
  StatesWriter(const std::filesystem::path& dir, const ResultMesh& mesh);
  ~StatesWriter();
  StatesWriter(const StatesWriter&) = delete;
  StatesWriter& operator=(const StatesWriter&) = delete;
  void write(const StateView& state);
  void finish();
  int states_written() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One row of /glstat.
struct GlstatSample {
  double time = 0;
  double kinetic_energy = 0, internal_energy = 0, hourglass_energy = 0, damping_energy = 0;
  double external_work = 0, eroded_energy = 0, total_energy = 0, energy_ratio = 1, time_step = 0;
  double added_mass = 0;
  double contact_energy = 0;  ///< all contact interfaces (penalty stored + friction and damping dissipation)
};

/// One row of /nodout for the tracked nodes (each pointer: n_tracked*3 values).
struct NodoutSample {
  double time = 0;
  const double* coordinates = nullptr;
  const double* displacement = nullptr;
  const double* velocity = nullptr;
  const double* acceleration = nullptr;
};

/// One row of /rbdout for the R rigid bodies (global frame, at the row's
/// time): centre of mass position, velocity, acceleration and angular
/// velocity (R*3 each) and the rotation matrix R (R*9, row-major, global =
/// R * body, body axes coinciding with the global axes at t = 0).
struct RbdoutSample {
  double time = 0;
  const double* position = nullptr;
  const double* velocity = nullptr;
  const double* acceleration = nullptr;
  const double* angular_velocity = nullptr;
  const double* rotation = nullptr;
};

/// One row of /jntforc for the J joints (global frame): the force and moment
/// (J*3 each) the joint exerts on its first body (nodes N1, N3, ...).
struct JntforcSample {
  double time = 0;
  const double* force = nullptr;
  const double* moment = nullptr;
};

/// One row of /rcforc for the I contact interfaces (global frame): the
/// resultant contact force on the slave side's nodes and on the master side's
/// nodes (I*3 each) and the contact energy of each interface (I).
struct RcforcSample {
  double time = 0;
  const double* slave_force = nullptr;
  const double* master_force = nullptr;
  const double* contact_energy = nullptr;
};

/// One row of /secforc for the S cross sections (global frame, S*3 each): the
/// force and moment the material on the positive side of the section exerts
/// on the negative side (docs/theory/cross-sections.md) and the centroid of the
/// section nodes, about which the moment is taken.
struct SecforcSample {
  double time = 0;
  const double* force = nullptr;
  const double* moment = nullptr;
  const double* centroid = nullptr;
};

/// One row of /elout/solid or /elout/shell for E elements of at most P points
/// each (docs/hdf5-schema.md): stress E*P*6, strain E*P*6 (solids) or E*3*6
/// (shells: inner, mid, outer surface at the centre), plastic_strain E*P; the
/// points past an element's own count are NaN.
struct EloutSample {
  double time = 0;
  const double* stress = nullptr;
  const double* strain = nullptr;
  const double* plastic_strain = nullptr;
};

/// Which /elout group.
enum class EloutKind { solid = 0, shell = 1 };

/// One row of /elout/beam for E beam elements of at most P section points
/// (docs/hdf5-schema.md): resultants E*6 (N, Q_s, Q_t, M_s, M_t, torque in the
/// element's r, s, t axes), axial_stress and plastic_strain E*P (Hughes-Liu
/// section points; NaN past an element's own count, all NaN for resultant beams
/// and trusses).
struct EloutBeamSample {
  double time = 0;
  const double* resultants = nullptr;
  const double* axial_stress = nullptr;
  const double* plastic_strain = nullptr;
};

/// One row of /muscles for the M muscle elements: muscle length, its rate,
/// activation and the active, passive and damping force parts (M each).
struct MusclesSample {
  double time = 0;
  const double* length = nullptr;
  const double* velocity = nullptr;
  const double* activation = nullptr;
  const double* active_force = nullptr;
  const double* passive_force = nullptr;
  const double* damping_force = nullptr;
};

/// One row of /controllers for the C posture controllers (*HBM_CONTROLLER_PID):
/// sensed angle, error, demand (C each), and the mean excitation and activation
/// of the DIR +1 and DIR -1 muscle groups (C*2 each: [+1, -1]).
struct ControllersSample {
  double time = 0;
  const double* sensed_angle = nullptr;
  const double* error = nullptr;
  const double* demand = nullptr;
  const double* excitation = nullptr;
  const double* activation = nullptr;
};

/// One row of /actuators for the A joint torque actuators (*HBM_CONTROLLER_TORQUE),
/// global components (A*3 each): the angle the PID sees (undelayed), the torque on the
/// distal body and the static torque (0 before TSTAT).
struct ActuatorsSample {
  double time = 0;
  const double* angle = nullptr;
  const double* torque = nullptr;
  const double* static_torque = nullptr;
};

/// One row of /abstat for the A control-volume airbags (*AIRBAG_..., A each):
/// volume, absolute pressure, gas temperature, gas mass, inflator and outflow
/// mass flow rates, gas density.
struct AbstatSample {
  double time = 0;
  const double* volume = nullptr;
  const double* pressure = nullptr;
  const double* temperature = nullptr;
  const double* gas_mass = nullptr;
  const double* inflow = nullptr;
  const double* outflow = nullptr;
  const double* density = nullptr;
};

/// One row of /sbtout (seat belts; post/sbtout.hpp).
struct SbtoutSample {
  double time = 0.0;
  std::vector<double> belt_force, belt_length;            ///< per *ELEMENT_SEATBELT (B): tension, current length
  std::vector<double> retractor_pullout, retractor_force;  ///< per retractor (R)
  std::vector<double> slipring_slip;                       ///< per slipring (S): length passed from SBID1 to SBID2
  std::vector<double> pretensioner_state;                  ///< per pretensioner (P): 0 waiting, 1 acting, 2 done
};

/// Writes DIR/history.h5 with extendible (T x ...) datasets.
/// flush() makes everything appended so far durable; finish() marks complete.
class HistoryWriter {
 public:
  /// nodout_ids: deck ids of the tracked nodes; rbdout_ids: part ids (or
  /// body ids) of the rigid bodies; jntforc_ids: joint ids. An empty list
  /// writes no such group (its append_* then throws std::logic_error).
  /// rcforc_ids: contact interface ids; muscle_ids: element ids of the muscles;
  /// controller_ids: *HBM_CONTROLLER_PID ids; actuator_ids: *HBM_CONTROLLER_TORQUE ids.
  HistoryWriter(const std::filesystem::path& dir, const std::vector<int>& nodout_ids,
                const std::vector<int>& rbdout_ids = {}, const std::vector<int>& jntforc_ids = {},
                const std::vector<int>& rcforc_ids = {}, const std::vector<int>& muscle_ids = {},
                const std::vector<int>& controller_ids = {}, const std::vector<int>& actuator_ids = {});
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;
  void append_glstat(const GlstatSample& s);
  void append_nodout(const NodoutSample& s);
  /// Names of the tracked nodes (*DATABASE_HISTORY_NODE_ID headings; "" for none), one per
  /// nodout id, written as the string-list attribute /nodout@names (docs/hdf5-schema.md).
  void set_nodout_names(const std::vector<std::string>& names);
  void append_rbdout(const RbdoutSample& s);
  void append_jntforc(const JntforcSample& s);
  void append_rcforc(const RcforcSample& s);
  void append_muscles(const MusclesSample& s);
  void append_controllers(const ControllersSample& s);
  void append_actuators(const ActuatorsSample& s);
  /// Creates /abstat for the airbags with these ids (before the first flush with rows; empty: none).
  void add_abstat(const std::vector<int>& airbag_ids);
  void append_abstat(const AbstatSample& s);
  /// /sbtout (post/sbtout.hpp): call once before the first append_sbtout; no group without belts.
  void enable_sbtout(const std::vector<int>& belt_ids, const std::vector<int>& retractor_ids,
                     const std::vector<int>& slipring_ids, const std::vector<int>& pretensioner_ids);
  void append_sbtout(const SbtoutSample& s);
  /// Creates /secforc for the cross sections with these ids (before the first flush with rows; empty: none).
  void add_secforc(const std::vector<int>& section_ids);
  void append_secforc(const SecforcSample& s);
  /// Creates /elout/<kind> for the elements with these ids and per-element point
  /// counts (P = the largest); before the first flush with rows; empty ids: none.
  void add_elout(EloutKind kind, const std::vector<int>& element_ids, const std::vector<int>& points);
  void append_elout(EloutKind kind, const EloutSample& s);
  /// Creates /elout/beam for these beam elements and section point counts (0: resultants only).
  void add_elout_beam(const std::vector<int>& element_ids, const std::vector<int>& points);
  void append_elout_beam(const EloutBeamSample& s);
  void flush();
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Totals of a run, written to DIR/summary.json.
struct RunSummary {
  std::string termination = "normal";  ///< "normal" or "error"
  std::string error_message;           ///< when termination == "error"
  double end_time = 0;
  long cycles = 0;
  long elements = 0;
  double element_cycles = 0;
  double wall_seconds = 0;
  double ns_per_element_cycle = 0;
  int threads = 1;
  std::vector<std::string> warnings;
  GlstatSample final_energies;
  std::vector<std::pair<int, double>> added_mass_per_part;  ///< (part id, added mass) for mass scaling
  std::string deck;
  std::string hbm_version;
};

/// Writes DIR/summary.json atomically (temporary file + rename).
void write_summary(const std::filesystem::path& dir, const RunSummary& s);

}  // namespace hbm
