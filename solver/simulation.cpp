#include "solver/simulation.hpp"

#include "elements/muscle_line.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "solver/block_factory.hpp"
#include "solver/cross_sections.hpp"
#include "solver/structural_factory.hpp"

namespace hbm {

namespace {
constexpr std::size_t kNodeBlock = 1024;  // nodes per deterministic reduction slot
// Below these sizes a cycle is a few microseconds and thread start-up and
// barriers would cost more than they save; results do not depend on it.
constexpr long kParallelElements = 2048;
constexpr std::size_t kParallelNodes = 4 * kNodeBlock;
}  // namespace

Simulation::Simulation(const Model& model) : model_(model) {
  const std::size_t n = model.num_nodes();
  x0_ = model.coordinates;
  x_ = x0_;
  v_.assign(3 * n, 0.0);
  f_.assign(3 * n, 0.0);
  fext_.assign(3 * n, 0.0);
  build_blocks();
  compute_masses();
  free_surface_steps();
  apply_mass_scaling();
  interp_.setup(model, mass_, inertia_.empty() ? nullptr : inertia_.data());  // *CONSTRAINED_INTERPOLATION: checks; dependent masses to independent nodes (a rigid body's nodes pass it on below)
  // Slaved nodes hand their mass to their rigid body (before the body loads see the nodal masses).
  rigid_.setup(model, x0_, mass_, inertia_.empty() ? nullptr : inertia_.data());
  interp_.check_carried(model, mass_, rigid_.node_mask());  // independent nodes that take load: mass, held, or on a rigid body
  notes_.insert(notes_.end(), interp_.notes().begin(), interp_.notes().end());
  constraints_.setup(model, n);
  structural_steps();
  { const auto s = smallest_steps(1); joints_.setup(model, rigid_, x0_, mass_, s.empty() ? 1e300 : s[0].dt); }  // joints: penalty from masses and element step
  // Masses that body loads act on: every node's mass for a load on all parts,
  // else the element masses (with mass scaling) of the listed parts.
  loads_.setup(model, [this](const std::vector<int>& parts) {
    std::vector<double> own;
    if (!parts.empty()) {
      own.assign(num_nodes(), 0.0);
      auto listed = [&](int part) { return std::find(parts.begin(), parts.end(), part) != parts.end(); };
      for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
        const auto& b = blocks_[bi];
        if (!listed(b->part_index)) continue;
        const std::vector<double>& vol = volumes_[bi];
        const int nn = b->nodes_per_elem();
        for (int e = 0; e < b->size(); ++e) {
          const double me = b->density() * vol[e] * (b->mass_scale.empty() ? 1.0 : b->mass_scale[e]) / nn;
          for (int a = 0; a < nn; ++a) own[b->conn[e * nn + a]] += me;
        }
      }
      for (const auto& b : structural_)
        if (listed(b->part_index)) b->add_mass(x0_.data(), own.data(), nullptr);
    }
    const std::vector<double>& m = parts.empty() ? mass_ : own;
    NodeMasses out;
    for (std::size_t i = 0; i < m.size(); ++i)
      if (m[i] > 0.0) out.emplace_back(static_cast<int>(i), m[i]);
    return out;
  });
  // Contact: surfaces and stiffnesses from the final masses; rho c^2 per solid
  // element for laws whose card gives no E, PR or K.
  if (!model.contacts.empty()) {
    std::vector<double> wave(model.solids.size(), 0.0);
    for (const auto& b : blocks_)
      for (int e = 0; e < b->size(); ++e) wave[b->element_index[e]] = b->initial_wave_modulus();
    try {
      contacts_.setup(model, x0_.data(), mass_, wave, inertia_.empty() ? nullptr : inertia_.data());
    } catch (const std::invalid_argument& e) {
      throw SetupError(e.what());
    }
    // Segments of eroded elements leave the contact.
    std::vector<const std::uint8_t*> solid_del(model.solids.size(), nullptr), shell_del(model.shells.size(), nullptr);
    for (const auto& b : blocks_)
      for (int e = 0; e < b->size(); ++e) solid_del[b->element_index[e]] = &b->deleted[e];
    for (const auto& b : structural_)
      if (b->kind == StructuralKind::shell || b->kind == StructuralKind::shell_tri || b->kind == StructuralKind::membrane)
        for (int e = 0; e < b->size(); ++e) shell_del[b->element_index[e]] = &b->deleted[e];
    contacts_.watch_erosion(solid_del, shell_del);
  }
  // Damping coefficients per node and direction; the nodes of each part-wise
  // entry (solid and structural elements of its parts), sorted, once.
  if (!model.damping.empty()) damping_coef_.assign(3 * n, 0.0);
  for (const MassDamping& d : model.damping) {
    std::vector<int> nodes;
    auto add = [&](const ElementBlock& b) {
      if (std::find(d.parts.begin(), d.parts.end(), b.part_index) != d.parts.end())
        nodes.insert(nodes.end(), b.conn.begin(), b.conn.end());
    };
    if (!d.parts.empty()) {
      for (const auto& b : blocks_) add(*b);
      for (const auto& b : structural_) add(*b);
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    }
    damping_nodes_.push_back(std::move(nodes));
  }
  apply_initial_velocities();

