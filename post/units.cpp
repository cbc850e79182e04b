#include "post/units.hpp"

#include <fmt/format.h>

#include <array>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace hbm::post {

std::string_view si_unit(Quantity q) {
  switch (q) {
    case Quantity::time:
      return "s";
    case Quantity::length:
      return "m";
    case Quantity::velocity:
      return "m/s";
    case Quantity::acceleration:
      return "m/s^2";
    case Quantity::force:
      return "N";
    case Quantity::moment:
      return "N*m";
    case Quantity::pressure:
      return "Pa";
    case Quantity::volume:
      return "m^3";
    case Quantity::angular_velocity:
      return "rad/s";
    case Quantity::mass:
      return "kg";
    case Quantity::mass_flow:
      return "kg/s";
    case Quantity::temperature:
      return "K";
    case Quantity::dimensionless:
      return "1";
  }
  return "1";
}

std::string_view default_report_unit(Quantity q) {
  switch (q) {
    case Quantity::time:
      return "ms";
    case Quantity::length:
      return "mm";
    case Quantity::acceleration:
      return "g";
    case Quantity::force:
      return "kN";
    case Quantity::pressure:
      return "kPa";
    case Quantity::volume:
      return "l";
    default:
      return si_unit(q);
  }
}

Unit parse_unit(std::string_view name) {
  using Q = Quantity;
  constexpr double g0 = kStandardGravity, deg = std::numbers::pi / 180;
  static const std::pair<std::string_view, Unit> kUnits[] = {
      {"s", {Q::time, 1}},
      {"ms", {Q::time, 1e-3}},
      {"us", {Q::time, 1e-6}},
      {"m", {Q::length, 1}},
      {"mm", {Q::length, 1e-3}},
      {"cm", {Q::length, 1e-2}},
      {"m/s", {Q::velocity, 1}},
      {"mm/ms", {Q::velocity, 1}},
      {"mm/s", {Q::velocity, 1e-3}},
      {"km/h", {Q::velocity, 1 / 3.6}},
      {"g", {Q::acceleration, g0}},
      {"m/s^2", {Q::acceleration, 1}},
      {"m/s2", {Q::acceleration, 1}},
      {"m/s²", {Q::acceleration, 1}},
      {"mm/ms^2", {Q::acceleration, 1e3}},
      {"mm/ms2", {Q::acceleration, 1e3}},
      {"mm/s^2", {Q::acceleration, 1e-3}},
      {"N", {Q::force, 1}},
      {"kN", {Q::force, 1e3}},
      {"daN", {Q::force, 10}},
      {"Nm", {Q::moment, 1}},
      {"N*m", {Q::moment, 1}},
      {"N.m", {Q::moment, 1}},
      {"N·m", {Q::moment, 1}},
      {"kNm", {Q::moment, 1e3}},
      {"kN*m", {Q::moment, 1e3}},
      {"kNmm", {Q::moment, 1}},
      {"kN*mm", {Q::moment, 1}},
      {"Nmm", {Q::moment, 1e-3}},
      {"N*mm", {Q::moment, 1e-3}},
      {"Pa", {Q::pressure, 1}},
      {"kPa", {Q::pressure, 1e3}},
      {"MPa", {Q::pressure, 1e6}},
      {"GPa", {Q::pressure, 1e9}},
      {"bar", {Q::pressure, 1e5}},
      {"m^3", {Q::volume, 1}},
      {"mm^3", {Q::volume, 1e-9}},
      {"l", {Q::volume, 1e-3}},
      {"L", {Q::volume, 1e-3}},
      {"ml", {Q::volume, 1e-6}},
      {"rad/s", {Q::angular_velocity, 1}},
      {"rad/ms", {Q::angular_velocity, 1e3}},
      {"deg/s", {Q::angular_velocity, deg}},
      {"kg", {Q::mass, 1}},
      {"t", {Q::mass, 1e3}},
      {"kg/s", {Q::mass_flow, 1}},
      {"kg/ms", {Q::mass_flow, 1e3}},
      {"K", {Q::temperature, 1}},
      {"1", {Q::dimensionless, 1}},
      {"-", {Q::dimensionless, 1}},
      {"", {Q::dimensionless, 1}},
      {"%", {Q::dimensionless, 1e-2}},
  };
  for (const auto& [n, u] : kUnits)
    if (n == name) return u;
  throw std::invalid_argument(fmt::format("unknown unit '{}'", name));
}

double RunUnits::factor(Quantity q) const {
  const double force = mass * length / (time * time);
  switch (q) {
    case Quantity::time:
      return time;
    case Quantity::length:
      return length;
    case Quantity::velocity:
      return length / time;
    case Quantity::acceleration:
      return length / (time * time);
    case Quantity::force:
      return force;
    case Quantity::moment:
      return force * length;
    case Quantity::pressure:
      return force / (length * length);
    case Quantity::volume:
      return length * length * length;
    case Quantity::angular_velocity:
      return 1 / time;
    case Quantity::mass:
      return mass;
    case Quantity::mass_flow:
      return mass / time;
    case Quantity::temperature:
    case Quantity::dimensionless:
      return 1;
  }
  return 1;
}

RunUnits run_units(std::string_view length, std::string_view time, std::string_view mass) {
  RunUnits u;
  if (length == "m")
    u.length = 1;
  else if (length == "mm")
    u.length = 1e-3;
  else if (length == "cm")
    u.length = 1e-2;
  else
    throw std::invalid_argument(fmt::format("units.length: unknown '{}' (m, mm, cm)", length));
  if (time == "s")
    u.time = 1;
  else if (time == "ms")
    u.time = 1e-3;
  else if (time == "us")
    u.time = 1e-6;
  else
    throw std::invalid_argument(fmt::format("units.time: unknown '{}' (s, ms, us)", time));
  if (mass == "kg")
    u.mass = 1;
  else if (mass == "t")
    u.mass = 1e3;
  else if (mass == "g")
    u.mass = 1e-3;
  else
    throw std::invalid_argument(fmt::format("units.mass: unknown '{}' (kg, t, g)", mass));
  return u;
}

}  // namespace hbm::post
