#pragma once
// The solver side of the function language (functions/, functions/README.md
// "Wiring into the solver"): once per cycle, at t^{n+1} before the element
// pass, the sensors (*SENSOR_DEFINE_*) in their dependency order, then the
// curve functions (*DEFINE_CURVE_FUNCTION) in theirs, then one commit of every
// program state (DELAY samples, PIDCTL integrals, persistent locals), then the
// switches (*SENSOR_SWITCH, solver/sensor_switches.hpp) on the sensors' values.
// Consumers read a curve function's value of the cycle through value_slot().

#include <vector>

#include "functions/evaluator.hpp"
#include "solver/model.hpp"
#include "solver/sensor_switches.hpp"

namespace hbm {

class Contacts;
class Joints;
class StructuralBlock;

/// What the sensors and functions read from the solver at t^{n+1}.
struct FunctionInputs {
  double time = 0.0;
  const double* x = nullptr;   ///< coordinates x^{n+1}
  const double* x0 = nullptr;  ///< initial coordinates
  const double* v = nullptr;   ///< velocities v^{n+1/2}
  const double* a = nullptr;   ///< accelerations a^n
  const Contacts* contacts = nullptr;
  const Joints* joints = nullptr;
};

class FunctionRuntime {
 public:
  /// Allocates one state per curve function and per *DEFINE_FUNCTION (its
  /// locals are shared by all its callers), and finds the discrete-element
  /// blocks the FORCE sensors read.
  void setup(const Model& m, const std::vector<const StructuralBlock*>& discrete_blocks);

  bool empty() const { return cf_states_.empty() && sensors_.empty(); }

  /// Computes the sensors and curve functions at `in.time` and commits.
  void update(const FunctionInputs& in);

  /// The value of the cycle of Model::curves[k] when that curve is a curve
  /// function (SFO (f + OFFO)); nullptr otherwise. Stable after setup().
  const double* value_slot(int model_curve) const;

  /// Sensor values by ModelFunctions::sensors index.
  const std::vector<double>& sensors() const { return sensors_; }
  /// Curve function values by ModelFunctions::curve_functions index.
  const std::vector<double>& curve_function_values() const { return cf_values_; }
  /// *SENSOR_SWITCH states (ModelFunctions::switches index), updated after the sensors.
  const SensorSwitches& switches() const { return switches_; }

 private:
  static double curve_cb(const void* user, int index, double x);
  static double call_cb(const void* user, int index, const double* args, int n);
  double sensor_value(const Sensor& s, const FunctionInputs& in) const;

  const Model* model_ = nullptr;
  std::vector<fn::ProgramState> cf_states_, fn_states_;
  std::vector<double> cf_values_, sensors_;
  std::vector<int> curve_to_cf_;  ///< Model::curves index -> curve function index (-1: a plain curve)
  std::vector<Curve> tabulated_;  ///< per ModelFunctions::functions entry (tabulated ones)
  /// FORCE sensors: per Model::discretes index, the block and its local index (null: none).
  std::vector<std::pair<const StructuralBlock*, int>> discrete_at_;
  fn::EvalContext ctx_;
  SensorSwitches switches_;
};

}  // namespace hbm
