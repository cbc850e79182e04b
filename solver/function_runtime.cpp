// FunctionRuntime: sensors and curve functions once per cycle (solver/function_runtime.hpp).

#include "solver/function_runtime.hpp"

#include <fmt/format.h>

#include <cmath>

#include "contact/contact.hpp"
#include "elements/structural_block.hpp"
#include "solver/joints.hpp"
#include "solver/simulation.hpp"

namespace hbm {

void FunctionRuntime::setup(const Model& m, const std::vector<const StructuralBlock*>& discrete_blocks) {
  model_ = &m;
  const ModelFunctions& mf = m.functions;
  cf_states_.clear(), fn_states_.clear();
  for (const CurveFunction& cf : mf.curve_functions) cf_states_.push_back(fn::make_state(cf.program));
  tabulated_.assign(mf.functions.size(), Curve{});
  for (std::size_t i = 0; i < mf.functions.size(); ++i) {
    const Function& f = mf.functions[i];
    fn_states_.push_back(f.kind == Function::Kind::code ? fn::make_state(f.program) : fn::ProgramState{});
    if (f.kind == Function::Kind::tabulated) tabulated_[i].x = f.x, tabulated_[i].y = f.y;
  }
  cf_values_.assign(mf.curve_functions.size(), 0.0);
  sensors_.assign(mf.sensors.size(), 0.0);
  curve_to_cf_.assign(m.curves.size(), -1);
  for (std::size_t i = 0; i < mf.curve_functions.size(); ++i)
    if (mf.curve_functions[i].curve_index >= 0) curve_to_cf_[mf.curve_functions[i].curve_index] = static_cast<int>(i);
  discrete_at_.assign(m.discretes.size(), {nullptr, -1});
  for (const StructuralBlock* b : discrete_blocks)
    for (int e = 0; e < b->size(); ++e) discrete_at_[b->element_index[e]] = {b, e};
  for (const Sensor& s : mf.sensors)
    if (s.kind == Sensor::Kind::element && s.value == Sensor::Value::force && !discrete_at_[s.element].first)
      throw SetupError(fmt::format("{}: *SENSOR_DEFINE_ELEMENT {}: the discrete element has no force (it is not "
                                   "computed: rigid or not built)",
                                   m.where(s.loc), s.id));
  switches_.setup(mf.switches);
  ctx_.curve = &FunctionRuntime::curve_cb;
  ctx_.curve_user = this;
  ctx_.call = &FunctionRuntime::call_cb;
  ctx_.call_user = this;
}

const double* FunctionRuntime::value_slot(int model_curve) const {
  if (model_curve < 0 || static_cast<std::size_t>(model_curve) >= curve_to_cf_.size()) return nullptr;
  const int k = curve_to_cf_[model_curve];
  return k < 0 ? nullptr : &cf_values_[k];
}

double FunctionRuntime::curve_cb(const void* user, int index, double x) {
  const auto* self = static_cast<const FunctionRuntime*>(user);
  const int k = self->curve_to_cf_[index];
  return k >= 0 ? self->cf_values_[k] : self->model_->curves[index](x);
}

double FunctionRuntime::call_cb(const void* user, int index, const double* args, int n) {
  auto* self = const_cast<FunctionRuntime*>(static_cast<const FunctionRuntime*>(user));
  const Function& f = self->model_->functions.functions[index];
  if (f.kind == Function::Kind::tabulated) return self->tabulated_[index](n > 0 ? args[0] : 0.0);
  return fn::evaluate(f.program, f.link, self->fn_states_[index], self->ctx_,
                      std::span<const double>(args, static_cast<std::size_t>(n)));
}

namespace {

double norm3(const double* p) { return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); }

/// |p1 - p2| of two 3-vectors of the array (node2 < 0: |p1|).
double difference(const double* a, int n1, int n2) {
  const double* p = a + 3 * static_cast<std::size_t>(n1);
  if (n2 < 0) return norm3(p);
  const double* q = a + 3 * static_cast<std::size_t>(n2);
  const double d[3] = {p[0] - q[0], p[1] - q[1], p[2] - q[2]};
  return norm3(d);
}

}  // namespace

// Sensor values (solver/model_functions.hpp Sensor): node COORD |x1 - x2|, VEL,
// ACC; DISC-ELE DLEN = current length - initial length, FORCE = axial force;
// CONTACT / JOINT resultant component or magnitude; function sensors call their function.
double FunctionRuntime::sensor_value(const Sensor& s, const FunctionInputs& in) const {
  switch (s.kind) {
    case Sensor::Kind::node:
      switch (s.value) {
        case Sensor::Value::coord: return difference(in.x, s.node1, s.node2);
        case Sensor::Value::vel: return difference(in.v, s.node1, s.node2);
        case Sensor::Value::acc: return in.a ? difference(in.a, s.node1, s.node2) : 0.0;
        default: return 0.0;
      }
    case Sensor::Kind::element: {
      const auto& n = model_->discretes.nodes[s.element];
      if (s.value == Sensor::Value::dlen) {
        if (n[1] < 0) return 0.0;  // grounded: no second node
        return difference(in.x, n[0], n[1]) - difference(in.x0, n[0], n[1]);
      }
      const auto [b, e] = discrete_at_[s.element];
      return b->output_value(e);
    }
    case Sensor::Kind::force: {
      const std::vector<double>* f = s.target == Sensor::Target::contact ? &in.contacts->slave_force()
                                                                          : &in.joints->force();
      const double* p = f->data() + 3 * static_cast<std::size_t>(s.target_index);
      return s.component < 3 ? p[s.component] : norm3(p);
    }
    case Sensor::Kind::function: {
      double args[16];
      const std::size_t n = std::min<std::size_t>(s.arguments.size(), 16);
      for (std::size_t i = 0; i < n; ++i) args[i] = sensors_[s.arguments[i]];
      return call_cb(this, s.function, args, static_cast<int>(n));
    }
  }
  return 0.0;
}

void FunctionRuntime::update(const FunctionInputs& in) {
  const ModelFunctions& mf = model_->functions;
  ctx_.time = in.time;
  ctx_.x = in.x, ctx_.x0 = in.x0, ctx_.v = in.v, ctx_.a = in.a;
  for (int k : mf.sensor_order) sensors_[k] = sensor_value(mf.sensors[k], in);
  ctx_.sensors = sensors_;
  for (int k : mf.curve_function_order) {
    const CurveFunction& cf = mf.curve_functions[k];
    cf_values_[k] = cf.sfo * (fn::evaluate(cf.program, cf.link, cf_states_[k], ctx_) + cf.offo);
  }
  for (std::size_t k = 0; k < mf.curve_functions.size(); ++k)
    fn::commit(mf.curve_functions[k].program, cf_states_[k], in.time);
  for (std::size_t k = 0; k < mf.functions.size(); ++k)
    if (mf.functions[k].kind == Function::Kind::code) fn::commit(mf.functions[k].program, fn_states_[k], in.time);
  switches_.update(in.time, sensors_);
}

}  // namespace hbm