  std::vector<ElementBlock*> raw;
  for (auto& b : blocks_) raw.push_back(b.get());
  for (auto& b : structural_) raw.push_back(b.get());
  schedule_ = make_chunk_schedule(raw, static_cast<int>(n), default_chunk_size(num_elements_));
  chunk_results_.resize(schedule_.chunks.size());
  // *DATABASE_CROSS_SECTION_*: the section elements and nodes (solver/cross_sections.hpp).
  {
    std::vector<const ElementBlock*> solid_raw, structural_raw;
    for (auto& b : blocks_) solid_raw.push_back(b.get());
    for (auto& b : structural_) structural_raw.push_back(b.get());
    try {
      sections_ = std::make_unique<CrossSections>(model, x0_.data(), solid_raw, structural_raw, n, !w_.empty());
    } catch (const std::invalid_argument& e) {
      throw SetupError(e.what());
    }
    sections_->attach(schedule_);
  }

  setup_devices();
  try {
    airbags_.setup(model, x0_.data());  // the control volumes' initial state (ambient gas in V0)
  } catch (const std::invalid_argument& e) {
    throw SetupError(e.what());
  }
  // f^0 and dt^{1/2} from an element pass at rest (dt = 0).
  update_devices();
  evaluate_forces(0.0);
  dt_first_ = dt_next_;
  notes_.insert(notes_.end(), contacts_.notes().begin(), contacts_.notes().end());
}

Simulation::~Simulation() = default;

void Simulation::build_blocks() {
  blocks_ = build_solid_blocks(model_, notes_);
  num_elements_ = static_cast<long>(model_.solids.size());
  initial_steps_.assign(model_.solids.size(), std::numeric_limits<double>::infinity());  // rigid elements keep inf
  std::vector<double> dt;
  volumes_.resize(blocks_.size());
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    auto& b = blocks_[bi];
    std::vector<double>& vol = volumes_[bi];
    b->initialize(x0_.data(), vol);
    for (int e = 0; e < b->size(); ++e)
      if (!(vol[e] > 0.0)) report_inverted(*b, e, true);
    b->initial_steps(x0_.data(), model_.control.q2, dt);
    for (int e = 0; e < b->size(); ++e) initial_steps_[b->element_index[e]] = dt[e];
  }
  structural_ = build_structural_blocks(model_, notes_);
  bool rotations = false;
  for (auto& b : structural_) {
    b->initialize(x0_.data());
    num_elements_ += b->size();
    rotations = rotations || b->rotational();
  }
  if (rotations) {
    w_.assign(3 * num_nodes(), 0.0);
    mom_.assign(3 * num_nodes(), 0.0);
    inertia_.assign(num_nodes(), 0.0);
  }
}

