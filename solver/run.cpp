#include "solver/run.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

#include "hbm/version.hpp"
#include "solver/block_factory.hpp"
#include "solver/element_output.hpp"
#include "solver/muscle_output.hpp"
#include "solver/output_schedule.hpp"
#include "solver/simulation.hpp"
#include "solver/cross_sections.hpp"
#include "solver/structural_factory.hpp"

namespace hbm {

namespace {

const char* element_type_name(SolidFormulation f) {
  return f == SolidFormulation::tet4 || f == SolidFormulation::tet4_nodal ? "tet4" : "hex8";
}

/// The elements of rigid parts (not computed, so in no element block): one
/// block per part and shape, with no fields (their nodes carry the motion).
void add_rigid_blocks(const Model& m, ResultMesh& mesh) {
  // Per rigid part: hex8, tet4, shell and beam blocks, filled in one pass over each element kind.
  std::map<int, std::array<ResultMesh::Block, 4>> parts;
  auto block = [&](int p, int kind) -> ResultMesh::Block* {
    if (!part_is_rigid(m, p)) return nullptr;
    auto [it, fresh] = parts.try_emplace(p);
    if (fresh) {
      static constexpr const char* kType[4] = {"hex8", "tet4", "quad4", "line2"};
      static constexpr const char* kName[4] = {"hex8", "tet4", "shell", "beam"};
      static constexpr int kNodes[4] = {8, 4, 4, 2};
      for (int k = 0; k < 4; ++k) {
        it->second[k].element_type = kType[k];
        it->second[k].nodes_per_element = kNodes[k];
        it->second[k].name = fmt::format("part{}_rigid_{}", m.parts[p].id, kName[k]);
        it->second[k].has_stress = false;
      }
    }
    ResultMesh::Block& b = it->second[kind];
    b.part_ids.push_back(m.parts[p].id);
    return &b;
  };
  for (std::size_t e = 0; e < m.solids.size(); ++e) {
    SolidFormulation f;
    std::array<int, 8> used;
    const bool ok = part_is_rigid(m, m.solids.part_index[e]) && classify_solid(m.solids.nodes[e], 1, f, used);
    ResultMesh::Block* b = block(m.solids.part_index[e], ok && f == SolidFormulation::tet4 ? 1 : 0);
    if (!b) continue;
    b->element_ids.push_back(m.solids.id[e]);
    for (int a = 0; a < b->nodes_per_element; ++a) b->connectivity.push_back(ok ? used[a] : m.solids.nodes[e][a]);
  }
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (ResultMesh::Block* b = block(m.shells.part_index[e], 2)) {
      b->element_ids.push_back(m.shells.id[e]);
      b->connectivity.insert(b->connectivity.end(), m.shells.nodes[e].begin(), m.shells.nodes[e].end());
    }
  for (std::size_t e = 0; e < m.beams.size(); ++e)
    if (ResultMesh::Block* b = block(m.beams.part_index[e], 3)) {
      b->element_ids.push_back(m.beams.id[e]);
      b->connectivity.insert(b->connectivity.end(), {m.beams.nodes[e][0], m.beams.nodes[e][1]});
    }
  for (auto& [p, blocks] : parts)
    for (ResultMesh::Block& b : blocks)
      if (!b.element_ids.empty()) mesh.blocks.push_back(std::move(b));
}

ResultMesh make_result_mesh(const Simulation& sim) {
  const Model& m = sim.model();
  ResultMesh mesh;
  mesh.node_ids = m.node_ids;
  mesh.initial_coordinates = m.coordinates;
  for (const auto& b : sim.blocks()) {
    ResultMesh::Block rb;
    const Part& part = m.parts[b->part_index];
    rb.element_type = element_type_name(b->formulation);
    rb.name = fmt::format("part{}_{}{}", part.id, rb.element_type,
                          b->formulation == SolidFormulation::hex8_selective ? "_sri" : "");
    rb.nodes_per_element = b->nodes_per_elem();
    for (int e : b->element_index) {
      rb.element_ids.push_back(m.solids.id[e]);
      rb.part_ids.push_back(part.id);
    }
    rb.connectivity.assign(b->conn.begin(), b->conn.end());
    rb.history_names = b->history_names();
    mesh.blocks.push_back(std::move(rb));
  }
  for (const auto& b : sim.structural_blocks()) {
    ResultMesh::Block rb;
    const Part& part = m.parts[b->part_index];
    const bool discrete = b->kind == StructuralKind::discrete;
    const bool shell = b->kind == StructuralKind::shell || b->kind == StructuralKind::membrane ||
                       b->kind == StructuralKind::shell_tri;
    rb.element_type = shell ? "quad4" : "line2";
    rb.name = fmt::format("part{}_{}", part.id,
                          discrete                                  ? "discrete"
                          : b->kind == StructuralKind::membrane     ? "membrane"
                          : b->kind == StructuralKind::shell_tri    ? "shell_tri"
                          : shell                                   ? "shell"
                          : b->kind == StructuralKind::beam         ? "beam"
                          : b->kind == StructuralKind::seatbelt     ? "seatbelt"
                                                                    : "truss");
    rb.nodes_per_element = shell ? 4 : 2;
    for (int e = 0; e < b->size(); ++e) {
      rb.element_ids.push_back(element_ref(m, *b, e).id);
      rb.part_ids.push_back(part.id);
    }
    rb.connectivity.assign(b->conn.begin(), b->conn.end());
    rb.has_stress = false;
    rb.cell_scalars = b->output_names();
    mesh.blocks.push_back(std::move(rb));
  }
  add_rigid_blocks(m, mesh);
  return mesh;
}

/// Gathers everything an output step needs from the simulation.
class Snapshot {
 public:
  Snapshot(const Simulation& sim, const ResultMesh& mesh)
      : sim_(sim), blocks_(sim.blocks().size()), structural_(sim.structural_blocks().size()) {
    // Rigid-part blocks follow the element blocks in the mesh (add_rigid_blocks).
    for (std::size_t b = blocks_.size() + structural_.size(); b < mesh.blocks.size(); ++b)
      rigid_deleted_.emplace_back(mesh.blocks[b].element_ids.size(), 0);
  }

