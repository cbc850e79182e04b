#pragma once
// The explicit central-difference integrator over a Model.
//
// Contract of step(): on entry the state holds x^n, v^{n-1/2}, the force f^n
// (external + internal at x^n) and the next increment dt^{n+1/2}. step()
// computes a^n = (f^n + f_damp^n)/m, v^{n+1/2} = v^{n-1/2} + dt^n a^n with
// dt^n = (dt^{n-1/2} + dt^{n+1/2})/2 (half of dt^{1/2} on the first cycle),
// applies constraints to v^{n+1/2}, moves x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2},
// and evaluates f^{n+1} and dt^{n+3/2}. On exit time() = t^{n+1}.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/aligned.hpp"

#include "contact/contact.hpp"
#include "elements/solid_block.hpp"
#include "elements/structural_block.hpp"
#include "solver/chunking.hpp"
#include "solver/constraints.hpp"
#include "solver/actuators.hpp"
#include "solver/airbags.hpp"
#include "solver/belts.hpp"
#include "solver/controllers.hpp"
#include "solver/function_runtime.hpp"
#include "solver/joints.hpp"
#include "solver/interpolation.hpp"
#include "solver/loads.hpp"
#include "solver/model.hpp"
#include "solver/rigid_bodies.hpp"

namespace hbm {

/// A run-time failure of the physics (inverted element, step collapse); the
/// message names element, part, source line, cycle and time.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A model that cannot start (inverted element at start, zero mass node with
/// load); thrown by the constructor, names file and line.
class SetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Global energies (deck units), accumulated since t = 0.
struct Energies {
  double kinetic = 0, internal = 0, hourglass = 0, damping = 0, external_work = 0, eroded = 0;
  double contact = 0;  ///< contact energy: penalty energy stored + friction and damping dissipation (contact/)
  double initial = 0;  ///< kinetic + internal at t = 0
  double total() const { return kinetic + internal + hourglass + damping + eroded + contact; }
  double ratio() const {
    const double ref = initial + external_work;
    return ref != 0.0 ? total() / ref : 1.0;
  }
};

/// The smallest stable element steps at the start (for `hbm check`).
struct ElementStep {
  int element_id = 0, part_id = 0;
  double dt = 0;
  const char* keyword = "*ELEMENT_SOLID";
};

class CrossSections;  // solver/cross_sections.hpp

class Simulation {
 public:
  /// Builds element blocks, masses, constraints and loads, applies mass
  /// scaling and initial velocities, and evaluates f^0 and dt^{1/2}.
  explicit Simulation(const Model& model);
  ~Simulation();

  void step();

  double time() const { return time_; }
  long cycle() const { return cycle_; }
  /// The increment the next step() will take, dt^{n+1/2}.
  double next_dt() const { return dt_next_; }
  bool finished() const;
  const Energies& energies() const { return energies_; }
  /// Kinetic energy at the current integer time (updates energies().kinetic).
  void update_kinetic_energy();

  const Model& model() const { return model_; }
  std::size_t num_nodes() const { return x0_.size() / 3; }
  long num_elements() const { return num_elements_; }
  const std::vector<double>& coordinates() const { return x_; }
  const std::vector<double>& initial_coordinates() const { return x0_; }
  /// v^{n+1/2} (mid-step velocities).
  const std::vector<double>& half_step_velocities() const { return v_; }
  /// Velocity and acceleration estimates at the current integer time t^{n+1}.
  void integer_time_kinematics(std::vector<double>& v, std::vector<double>& a) const;
  const std::vector<double>& nodal_mass() const { return mass_; }
  const std::vector<std::unique_ptr<SolidBlock>>& blocks() const { return blocks_; }
  /// Trusses, discrete springs and dampers (and later shells and beams).
  const std::vector<std::unique_ptr<StructuralBlock>>& structural_blocks() const { return structural_; }
  /// Whether the model has rotational DOFs (then angular_velocities() is 3 per node).
  bool has_rotations() const { return !w_.empty(); }
  const std::vector<double>& angular_velocities() const { return w_; }
  /// Lumped rotational inertia per node (empty without rotational DOFs).
  const std::vector<double>& rotational_inertia() const { return inertia_; }
  /// Nodal masses plus the masses of the rigid bodies.
  double total_mass() const;
  double added_mass() const { return added_mass_total_; }
  /// (part id, added mass) for parts that received mass scaling.
  const std::vector<std::pair<int, double>>& added_mass_per_part() const { return added_mass_per_part_; }
  /// The n smallest stable steps at t = 0 (before TSSFAC and mass scaling).
  std::vector<ElementStep> smallest_steps(std::size_t n) const;
  std::size_t state_bytes() const;
  /// Rigid bodies (*MAT_RIGID parts, nodal rigid bodies, spotwelds).
  const RigidBodies& rigid_bodies() const { return rigid_; }
  /// Joints (*CONSTRAINED_JOINT_*, generalized stiffness): reactions for /jntforc.
  const Joints& joints() const { return joints_; }
  /// Contact interfaces (*CONTACT_...): resultants and energies for /rcforc.
  const Contacts& contacts() const { return contacts_; }
  /// Sensors and curve functions of this cycle (*SENSOR_DEFINE_*, *DEFINE_CURVE_FUNCTION).
  const FunctionRuntime& functions() const { return functions_; }
  /// Posture controllers (*HBM_CONTROLLER_PID, solver/controllers.hpp).
  const Controllers& controllers() const { return controllers_; }
  /// Joint torque actuators (*HBM_CONTROLLER_TORQUE, solver/actuators.hpp).
  const Actuators& actuators() const { return actuators_; }
  /// Control-volume airbags (*AIRBAG_..., solver/airbags.hpp).
  const Airbags& airbags() const { return airbags_; }
  /// Seat belt sliprings, retractors, sensors, pretensioners (solver/belts.hpp).
  const Belts& belts() const { return belts_; }
  /// Messages for the user from set-up (fitted material constants and the like).
  const std::vector<std::string>& notes() const { return notes_; }
  /// *DATABASE_CROSS_SECTION_* (solver/cross_sections.hpp): the section forces of the
  /// last element pass that captured them (captured at t = 0 and where asked).
  const CrossSections& cross_sections() const { return *sections_; }
  /// Whether the next step()'s element pass records the forces of the cut elements
  /// (the output cycles only: those elements then run one at a time).
  void capture_sections(bool on) { capture_sections_ = on; }