// Stable steps of the structural elements, which may depend on the final
// nodal masses (springs); a spring or damper on a node without mass cannot move.
void Simulation::structural_steps() {
  // A node slaved to a rigid body moves with the body's mass and inertia: its
  // effective mass at the node, 1/m' = 1/m + r^2/I_min, and I_min stand in
  // for the nodal values in the springs' and beams' steps.
  std::vector<double> m_eff = mass_, i_eff = inertia_;
  // A dependent node of *CONSTRAINED_INTERPOLATION moves with its independent nodes' mass.
  for (std::size_t i = 0; i < m_eff.size(); ++i)
    if (interp_.is_dependent(static_cast<int>(i))) m_eff[i] = interp_.effective_mass(static_cast<int>(i));
  for (std::size_t bi = 0; bi < rigid_.size(); ++bi) {
    const RigidBody& rb = rigid_.body(bi);
    double imin = 0.0;
    for (const double ik : rb.principal)
      if (ik > 0.0 && (imin == 0.0 || ik < imin)) imin = ik;
    for (std::size_t k = 0; k < rb.nodes.size(); ++k) {
      const double r2 = rb.local[3 * k] * rb.local[3 * k] + rb.local[3 * k + 1] * rb.local[3 * k + 1] +
                        rb.local[3 * k + 2] * rb.local[3 * k + 2];
      m_eff[rb.nodes[k]] = imin > 0.0 ? 1.0 / (1.0 / rb.mass + r2 / imin) : rb.mass;
      if (!i_eff.empty()) i_eff[rb.nodes[k]] = imin;
    }
  }
  structural_steps_.resize(structural_.size());
  for (std::size_t bi = 0; bi < structural_.size(); ++bi) {
    const auto& b = structural_[bi];
    for (int e = 0; e < b->size(); ++e)
      for (int a = 0; a < b->npe; ++a)
        if (!(m_eff[b->conn[e * b->npe + a]] > 0.0) &&
            constraints_.held(b->conn[e * b->npe + a]) != (kDofX | kDofY | kDofZ)) {  // all translations held
          const int node = b->conn[e * b->npe + a];
          const ElementRef r = element_ref(model_, *b, e);
          throw SetupError(fmt::format(
              "{}: {} {} (part {}): node {} has no mass (give it mass with *ELEMENT_MASS or attach it to elements)",
              model_.where(r.loc), r.keyword, r.id, model_.parts[b->part_index].id, model_.node_ids[node]));
        }
    b->initial_steps(x0_.data(), m_eff.data(), i_eff.empty() ? nullptr : i_eff.data(), structural_steps_[bi]);
  }
}

void Simulation::compute_masses() {
  mass_.assign(num_nodes(), 0.0);
  for (const auto& b : structural_) b->add_mass(x0_.data(), mass_.data(), inertia_.empty() ? nullptr : inertia_.data());
  for (const NodalMass& nm : model_.nodal_masses) mass_[nm.node] += nm.mass;
  for (const NodalInertia& ni : model_.nodal_inertias) {
    mass_[ni.node] += ni.mass;
    // Deformable nodes carry a scalar rotational inertia: the mean of the diagonal.
    if (!inertia_.empty()) inertia_[ni.node] += (ni.ixx + ni.iyy + ni.izz) / 3.0;
  }
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    const auto& b = blocks_[bi];
    const std::vector<double>& vol = volumes_[bi];
    const int nn = b->nodes_per_elem();
    for (int e = 0; e < b->size(); ++e) {
      const double me = b->density() * vol[e] / nn;
      for (int a = 0; a < nn; ++a) mass_[b->conn[e * nn + a]] += me;
    }
  }
}

// Hexahedra: the free-surface factor F_e of the step from the assembled nodal
// masses of every element kind (elements/hex8_step.hpp, docs/theory/solver.md),
// before mass scaling so that DT2MS sees the same element steps as the run.
void Simulation::free_surface_steps() {
  std::vector<double> dt;
  for (auto& b : blocks_) {
    b->set_step_scales(x0_.data(), mass_.data());
    if (b->step_scale.empty()) continue;
    b->initial_steps(x0_.data(), model_.control.q2, dt);
    for (int e = 0; e < b->size(); ++e) initial_steps_[b->element_index[e]] = dt[e];
  }
}

// *CONTROL_TIMESTEP DT2MS: elements whose step is below |DT2MS| get density
// scaled by (|DT2MS|/dt_e)^2 so that their step equals |DT2MS|; the added
// mass goes to their nodes in equal shares (LS-DYNA mass scaling, applied
// once at the start).
void Simulation::apply_mass_scaling() {
  const double target = std::abs(model_.control.dt2ms);
  if (target <= 0.0) return;
  std::map<int, double> per_part;
  for (std::size_t bi = 0; bi < blocks_.size(); ++bi) {
    auto& b = blocks_[bi];
    const std::vector<double>& vol = volumes_[bi];
    const int nn = b->nodes_per_elem();
    bool any = false;
    std::vector<double> scale(b->size(), 1.0);
    for (int e = 0; e < b->size(); ++e) {
      const double dte = initial_steps_[b->element_index[e]];
      if (dte >= target) continue;
      scale[e] = (target / dte) * (target / dte);
      const double added = b->density() * vol[e] * (scale[e] - 1.0);
      for (int a = 0; a < nn; ++a) mass_[b->conn[e * nn + a]] += added / nn;
      per_part[model_.parts[b->part_index].id] += added;
      added_mass_total_ += added;
      any = true;
    }
    if (any) b->mass_scale = std::move(scale);
  }
  added_mass_per_part_.assign(per_part.begin(), per_part.end());
}

