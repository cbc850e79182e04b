#pragma once
// External loads: body (base) accelerations, nodal point loads, segment pressure.

#include <functional>
#include <utility>
#include <vector>

#include "solver/model.hpp"

namespace hbm {

/// (node, mass) pairs: the share of nodal mass that belongs to some parts.
using NodeMasses = std::vector<std::pair<int, double>>;

class ExternalLoads {
 public:
  /// mass_of_parts(parts) gives the nodal masses of those parts' elements
  /// (all parts when the list is empty).
  void setup(const Model& model, const std::function<NodeMasses(const std::vector<int>&)>& mass_of_parts);

  /// Adds the external forces at time t on configuration x into fext (3N, zero on entry).
  void evaluate(double t, const double* x, double* fext) const;

  bool empty() const { return body_.empty() && point_.empty() && pressure_.empty(); }

 private:
  struct Body {
    int axis;
    const Curve* curve;
    double sf;
    NodeMasses nodes;
  };
  std::vector<Body> body_;
  std::vector<NodalLoad> point_;
  std::vector<PressureLoad> pressure_;
  const Model* model_ = nullptr;
};

/// Curve value scaled by sf; a missing curve (-1) means a constant sf.
inline double scaled_curve(const Model& m, int curve, double sf, double t) {
  return curve < 0 ? sf : sf * m.curves[static_cast<std::size_t>(curve)](t);
}

}  // namespace hbm