 private:
  void integer_time_kinematics_nodes(std::vector<double>& v, std::vector<double>& a) const;
  void build_blocks();
  void compute_masses();
  void structural_steps();
  void free_surface_steps();
  void apply_mass_scaling();
  void apply_initial_velocities();
  void evaluate_forces(double dt_taken);
  void setup_devices();
  void update_devices();
  void choose_next_dt(double dt_elements);
  [[noreturn]] void report_inverted(const ElementBlock& block, int local, bool at_start) const;

  const Model& model_;
  std::vector<std::unique_ptr<SolidBlock>> blocks_;
  std::vector<std::unique_ptr<StructuralBlock>> structural_;
  std::vector<std::vector<double>> structural_steps_;  ///< initial stable steps per structural block
  ChunkSchedule schedule_;
  std::vector<ChunkResult> chunk_results_;
  std::vector<double> initial_steps_;  ///< per element (model order), undeformed, unscaled
  long num_elements_ = 0;

  std::vector<double> x0_, x_, v_, fext_, mass_;
  AlignedVector<double> f_;  ///< 64-byte aligned: the chunk colouring is per cache line
  std::vector<std::vector<double>> volumes_;  ///< initial element volumes per block
  std::vector<double> accel_, work_slot_, damp_slot_;  ///< scratch of step()
  std::vector<double> damping_coef_;  ///< 3 per node (d * scale), empty without damping
  std::vector<std::vector<int>> damping_nodes_;  ///< per model damping entry: its parts' nodes (empty: all nodes)
  std::vector<double> w_, inertia_;   ///< angular velocity (3 per node) and rotational inertia; empty without rotations
  AlignedVector<double> mom_;         ///< moment accumulator (3 per node), like f_
  Constraints constraints_;
  Interpolations interp_;  ///< *CONSTRAINED_INTERPOLATION (RBE3)
  RigidBodies rigid_;
  Joints joints_;  ///< penalty joints and generalized joint stiffness (docs/theory/joints.md)
  ExternalLoads loads_;
  Contacts contacts_;  ///< penalty contact (contact/, docs/theory/contact.md)
  FunctionRuntime functions_;  ///< sensors and curve functions, once per cycle (solver/function_runtime.hpp)
  Controllers controllers_;    ///< posture controllers, after the functions (solver/controllers.hpp)
  Actuators actuators_;        ///< joint torque actuators, with the joint moments (solver/actuators.hpp)
  Airbags airbags_;            ///< control-volume airbags: pressure loads with the external loads (solver/airbags.hpp)
  Belts belts_;                ///< seat belt devices, before the element pass (solver/belts.hpp)

  double time_ = 0, dt_prev_ = 0, dt_next_ = 0, dt_first_ = 0;
  long cycle_ = 0;
  Energies energies_;
  double work_booked_ = 0.0;  ///< external work of the loads and reactions up to t^{n-1/2}
  double added_mass_total_ = 0;
  std::vector<std::pair<int, double>> added_mass_per_part_;
  std::vector<std::string> notes_;
  std::unique_ptr<CrossSections> sections_;  ///< never null after construction
  bool capture_sections_ = true;              ///< the initial pass records the section forces of t = 0
};

}  // namespace hbm