void Simulation::apply_initial_velocities() {
  for (const InitialVelocity& iv : model_.initial_velocities) {
    for (int i = 0; i < 3; ++i) v_[3 * iv.node + i] = iv.v[i];
    if (!w_.empty() && inertia_[iv.node] > 0.0)  // nodes with rotational DOFs
      for (int i = 0; i < 3; ++i) w_[3 * iv.node + i] = iv.w[i];
  }
  rigid_.apply_initial_velocities(v_, w_.empty() ? nullptr : w_.data());
  update_kinetic_energy();
  energies_.initial = energies_.kinetic;
}

void Simulation::report_inverted(const ElementBlock& eb, int local, bool at_start) const {
  const int e = eb.element_index[local];
  const auto* solid = dynamic_cast<const SolidBlock*>(&eb);
  if (!solid) {  // a truss whose length or a shell whose area vanished
    const ElementRef r = element_ref(model_, static_cast<const StructuralBlock&>(eb), local);
    const std::string msg = fmt::format("{}: {} {} (part {}) has degenerated (zero length or area) at t = {:.6g} (cycle {})",
                                        model_.where(r.loc), r.keyword, r.id, model_.parts[eb.part_index].id, time_, cycle_);
    if (at_start) throw SetupError(msg);
    throw SolverError(msg);
  }
  const SolidBlock& block = *solid;
  const Part& part = model_.parts[block.part_index];
  const std::string msg =
      fmt::format("{}: *ELEMENT_SOLID {} (part {}) has {} volume {}", model_.where(model_.solids.loc[e]),
                  model_.solids.id[e], part.id, at_start ? "non-positive initial" : "negative",
                  at_start ? "" : fmt::format("at t = {:.6g} (cycle {})", time_, cycle_));
  if (at_start) throw SetupError(msg);
  throw SolverError(msg);
}

