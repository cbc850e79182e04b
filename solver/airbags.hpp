#pragma once
// Control-volume airbags at run time (docs/theory/airbags.md): per cycle the
// enclosed volume of each bag's closed surface (divergence theorem, fixed
// segment order), an explicit update of gas mass and internal energy (inflator
// enthalpy in, vent and leakage enthalpy out, trapezoidal p dV work), the
// ideal-gas pressure p = (gamma - 1) E / V, and the gauge pressure p - PE as
// nodal forces on the segments along their outward normals. No allocation per cycle.

#include <cstddef>
#include <vector>

#include "solver/model.hpp"

namespace hbm {

/// The state of one bag at the current time (deck units).
struct AirbagState {
  double volume = 0.0, pressure = 0.0, temperature = 0.0, gas_mass = 0.0, density = 0.0;
  double energy = 0.0;        ///< internal energy of the gas, m cv T
  double inflow = 0.0;        ///< inflator mass flow rate of the last step
  double outflow = 0.0;       ///< vent + leakage (+ LOU/LCEFR) mass flow rate of the last step
  double fabric_leak = 0.0;   ///< the part of `outflow` through the *MAT_FABRIC porosity (WN OPT 1)
  double mass_leaked = 0.0;   ///< fabric porosity mass out since t = 0 (included in mass_out)
  double porous_area = 0.0;   ///< current area of the porous fabric segments
  double mass_in = 0.0, mass_out = 0.0;          ///< accumulated since t = 0
  double enthalpy_in = 0.0, enthalpy_out = 0.0;  ///< accumulated since t = 0
  double gas_work = 0.0;      ///< work done by the gas on the fabric, int p dV (trapezoidal)
  double area = 0.0;          ///< surface area
  bool vents_open = false;
};

class Airbags {
 public:
  /// Checks the gas data and takes the initial state (ambient gas in V0) on x0.
  /// Throws std::invalid_argument naming the keyword and line for a bag with no volume.
  void setup(const Model& model, const double* x0);
  /// Advances every bag by dt to time t on configuration x (dt = 0: only the
  /// geometry and the forces) and adds the gauge pressure forces to fext.
  void update(double t, double dt, const double* x, double* fext);

  bool empty() const { return bags_.empty(); }
  std::size_t size() const { return bags_.size(); }
  const AirbagState& state(std::size_t i) const { return bags_[i].s; }
  const Airbag& definition(std::size_t i) const { return *bags_[i].def; }
  std::vector<int> ids() const;
  /// Sum over the bags of the gas work and the enthalpy balance (for the energy check).
  double gas_work() const;

 private:
  /// The gas per unit mass: cv(T) = c0 + c1 T (c1 = 0: constant CV; CV = 0: (A - GASC + B T)/MW),
  /// cp = cv + r; energy e(T) = c0 T + c1 T^2 / 2 (zero at T = 0), enthalpy h = e + r T.
  struct Gas {
    double c0 = 0.0, c1 = 0.0, r = 0.0;
    double cv(double t) const { return c0 + c1 * t; }
    double gamma(double t) const { return 1.0 + r / cv(t); }
    double e(double t) const { return (c0 + 0.5 * c1 * t) * t; }
    double h(double t) const { return e(t) + r * t; }
  };
  struct Bag {
    const Airbag* def = nullptr;
    Gas gas;
    AirbagState s;
    std::vector<double> porous_area;  ///< per porous group (Airbag::porous), start of the step
    std::vector<double> porous_next;  ///< the same on the new geometry (scratch, no allocation per cycle)
  };
  /// Mass flow rate out (vents, fabric leakage, LOU/LCEFR) from the state at the start of
  /// the step at time t0; `fabric` receives the *MAT_FABRIC porosity part of it.
  double outflow_rate(const Bag& b, double t0, double& fabric) const;
  std::vector<Bag> bags_;
  const Model* model_ = nullptr;
};

}  // namespace hbm
