#pragma once
// Units of hbm post (docs/user-guide.md, "hbm post"): every channel is held in SI
// (s, m, m/s, m/s², N, N·m, Pa, m³, rad/s, kg); recorded data name their units, an
// hbm run is in deck units (RunUnits, mm/ms/kg by default) and is converted here.

#include <string>
#include <string_view>

namespace hbm::post {

/// A physical quantity: what a channel measures, so that its SI unit and its default report unit are known.
enum class Quantity {
  time,
  length,
  velocity,
  acceleration,
  force,
  moment,
  pressure,
  volume,
  angular_velocity,
  mass,
  mass_flow,
  temperature,
  dimensionless
};

/// The SI unit name of a quantity ("m/s^2", "N", ...).
std::string_view si_unit(Quantity q);
/// The unit results are reported in unless a criterion names one: g, mm, m/s, kN, N*m, kPa, l, rad/s, ms.
std::string_view default_report_unit(Quantity q);

/// A named unit: what it measures and its size in SI (value_si = value * factor).
struct Unit {
  Quantity quantity = Quantity::dimensionless;
  double factor = 1;
};
/// By name: s ms us, m mm cm, m/s mm/ms mm/s km/h, g m/s^2 (m/s2, m/s²) mm/ms^2 mm/s^2, N kN daN,
/// Nm (N*m, N.m, N·m) kNm kNmm (kN*mm) Nmm (N*mm), Pa kPa MPa GPa bar, m^3 mm^3 l (L) ml,
/// rad/s rad/ms deg/s, kg t (not g: "g" is gravity), kg/s kg/ms, K, and "1" / "-" / "" dimensionless.
/// Unknown -> std::invalid_argument naming it.
Unit parse_unit(std::string_view name);

/// Standard gravity (m/s²), the g of accelerations in g (ISO 6487 / SAE J211).
inline constexpr double kStandardGravity = 9.80665;

/// The deck units of an hbm run: metres, seconds and kilograms per deck unit.
struct RunUnits {
  double length = 1e-3, time = 1e-3, mass = 1.0;  ///< mm, ms, kg: force kN, stress GPa
  /// SI size of one deck unit of the quantity (e.g. acceleration length/time²).
  double factor(Quantity q) const;
};
/// From names: length m/mm/cm, time s/ms/us, mass kg/t/g (g here is the gram); else invalid_argument.
RunUnits run_units(std::string_view length, std::string_view time, std::string_view mass);

}  // namespace hbm::post