void Simulation::evaluate_forces(double dt_taken) {
  // External loads first, then element contributions in colour order.
  // fext is zero here: the nodal update clears it after use (and it starts zero).
  loads_.evaluate(time_, x_.data(), fext_.data());
  if (!airbags_.empty()) airbags_.update(time_, dt_taken, x_.data(), fext_.data());  // gas state to t, pressure loads
  const std::size_t n3 = f_.size();
  const double* fe = fext_.data();
  double* f = f_.data();
#pragma omp parallel for schedule(static) if (n3 >= 3 * kParallelNodes)
  for (std::size_t j = 0; j < n3; ++j) f[j] = fe[j];
  if (!mom_.empty()) std::fill(mom_.begin(), mom_.end(), 0.0);
  const NodeArrays nodes{x_.data(), v_.data(), x0_.data(), f_.data(), w_.empty() ? nullptr : w_.data(),
                         mom_.empty() ? nullptr : mom_.data()};
  StepContext ctx;
  ctx.dt = dt_taken;
  ctx.time = time_;
  ctx.q1 = model_.control.q1;
  ctx.q2 = model_.control.q2;
  for (auto& r : chunk_results_) r = ChunkResult{};
  const bool capture = capture_sections_ && !sections_->empty();
  // Static split of each colour's (ascending) chunk list: a thread works on
  // the same region of the mesh in every colour and, with node numbering that
  // follows element numbering, on the nodes it moved in the nodal update, so
  // x, v and f stay in its own cache (dynamic scheduling cost 20-30 ns per
  // element-cycle in cross-core traffic at 10k elements).
#pragma omp parallel if (num_elements_ >= kParallelElements)
  {
    // Pre-passes of the blocks that need one (ELFORM 13 nodal volumes, see
    // SolidBlock::prepass): each phase over fixed ranges that write only their
    // own slots, so the result does not depend on the thread count.
    for (const auto& b : blocks_)
      for (int ph = 0; ph < b->prepass_phases(); ++ph) {
        const int n = b->prepass_size(ph);
        constexpr int kRange = 1024;
#pragma omp for schedule(static)
        for (int k = 0; k < n; k += kRange) b->prepass(ph, k, std::min(n, k + kRange), nodes);
      }
    for (const auto& color : schedule_.colors) {
#pragma omp for schedule(static)
      for (std::size_t k = 0; k < color.size(); ++k) {
        if (capture && sections_->in_chunk(color[k])) continue;
        const Chunk& c = schedule_.chunks[color[k]];
        c.block->compute(c.begin, c.end, ctx, nodes, chunk_results_[color[k]]);
      }
      // Chunks with section elements at capture cycles: within their colour, so every
      // node still receives its contributions in the same order.
      if (capture) {
#pragma omp single
        for (std::size_t k = 0; k < color.size(); ++k)
          if (sections_->in_chunk(color[k]))
            sections_->compute_chunk(color[k], schedule_.chunks[color[k]], ctx, nodes, chunk_results_[color[k]]);
      }
    }
  }
  if (capture) sections_->update(time_, x_.data());
  double dt_min = 1e300;
  for (std::size_t k = 0; k < chunk_results_.size(); ++k) {
    const ChunkResult& r = chunk_results_[k];
    if (r.inverted_element >= 0) report_inverted(*schedule_.chunks[k].block, r.inverted_element, false);
    energies_.internal += r.internal_energy;
    energies_.hourglass += r.hourglass_energy;
    energies_.eroded += r.eroded_energy;
    energies_.internal -= r.eroded_energy;
    work_booked_ += r.device_work;  // SBPRTY 9: the work of a shortened spring's force over its shortening
    dt_min = std::min(dt_min, r.dt_min);
  }
  choose_next_dt(dt_min);  // before contact: SOFT = 1 takes its stiffness from the step about to be taken
  energies_.internal += joints_.add_forces(time_, x_.data(), v_.data(), f_.data(), rigid_);  // joints: penalty forces and moments
  if (!actuators_.empty()) work_booked_ += actuators_.apply(time_, rigid_);  // torque actuators: moments for the same update; external work
  if (!contacts_.empty()) {  // contact forces after the element forces, in a fixed order (contact/contact.cpp)
    contacts_.evaluate(time_, dt_taken, dt_next_, x_.data(), v_.data(), f_.data(), w_.empty() ? nullptr : w_.data(),
                       mom_.empty() ? nullptr : mom_.data());
    energies_.contact = contacts_.energy();
  }
  interp_.distribute(x_.data(), f_.data(), mom_.empty() ? nullptr : mom_.data(), fext_.data());  // RBE3: dependent nodes' loads to their independent nodes
}

void Simulation::choose_next_dt(double dt_elements) {
  const Control& c = model_.control;
  dt_elements = std::min(dt_elements, joints_.stable_step());  // joints' stable step (docs/theory/joints.md)
  double dt = c.tssfac * dt_elements;
  if (cycle_ == 0 && c.dt_init > 0.0) dt = std::min(dt, c.dt_init);
  // Nothing limits the step (rigid bodies only): DTINIT throughout.
  if (!(dt < 1e299) && c.dt_init > 0.0) dt = c.dt_init;
  if (c.lctm_curve >= 0) dt = std::min(dt, model_.curves[c.lctm_curve](time_));
  if (!(dt < 1e299)) dt = c.end_time > 0.0 ? c.end_time / 100.0 : 1.0;  // no elements: a nominal step
  if (cycle_ > 0 && c.dt_min > 0.0 && dt < c.dt_min * dt_first_ && time_ < c.end_time)
    throw SolverError(fmt::format("time step {:.4g} fell below DTMIN*dt0 = {:.4g} at t = {:.6g} (cycle {})", dt,
                                  c.dt_min * dt_first_, time_, cycle_));
  dt_prev_ = dt_next_;
  dt_next_ = dt;
}

