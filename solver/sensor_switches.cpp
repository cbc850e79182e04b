// SensorSwitches: *SENSOR_SWITCH states once per cycle (solver/sensor_switches.hpp).

#include "solver/sensor_switches.hpp"

namespace hbm {

void SensorSwitches::setup(const std::vector<SensorSwitch>& defs) {
  defs_ = &defs;
  state_.assign(defs.size(), State{});
}

void SensorSwitches::update(double time, std::span<const double> sensors) {
  if (!defs_) return;
  for (std::size_t k = 0; k < state_.size(); ++k) {
    State& s = state_[k];
    if (s.fired) continue;  // once fired, a switch stays fired
    const SensorSwitch& w = (*defs_)[k];
    if (s.met_time < 0.0) {
      // The condition, strict: sensor value < VALUE (LT) or > VALUE (GT); it must hold TIMWIN without a break.
      const double v = w.sensor >= 0 && static_cast<std::size_t>(w.sensor) < sensors.size()
                           ? sensors[static_cast<std::size_t>(w.sensor)]
                           : 0.0;
      const bool holds = w.logic == SensorSwitch::Logic::lt ? v < w.value : v > w.value;
      if (!holds) {
        s.since = -1.0;
        continue;
      }
      if (s.since < 0.0) s.since = time;
      if (time - s.since < w.time_window) continue;
      s.met_time = time;
    }
    // TDELAY after the condition was met (whatever the sensor does meanwhile), the switch fires.
    if (time >= s.met_time + w.delay) s.fired = true, s.fire_time = s.met_time + w.delay;
  }
}

}  // namespace hbm