  StateView state() {
    sim_.integer_time_kinematics(v_, a_);
    const auto& x = sim_.coordinates();
    const auto& x0 = sim_.initial_coordinates();
    u_.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) u_[i] = x[i] - x0[i];
    StateView s;
    s.time = sim_.time();
    s.coordinates = x.data();
    s.displacement = u_.data();
    s.velocity = v_.data();
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      auto& buf = blocks_[b];
      sim_.blocks()[b]->output(buf.stress, buf.plastic, buf.history);
      s.blocks.push_back({buf.stress.data(), buf.plastic.data(), buf.history.empty() ? nullptr : buf.history.data(),
                          sim_.blocks()[b]->deleted.data(), {}});
    }
    for (std::size_t b = 0; b < structural_.size(); ++b) {
      const auto& blk = *sim_.structural_blocks()[b];
      blk.outputs(structural_[b]);
      std::vector<const double*> scalars;
      for (const auto& v : structural_[b]) scalars.push_back(v.data());
      s.blocks.push_back({nullptr, nullptr, nullptr, blk.deleted.data(), std::move(scalars)});
    }
    for (const auto& d : rigid_deleted_) s.blocks.push_back({nullptr, nullptr, nullptr, d.data(), {}});
    return s;
  }

  NodoutSample nodout(const std::vector<int>& nodes) {
    sim_.integer_time_kinematics(v_, a_);
    const auto& x = sim_.coordinates();
    const auto& x0 = sim_.initial_coordinates();
    const std::size_t n = nodes.size();
    nx_.resize(3 * n), nu_.resize(3 * n), nv_.resize(3 * n), na_.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        const std::size_t j = 3 * static_cast<std::size_t>(nodes[i]) + k;
        nx_[3 * i + k] = x[j];
        nu_[3 * i + k] = x[j] - x0[j];
        nv_[3 * i + k] = v_[j];
        na_[3 * i + k] = a_[j];
      }
    }
    return {sim_.time(), nx_.data(), nu_.data(), nv_.data(), na_.data()};
  }

  /// Rigid bodies at t^{n+1}: centre, mid-step velocity v^{n+1/2}, acceleration
  /// a^n, angular velocity at t^{n+1/2}, rotation R^{n+1} (global axes).
  RbdoutSample rbdout() {
    const RigidBodies& rb = sim_.rigid_bodies();
    const std::size_t n = rb.size();
    rp_.resize(3 * n), rv_.resize(3 * n), ra_.resize(3 * n), rw_.resize(3 * n), rr_.resize(9 * n);
    for (std::size_t b = 0; b < n; ++b) {
      const RigidBody& body = rb.body(b);
      for (int k = 0; k < 3; ++k) {
        rp_[3 * b + k] = body.centre[k];
        rv_[3 * b + k] = body.velocity[k];
        ra_[3 * b + k] = body.accel[k];
        rw_[3 * b + k] = body.omega[k];
      }
      for (int k = 0; k < 9; ++k) rr_[9 * b + k] = body.rotation[k];
    }
    return {sim_.time(), rp_.data(), rv_.data(), ra_.data(), rw_.data(), rr_.data()};
  }

 private:
  struct BlockBuffers {
    std::vector<double> stress, plastic, history;
  };
  const Simulation& sim_;
  std::vector<BlockBuffers> blocks_;
  std::vector<std::vector<std::vector<double>>> structural_;  ///< per structural block, its output fields
  std::vector<double> v_, a_, u_, nx_, nu_, nv_, na_;
  std::vector<double> rp_, rv_, ra_, rw_, rr_;
  std::vector<std::vector<std::uint8_t>> rigid_deleted_;  ///< all zero: rigid elements do not erode
};