void Simulation::step() {
  const double dt = dt_next_;
  const double dtc = cycle_ == 0 ? 0.5 * dt : 0.5 * (dt_prev_ + dt);
  const std::size_t n = num_nodes();
  const bool damped = !damping_coef_.empty();
  if (damped) {
    std::fill(damping_coef_.begin(), damping_coef_.end(), 0.0);
    for (std::size_t q = 0; q < model_.damping.size(); ++q) {
      const MassDamping& d = model_.damping[q];
      const double coef = d.curve_index >= 0 ? d.value * model_.curves[d.curve_index](time_) : d.value;
      if (d.parts.empty()) {
        for (std::size_t i = 0; i < n; ++i)
          for (int k = 0; k < 3; ++k) damping_coef_[3 * i + k] += coef * d.scale[k];
      } else {
        for (const int node : damping_nodes_[q])
          for (int k = 0; k < 3; ++k) damping_coef_[3 * node + k] = std::max(damping_coef_[3 * node + k], coef * d.scale[k]);
      }
    }
  }

  // Accelerations, velocities and positions; per-slot energy sums keep the
  // reduction order fixed for any thread count.
  const std::size_t slots = (n + kNodeBlock - 1) / kNodeBlock;
  work_slot_.resize(slots);
  damp_slot_.resize(slots);
  accel_.resize(3 * n);
  double* accel = accel_.data();
  double* work_slot = work_slot_.data();
  double* damp_slot = damp_slot_.data();
  const std::uint8_t* held = constraints_.held_mask();
  const std::uint8_t* slaved = rigid_.node_mask();  // moved by their rigid body below
#pragma omp parallel for schedule(static) if (n >= kParallelNodes)
  for (std::size_t s = 0; s < slots; ++s) {
    double w = 0.0, dmp = 0.0;
    const std::size_t end = std::min(n, (s + 1) * kNodeBlock);
    for (std::size_t i = s * kNodeBlock; i < end; ++i) {
      if (slaved && slaved[i]) continue;
      const double m = mass_[i];
      const unsigned h = held ? held[i] : 0u;
      for (int k = 0; k < 3; ++k) {
        const std::size_t j = 3 * i + k;
        const double vold = v_[j];
        const double fd = damped ? -damping_coef_[j] * m * vold : 0.0;
        const double a = m > 0.0 ? (f_[j] + fd) / m : 0.0;
        const double vnew = vold + dtc * a;
        // Work of f^n over the centred interval [t^{n-1/2}, t^{n+1/2}]; a
        // constrained DOF's load is booked (and cleared) by constraints_.apply
        // with the motion it makes (none for an SPC).
        const double dx = 0.5 * (dt_prev_ * vold + dt * vnew);
        if (!(h & (1u << k))) {
          w += fext_[j] * dx;
          fext_[j] = 0.0;  // ready for the next evaluate_forces
        }
        dmp -= fd * dx;
        accel[j] = a;
        v_[j] = vnew;
        x_[j] += dt * vnew;
      }
    }
    work_slot[s] = w;
    damp_slot[s] = dmp;
  }
  // Rotational DOFs: w^{n+1/2} = w^{n-1/2} + dt^n M^n / I (scalar lumped inertia).
  if (!w_.empty())
    for (std::size_t i = 0; i < n; ++i) {
      const double I = inertia_[i];
      if (!(I > 0.0)) continue;
      for (int k = 0; k < 3; ++k) w_[3 * i + k] += dtc * mom_[3 * i + k] / I;
    }
  // Rigid bodies: Newton-Euler from the forces on their nodes; they set their nodes' x and v.
  if (!rigid_.empty()) {
    const double dmp0 = rigid_.damping_work();
    work_booked_ += rigid_.update(time_, dtc, cycle_ == 0 ? 0.0 : dt_prev_, dt, f_.data(), mom_.empty() ? nullptr : mom_.data(),
                                  fext_.data(), x_.data(), v_.data(), w_.empty() ? nullptr : w_.data(), mass_.data(),
                                  inertia_.empty() ? nullptr : inertia_.data());
    energies_.damping += rigid_.damping_work() - dmp0;
  }
  if (!w_.empty()) constraints_.hold_rotations(w_.data());
  work_booked_ += std::accumulate(work_slot_.begin(), work_slot_.end(), 0.0);
  energies_.damping += std::accumulate(damp_slot_.begin(), damp_slot_.end(), 0.0);
  work_booked_ +=
      constraints_.apply(time_, dtc, cycle_ == 0 ? 0.0 : dt_prev_, dt, x0_.data(), mass_.data(), accel, x_.data(), v_.data(),
                         fext_.data());
  energies_.external_work = work_booked_;
  interp_.follow(dt, x_.data(), v_.data(), w_.empty() ? nullptr : w_.data());  // dependent nodes follow their independent nodes (after constraints: prescribed ones count)

  time_ += dt;
  ++cycle_;
  update_devices();
  evaluate_forces(dt);
}

