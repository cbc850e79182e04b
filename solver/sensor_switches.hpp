#pragma once
// *SENSOR_SWITCH evaluation (docs/keywords.md, docs/theory/seatbelts.md "Load
// limiter"): once per cycle after the sensors (solver/function_runtime.hpp).
// hbm's reading: the condition (sensor value LT / GT VALUE, strict) must hold
// without a break for TIMWIN; the switch fires TDELAY after that, and once
// fired it stays fired (nothing turns a switch back here: *SENSOR_CONTROL,
// whose NREP repeats switching, is refused).

#include <span>
#include <vector>

#include "solver/model_functions.hpp"

namespace hbm {

class SensorSwitches {
 public:
  /// Keeps `defs` (it must outlive this object) and clears every state.
  void setup(const std::vector<SensorSwitch>& defs);
  /// At `time`, with the sensors' values of the cycle (ModelFunctions::sensors index). No allocation.
  void update(double time, std::span<const double> sensors);
  std::size_t size() const { return state_.size(); }
  bool fired(int k) const { return state_[static_cast<std::size_t>(k)].fired; }
  /// When switch k fired: the time its condition had held TIMWIN, plus TDELAY.
  double fire_time(int k) const { return state_[static_cast<std::size_t>(k)].fire_time; }
  /// When switch k's condition had held TIMWIN (-1: not yet).
  double met_time(int k) const { return state_[static_cast<std::size_t>(k)].met_time; }

 private:
  struct State {
    double since = -1.0;     ///< start of the present run of the condition (-1: it does not hold)
    double met_time = -1.0;  ///< the condition had held TIMWIN (-1: not yet)
    double fire_time = 0.0;
    bool fired = false;
  };
  const std::vector<SensorSwitch>* defs_ = nullptr;
  std::vector<State> state_;
};

}  // namespace hbm