GlstatSample glstat_of(Simulation& sim) {
  sim.update_kinetic_energy();
  const Energies& e = sim.energies();
  GlstatSample g;
  g.time = sim.time();
  g.kinetic_energy = e.kinetic;
  g.internal_energy = e.internal;
  g.hourglass_energy = e.hourglass;
  g.damping_energy = e.damping;
  g.external_work = e.external_work;
  g.eroded_energy = e.eroded;
  g.total_energy = e.total();
  g.energy_ratio = e.ratio();
  g.time_step = sim.next_dt();
  g.added_mass = sim.added_mass();
  g.contact_energy = e.contact;
  return g;
}

/// One updating line on a terminal; a line per 10 % otherwise.
class Progress {
 public:
  Progress(bool enabled, double end_time) : enabled_(enabled), tty_(isatty(2)), end_(end_time) {}
  void update(const Simulation& sim, double wall) {
    if (!enabled_) return;
    const double frac = end_ > 0 ? sim.time() / end_ : 0.0;
    if (tty_ ? wall - last_wall_ < 0.5 : frac < next_frac_) return;
    last_wall_ = wall;
    next_frac_ = std::floor(frac * 10.0 + 1.0) / 10.0;
    const double eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
    std::fprintf(stderr, "%scycle %ld  t %.5g  dt %.4g  %5.1f%%  ETA %.0f s%s", tty_ ? "\r" : "", sim.cycle(),
                 sim.time(), sim.next_dt(), 100.0 * frac, eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void done() {
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_, tty_;
  double end_, last_wall_ = -1.0, next_frac_ = 0.0;
};

}  // namespace

RunSummary run_simulation(const Model& model, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  RunSummary summary;
  summary.deck = options.deck;
  summary.hbm_version = version_string;
  summary.threads = omp_get_max_threads();
  for (const Warning& w : model.warnings) summary.warnings.push_back(model.where(w.loc) + ": " + w.message);
  for (const Warning& w : model.unknown_keywords)
    summary.warnings.push_back(model.where(w.loc) + ": unknown keyword " + w.message + " ignored");

  Simulation sim(model);  // set-up errors propagate before any file is created
  for (const std::string& n : sim.notes()) {
    summary.warnings.push_back(n);
    if (options.progress) std::fprintf(stderr, "note: %s\n", n.c_str());
  }
  // Contact notes written during the run (the initial penetrations of an interface born
  // later, BT > 0): passed on as they appear.
  std::size_t contact_notes = sim.contacts().notes().size();
  auto new_contact_notes = [&] {
    const std::vector<std::string>& cn = sim.contacts().notes();
    for (; contact_notes < cn.size(); ++contact_notes) {
      summary.warnings.push_back(cn[contact_notes]);
      if (options.progress) std::fprintf(stderr, "\nnote: %s\n", cn[contact_notes].c_str());
    }
  };
  std::filesystem::create_directories(options.out_dir);
  std::filesystem::remove(options.out_dir / "summary.json");
  const ResultMesh mesh = make_result_mesh(sim);
  StatesWriter states(options.out_dir, mesh);
  const std::vector<int>& tracked = model.output.history_nodes;
  std::vector<int> tracked_ids;
  for (int n : tracked) tracked_ids.push_back(model.node_ids[n]);
  // *DATABASE_RBDOUT: every rigid body, by its id (lead part, nodal rigid body PID, spotweld id).
  std::vector<int> rigid_ids;
  if (model.rigid.rbdout_dt > 0)
    for (std::size_t b = 0; b < sim.rigid_bodies().size(); ++b) rigid_ids.push_back(sim.rigid_bodies().body(b).id);
  // *DATABASE_JNTFORC: every joint, by its id.
  const std::vector<int> joint_ids = model.rigid.jntforc_dt > 0 ? sim.joints().ids() : std::vector<int>{};
  // Contact interfaces: every one, by its id (/rcforc).
  const std::vector<int> contact_ids = sim.contacts().ids();
  // Muscles: every muscle element, by its element id (/muscles, glstat interval).
  MuscleOutput muscles(sim);
  // Posture controllers: every one, by its CID (/controllers, glstat interval; docs/controllers.md).
  const Controllers& ctl = sim.controllers();
  std::vector<double> ctl_cols[5];
  for (int k = 0; k < 5; ++k) ctl_cols[k].resize(ctl.size() * (k < 3 ? 3 : 2));
  auto controllers_sample = [&]() -> ControllersSample {
    for (std::size_t c = 0; c < ctl.size(); ++c) {
      const ControllerState& st = ctl.state(c);
      for (int a = 0; a < 3; ++a)
        ctl_cols[0][3 * c + a] = st.sensed[a], ctl_cols[1][3 * c + a] = st.error[a],
                          ctl_cols[2][3 * c + a] = st.demand[a];
      for (int g = 0; g < 2; ++g) ctl_cols[3][2 * c + g] = st.excitation[g], ctl_cols[4][2 * c + g] = st.activation[g];
    }
    return {sim.time(),         ctl_cols[0].data(), ctl_cols[1].data(),
            ctl_cols[2].data(), ctl_cols[3].data(), ctl_cols[4].data()};
  };
  // Torque actuators: every one, by its AID (/actuators, glstat interval; docs/controllers.md).
  const Actuators& act = sim.actuators();
  std::vector<double> act_cols[3];
  for (auto& c : act_cols) c.resize(3 * act.size());
  auto actuators_sample = [&]() -> ActuatorsSample {
    for (std::size_t a = 0; a < act.size(); ++a) {
      const ActuatorState& st = act.state(a);
      for (int k = 0; k < 3; ++k) {
        act_cols[0][3 * a + k] = st.angle[k];
        act_cols[1][3 * a + k] = st.torque[k];
        act_cols[2][3 * a + k] = st.static_torque[k];
      }
    }
    return {sim.time(), act_cols[0].data(), act_cols[1].data(), act_cols[2].data()};
  };
  HistoryWriter history(options.out_dir, tracked_ids, rigid_ids, joint_ids, contact_ids, muscles.ids(), ctl.ids(),
                        act.ids());
  // Names of the history nodes (*DATABASE_HISTORY_NODE_ID headings): hbm post's named points.
  if (std::any_of(model.output.history_node_headings.begin(), model.output.history_node_headings.end(),
                  [](const std::string& h) { return !h.empty(); }))
    history.set_nodout_names(model.output.history_node_headings);
  // Airbags: every one, by its id (/abstat, glstat interval; docs/theory/airbags.md).
  const Airbags& bags = sim.airbags();
  if (!bags.empty()) history.add_abstat(bags.ids());
  std::vector<double> ab_cols[7];
  for (auto& c : ab_cols) c.resize(bags.size());
  auto abstat_sample = [&]() -> AbstatSample {
    for (std::size_t a = 0; a < bags.size(); ++a) {
      const AirbagState& st = bags.state(a);
      const double v[7] = {st.volume, st.pressure, st.temperature, st.gas_mass, st.inflow, st.outflow, st.density};
      for (int k = 0; k < 7; ++k) ab_cols[k][a] = v[k];
    }
    return {sim.time(),        ab_cols[0].data(), ab_cols[1].data(), ab_cols[2].data(),
            ab_cols[3].data(), ab_cols[4].data(), ab_cols[5].data(), ab_cols[6].data()};
  };
  // Seat belts: every belt element, retractor, slipring, pretensioner (/sbtout, glstat interval).
  const Belts& belts = sim.belts();
  if (!belts.empty())
    history.enable_sbtout(belts.belt_ids(), belts.retractor_ids(), belts.slipring_ids(), belts.pretensioner_ids());
  // Cross sections: every one, by its id (/secforc, *DATABASE_SECFORC DT or the glstat interval).
  const CrossSections& sections = sim.cross_sections();
  if (!sections.empty()) history.add_secforc(sections.ids());
  // Element histories: *DATABASE_HISTORY_SOLID / _SHELL elements (/elout, *DATABASE_ELOUT DT or the
  // glstat interval; solver/element_output.hpp). Sampled at output times only.
  ElementOutput elout(sim);
  for (const std::string& n : elout.notes()) {
    summary.warnings.push_back(n);
    if (options.progress) std::fprintf(stderr, "note: %s\n", n.c_str());
  }
  constexpr EloutKind kEloutKinds[] = {EloutKind::solid, EloutKind::shell};
  for (EloutKind k : kEloutKinds) history.add_elout(k, elout.ids(k), elout.points(k));
  history.add_elout_beam(elout.beam_ids(), elout.beam_points());
  auto write_elout = [&] {
    for (EloutKind k : kEloutKinds)
      if (!elout.ids(k).empty()) history.append_elout(k, elout.sample(k));
    if (!elout.beam_ids().empty()) history.append_elout_beam(elout.sample_beams());
  };
  Snapshot snap(sim, mesh);

  const double end = model.control.end_time;
  const double glstat_dt = model.output.glstat_dt > 0 ? model.output.glstat_dt : end / 1000.0;
  OutputSchedule d3plot(model.output.d3plot_dt), glstat(glstat_dt),
      nodout(model.output.nodout_dt > 0 ? model.output.nodout_dt : glstat_dt);
  OutputSchedule rbdout(model.rigid.rbdout_dt), jntforc(model.rigid.jntforc_dt);
  OutputSchedule rcforc(glstat_dt);  // *DATABASE_RCFORC DT is not read yet: the glstat interval
  OutputSchedule secforc(model.output.secforc_dt > 0 ? model.output.secforc_dt : glstat_dt);
  secforc.start_after(0.0);
  OutputSchedule elout_due(model.output.elout_dt > 0 ? model.output.elout_dt : glstat_dt);
  elout_due.start_after(0.0);
  // The element pass records the section forces only on the cycles that write them.
  auto write_secforc = [&] {
    if (sections.empty() || sections.time() != sim.time()) return;
    history.append_secforc({sim.time(), sections.force().data(), sections.moment().data(), sections.centroid().data()});
  };
  d3plot.start_after(0.0), glstat.start_after(0.0), nodout.start_after(0.0), rbdout.start_after(0.0),
      jntforc.start_after(0.0), rcforc.start_after(0.0);

  auto write_histories = [&](bool g, bool n, bool r, bool j, bool c) {
    if (c && !contact_ids.empty())
      history.append_rcforc({sim.time(), sim.contacts().slave_force().data(), sim.contacts().master_force().data(),
                             sim.contacts().interface_energy().data()});
    if (g) history.append_glstat(glstat_of(sim));
    if (g && !muscles.ids().empty()) history.append_muscles(muscles.sample(sim.time()));
    if (g && !ctl.empty()) history.append_controllers(controllers_sample());
    if (g && !act.empty()) history.append_actuators(actuators_sample());
    if (g && !bags.empty()) history.append_abstat(abstat_sample());
    if (g && !belts.empty()) history.append_sbtout(belts.sample(sim.time()));
    if (n && !tracked.empty()) history.append_nodout(snap.nodout(tracked));
    if (r && !rigid_ids.empty()) history.append_rbdout(snap.rbdout());
    if (j && !joint_ids.empty())
      history.append_jntforc({sim.time(), sim.joints().force().data(), sim.joints().moment().data()});
  };
  states.write(snap.state());
  write_histories(true, true, true, true, true);
  write_secforc();
  write_elout();
  history.flush();

  Progress progress(options.progress, end);
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  try {
    while (!sim.finished()) {
      if (!sections.empty()) {
        const double t_next = sim.time() + sim.next_dt();
        const long end_cycle = model.control.end_cycle;
        const bool may_end = t_next >= end * (1.0 - 1e-9) || (end_cycle > 0 && sim.cycle() + 1 >= end_cycle);
        sim.capture_sections(secforc.would_be_due(t_next) || may_end);
      }
      sim.step();
      if (!elout.empty()) elout.advance();  // the chosen shells' nodal rotations
      new_contact_notes();
      const bool last = sim.finished();
      const double t = sim.time();
      write_histories(glstat.due(t) || last, nodout.due(t) || last, rbdout.due(t) || last, jntforc.due(t) || last,
                      rcforc.due(t) || last);
      if ((secforc.due(t) || last)) write_secforc();
      if (!elout.empty() && (elout_due.due(t) || last)) write_elout();
      if (d3plot.due(sim.time()) || last) {
        states.write(snap.state());
        history.flush();
      }
      progress.update(sim, wall());
    }
    states.finish();
    history.finish();
  } catch (const SolverError& e) {
    summary.termination = "error";
    summary.error_message = e.what();
    history.flush();
  }
  progress.done();
  for (const std::string& n : sim.belts().notes()) summary.warnings.push_back(n);  // a strand at LMIN at a slipring

  summary.wall_seconds = wall();
  summary.end_time = sim.time();
  summary.cycles = sim.cycle();
  summary.elements = sim.num_elements();
  summary.element_cycles = static_cast<double>(sim.num_elements()) * static_cast<double>(sim.cycle());
  summary.ns_per_element_cycle = summary.element_cycles > 0 ? 1e9 * summary.wall_seconds / summary.element_cycles : 0;
  summary.final_energies = glstat_of(sim);
  summary.added_mass_per_part = sim.added_mass_per_part();
  write_summary(options.out_dir, summary);
  return summary;
}

}  // namespace hbm