// What runs once per cycle besides the elements: the sensors and curve functions (muscles whose
// activation is a curve function read its slot), the posture controllers, the torque actuators and
// the seat-belt devices.
void Simulation::setup_devices() {
  std::vector<const StructuralBlock*> discrete;
  for (const auto& b : structural_)
    if (b->kind == StructuralKind::discrete) discrete.push_back(b.get());
  functions_.setup(model_, discrete);
  for (auto& b : structural_)
    if (auto* m = dynamic_cast<MuscleBlock*>(b.get()))
      if (const int k = m->law().activation_function_curve(); k >= 0) m->bind_activation(functions_.value_slot(k));
  controllers_.setup(model_, rigid_, structural_);  // a driven muscle's activation is its controller's (overrides the above)
  actuators_.setup(model_, rigid_);
  std::vector<const ElementBlock*> solids;
  for (const auto& b : blocks_) solids.push_back(b.get());
  belts_.setup(model_, structural_, solids, rigid_.node_mask(), mass_.data());
  belts_.bind_switches(&functions_.switches());  // the retractors' load limiters (LCFL)
}

// At t^{n+1}, before the element pass: x^{n+1}, v^{n+1/2}, a^n; contact and
// joint forces of t^n (they are computed after the elements).
void Simulation::update_devices() {
  if (!functions_.empty())
    functions_.update({time_, x_.data(), x0_.data(), v_.data(), accel_.empty() ? nullptr : accel_.data(), &contacts_, &joints_});
  if (!controllers_.empty()) controllers_.update(time_, x_.data());  // the rigid bodies' rotations R^{n+1}
  if (!belts_.empty())  // sliprings, retractors: the belts' unstretched lengths for this element pass
    belts_.update(time_, dt_next_, x_.data(), v_.data(), accel_.empty() ? nullptr : accel_.data());
}

bool Simulation::finished() const {
  const Control& c = model_.control;
  if (c.end_cycle > 0 && cycle_ >= c.end_cycle) return true;
  return time_ >= c.end_time * (1.0 - 1e-12) || dt_next_ <= 0.0;
}

void Simulation::integer_time_kinematics(std::vector<double>& v, std::vector<double>& a) const {
  integer_time_kinematics_nodes(v, a);
  // Nodes of a rigid body have no mass of their own: they show the body's centre acceleration a^n
  // (the rotational part omega' x r + omega x (omega x r) is left out).
  for (std::size_t b = 0; b < rigid_.size(); ++b) {
    const RigidBody& rb = rigid_.body(b);
    if (rb.failed) continue;
    for (const int node : rb.nodes)
      for (int k = 0; k < 3; ++k) a[3 * static_cast<std::size_t>(node) + k] = rb.accel[k];
  }
  // Dependent nodes have no mass: they show their independent nodes' fitted motion.
  if (!interp_.empty()) {
    interp_.interpolate(v.data());
    interp_.interpolate(a.data());
  }
}

void Simulation::integer_time_kinematics_nodes(std::vector<double>& v, std::vector<double>& a) const {
  const std::size_t n = num_nodes();
  v.resize(3 * n);
  a.resize(3 * n);
  // v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}; a constrained direction shows its motion's
  // acceleration a^n (0 when fixed, the prescribed one otherwise: Constraints::apply).
  const double half = 0.5 * (cycle_ == 0 ? 0.0 : dt_prev_);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t held = constraints_.empty() ? 0 : constraints_.held(i);
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = 3 * i + k;
      const bool fixed = held & (1u << k);
      const double acc = fixed ? (accel_.empty() ? 0.0 : accel_[j]) : mass_[i] > 0.0 ? f_[j] / mass_[i] : 0.0;
      a[j] = acc;
      v[j] = v_[j] + half * acc;
    }
  }
}

