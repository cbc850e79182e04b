// *SENSOR_SWITCH states (solver/sensor_switches.hpp): LT / GT (strict), TIMWIN
// (the condition held without a break), TDELAY (fires that long after), and a
// fired switch stays fired. Times are multiples of 1/8 so every comparison is
// exact in binary: the expected firing times are exact.
#include <gtest/gtest.h>

#include <vector>

#include "solver/sensor_switches.hpp"

namespace hbm {
namespace {

constexpr double kDt = 0.125;

SensorSwitch make_switch(SensorSwitch::Logic logic, double value, double timwin, double tdelay) {
  SensorSwitch w;
  w.id = 1, w.sensor = 0, w.logic = logic, w.value = value, w.time_window = timwin, w.delay = tdelay;
  return w;
}

/// Runs one switch on the sensor history s(t) from t = 0 to `end`; the first time it is fired (-1: never).
template <class S>
double first_fired(const std::vector<SensorSwitch>& defs, S&& s, double end, SensorSwitches& sw) {
  sw.setup(defs);
  double seen = -1.0;
  for (int k = 0; k * kDt <= end; ++k) {
    const double t = k * kDt, v[1] = {s(t)};
    sw.update(t, v);
    if (seen < 0.0 && sw.fired(0)) seen = t;
  }
  return seen;
}

TEST(SensorSwitch, GtFiresOnceTheConditionHeldTimwin) {
  // s > 1 from t = 1 on; TIMWIN 0.5: fires at 1.5, fire time 1.5.
  const std::vector<SensorSwitch> d{make_switch(SensorSwitch::Logic::gt, 1.0, 0.5, 0.0)};
  SensorSwitches sw;
  EXPECT_EQ(first_fired(d, [](double t) { return t >= 1.0 ? 2.0 : 0.0; }, 3.0, sw), 1.5);
  EXPECT_EQ(sw.fire_time(0), 1.5);
  EXPECT_EQ(sw.met_time(0), 1.5);
}

TEST(SensorSwitch, ABreakRestartsTheTimeWindow) {
  // s > 1 on [1, 1.25], below on (1.25, 2), above from 2: the window restarts at 2, fires at 2.5.
  const std::vector<SensorSwitch> d{make_switch(SensorSwitch::Logic::gt, 1.0, 0.5, 0.0)};
  SensorSwitches sw;
  const auto s = [](double t) { return (t >= 1.0 && t <= 1.25) || t >= 2.0 ? 2.0 : 0.0; };
  EXPECT_EQ(first_fired(d, s, 3.0, sw), 2.5);
}

TEST(SensorSwitch, LtAndStrictComparison) {
  // LT 1: s = 1 exactly does not meet it (strict); s = 0.5 from t = 2 does (TIMWIN 0: at once).
  const std::vector<SensorSwitch> d{make_switch(SensorSwitch::Logic::lt, 1.0, 0.0, 0.0)};
  SensorSwitches sw;
  EXPECT_EQ(first_fired(d, [](double t) { return t >= 2.0 ? 0.5 : 1.0; }, 3.0, sw), 2.0);
  // GT 1 on s = 1 exactly: never.
  const std::vector<SensorSwitch> g{make_switch(SensorSwitch::Logic::gt, 1.0, 0.0, 0.0)};
  EXPECT_EQ(first_fired(g, [](double) { return 1.0; }, 3.0, sw), -1.0);
  EXPECT_FALSE(sw.fired(0));
}

TEST(SensorSwitch, TdelayFiresThatLongAfterAndTheSwitchStaysFired) {
  // The condition holds for one cycle only (t = 1); TDELAY 0.75: fires at 1.75 although the
  // sensor has long fallen back, and stays fired to the end.
  const std::vector<SensorSwitch> d{make_switch(SensorSwitch::Logic::gt, 1.0, 0.0, 0.75)};
  SensorSwitches sw;
  EXPECT_EQ(first_fired(d, [](double t) { return t == 1.0 ? 2.0 : 0.0; }, 4.0, sw), 1.75);
  EXPECT_EQ(sw.met_time(0), 1.0);
  EXPECT_EQ(sw.fire_time(0), 1.75);
  EXPECT_TRUE(sw.fired(0));  // at t = 4, the sensor at 0 since t = 1.125
}

TEST(SensorSwitch, TimwinAndTdelayAdd) {
  // s > 1 from 1; TIMWIN 0.5 then TDELAY 0.25: fires at 1.75. Two switches on one sensor, each its own state.
  std::vector<SensorSwitch> d{make_switch(SensorSwitch::Logic::gt, 1.0, 0.5, 0.25),
                              make_switch(SensorSwitch::Logic::gt, 5.0, 0.0, 0.0)};
  SensorSwitches sw;
  EXPECT_EQ(first_fired(d, [](double t) { return t >= 1.0 ? 2.0 : 0.0; }, 3.0, sw), 1.75);
  EXPECT_EQ(sw.fire_time(0), 1.75);
  EXPECT_FALSE(sw.fired(1));  // its threshold 5 is never passed
}

}  // namespace
}  // namespace hbm