// Kinetic energy in the product form (1/2) m v^{n+1/2} . v^{n+3/2} with
// v^{n+3/2} = v^{n+1/2} + dt^{n+1} a^{n+1}: with the trapezoidal internal
// energy this is the quantity central differences conserve exactly for a
// linear system, so high-frequency content does not show up as energy error.
void Simulation::update_kinetic_energy() {
  const std::size_t n = num_nodes();
  // After the last cycle there is no next step; assume it would repeat the last one.
  const double dt_after = dt_next_ > 0.0 ? dt_next_ : dt_prev_;
  const double dtc = cycle_ == 0 ? 0.5 * dt_after : 0.5 * (dt_prev_ + dt_after);
  double ke = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = mass_[i];
    if (m <= 0.0) continue;
    const std::uint8_t held = constraints_.empty() ? 0 : constraints_.held(i);
    for (int k = 0; k < 3; ++k) {
      const std::size_t j = 3 * i + k;
      const double vn = v_[j];
      const double vnext = held & (1u << k) ? vn : vn + dtc * f_[j] / m;
      ke += 0.5 * m * vn * vnext;
    }
  }
  for (std::size_t i = 0; i < inertia_.size(); ++i) {
    const double I = inertia_[i];
    if (!(I > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const double wn = w_[3 * i + k];
      ke += 0.5 * I * wn * (wn + dtc * mom_[3 * i + k] / I);
    }
  }
  if (!rigid_.empty()) ke += rigid_.kinetic_energy(time_, dtc, x_.data(), f_.data(), mom_.empty() ? nullptr : mom_.data());
  energies_.kinetic = ke;
  // The booked work of f^n reaches t^{n-1/2}; the kinetic energy above and the
  // internal energy are at t^n. The loads' work over the last half step
  // (f^n . dt/2 v^{n-1/2}, unconstrained DOFs) closes the gap, which would
  // otherwise be a first-order error of the energy balance.
  double pending = 0.0;
  const std::uint8_t* held = constraints_.held_mask();
  const double half = 0.5 * (cycle_ == 0 ? 0.0 : dt_prev_);
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned h = held ? held[i] : 0u;
    for (int k = 0; k < 3; ++k)
      if (!(h & (1u << k))) pending += fext_[3 * i + k] * half * v_[3 * i + k];
  }
  if (!rigid_.empty()) pending += rigid_.pending_work(time_, half);
  energies_.external_work = work_booked_ + pending;
}

double Simulation::total_mass() const {
  double m = std::accumulate(mass_.begin(), mass_.end(), 0.0);
  for (std::size_t b = 0; b < rigid_.size(); ++b) m += rigid_.body(b).mass;
  return m;
}

std::vector<ElementStep> Simulation::smallest_steps(std::size_t count) const {
  std::vector<int> order(initial_steps_.size());
  std::iota(order.begin(), order.end(), 0);
  const std::size_t solid_count = std::min(count, order.size());
  std::partial_sort(order.begin(), order.begin() + solid_count, order.end(),
                    [&](int a, int b) { return initial_steps_[a] < initial_steps_[b]; });
  std::vector<ElementStep> out;
  for (std::size_t i = 0; i < solid_count; ++i) {
    const int e = order[i];
    if (std::isinf(initial_steps_[e])) break;  // elements of rigid bodies have no step
    out.push_back({model_.solids.id[e], model_.parts[model_.solids.part_index[e]].id, initial_steps_[e]});
  }
  for (std::size_t bi = 0; bi < structural_.size(); ++bi) {
    const auto& b = structural_[bi];
    for (int e = 0; e < b->size(); ++e) {
      const ElementRef r = element_ref(model_, *b, e);
      out.push_back({r.id, model_.parts[b->part_index].id, structural_steps_[bi][e], r.keyword});
    }
  }
  std::sort(out.begin(), out.end(), [](const ElementStep& a, const ElementStep& b) { return a.dt < b.dt; });
  if (out.size() > count) out.resize(count);
  return out;
}

std::size_t Simulation::state_bytes() const {
  std::size_t b = (x0_.size() + x_.size() + v_.size() + f_.size() + fext_.size() + mass_.size() + damping_coef_.size()) *
                  sizeof(double);
  for (const auto& blk : blocks_) b += blk->bytes();
  for (const auto& blk : structural_) b += blk->bytes();
  b += (w_.size() + mom_.size() + inertia_.size()) * sizeof(double);
  return b;
}

}  // namespace hbm
