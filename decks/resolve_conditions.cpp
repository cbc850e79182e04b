// Resolution of boundary conditions, loads, initial velocities, damping and
// output requests into per-node (or per-segment) Model records.

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "decks/resolve.hpp"

namespace hbm::deck {
namespace {

// Nodes a record addresses (dense indices); empty with an error when missing.
std::vector<int> target_nodes(Resolver& r, Target t, int id, const Ref& ref, const char* field) {
  switch (t) {
    case Target::node_index:
      return {id};
    case Target::node_id: {
      const int n = r.node(id, ref, field);
      return n >= 0 ? std::vector<int>{n} : std::vector<int>{};
    }
    case Target::node_set: {
      const auto* s = r.node_set(id, ref, field);
      return s ? *s : std::vector<int>{};
    }
    case Target::all_nodes: {
      std::vector<int> all(r.m.num_nodes());
      std::iota(all.begin(), all.end(), 0);
      return all;
    }
    case Target::part_id: {
      const int p = r.part(id, ref, field);
      return p >= 0 ? r.nodes_of_parts({p}) : std::vector<int>{};
    }
    case Target::part_set: {
      const auto* s = r.part_set(id, ref, field);
      return s ? r.nodes_of_parts(*s) : std::vector<int>{};
    }
  }
  return {};
}

}  // namespace

void resolve_boundary_conditions(Resolver& r) {
  Model& m = r.m;
  Pending& p = r.ctx.pending;
  std::vector<int> spc_of_node(p.spcs.empty() ? 0 : m.num_nodes(), -1);
  for (const SpcRaw& s : p.spcs)
    for (int n : target_nodes(r, s.target, s.id, s.ref, s.target == Target::node_set ? "nsid" : "nid")) {
      int& k = spc_of_node[static_cast<std::size_t>(n)];
      if (k < 0) {
        k = static_cast<int>(m.spcs.size());
        m.spcs.push_back({n, s.dofs, s.ref.loc});
      } else {
        m.spcs[static_cast<std::size_t>(k)].dofs |= s.dofs;
      }
    }
  for (const MotionRaw& mo : p.motions) {
    const int curve = r.curve(mo.lcid, mo.ref, "lcid");
    for (int n : target_nodes(r, mo.target, mo.id, mo.ref, mo.target == Target::node_set ? "nsid" : "nid")) {
      PrescribedMotion pm;
      pm.node = n;
      pm.dof = mo.dof;
      pm.kind = static_cast<PrescribedMotion::Kind>(mo.vad);
      pm.curve_index = curve;
      pm.sf = mo.sf;
      pm.birth = mo.birth;
      pm.death = mo.death;
      pm.loc = mo.ref.loc;
      m.prescribed.push_back(pm);
    }
  }
}

void resolve_loads_and_initial(Resolver& r) {
  Model& m = r.m;
  Pending& p = r.ctx.pending;
  std::vector<int> body_parts;
  if (p.body_parts_psid > 0)
    if (const auto* s = r.part_set(p.body_parts_psid, p.body_parts_ref, "psid")) body_parts = *s;
  for (const BodyLoadRaw& b : p.body_loads)
    m.body_loads.push_back({b.axis, r.curve(b.lcid, b.ref, "lcid"), b.sf, body_parts, b.ref.loc});
  for (const NodalLoadRaw& l : p.nodal_loads) {
    const int curve = r.curve(l.lcid, l.ref, "lcid");
    for (int n : target_nodes(r, l.target, l.id, l.ref, l.target == Target::node_set ? "nsid" : "nid"))
      m.nodal_loads.push_back({n, l.dof, curve, l.sf, l.ref.loc});
  }
  static constexpr const char* kSegField[4] = {"n1", "n2", "n3", "n4"};
  for (const PressureRaw& pr : p.pressures) {
    const int curve = r.curve(pr.lcid, pr.ref, "lcid");
    if (!pr.set) {
      PressureLoad load{{}, curve, pr.sf, pr.at, pr.ref.loc};
      bool ok = true;
      for (std::size_t k = 0; k < 4; ++k) {
        load.nodes[k] = k == 3 && pr.nodes[3] == pr.nodes[2] ? load.nodes[2] : r.node(pr.nodes[k], pr.ref, kSegField[k]);
        ok = ok && load.nodes[k] >= 0;
      }
      if (ok) m.pressure_loads.push_back(load);
      continue;
    }
    const int k = r.segment_sets.find(pr.ssid);
    if (k < 0) {
      r.ctx.error_at(pr.ref, "ssid", "segment set " + std::to_string(pr.ssid) + " is not defined");
      continue;
    }
    for (const auto& seg : m.segment_sets[static_cast<std::size_t>(k)].segments)
      m.pressure_loads.push_back({seg, curve, pr.sf, pr.at, pr.ref.loc});
  }

  // Initial velocities: *INITIAL_VELOCITY_NODE over _GENERATION over
  // *INITIAL_VELOCITY; within one kind the later definition wins.
  const std::size_t nn = p.velocities.empty() ? 0 : m.num_nodes();
  std::vector<std::array<double, 3>> v(nn, {0.0, 0.0, 0.0});
  std::vector<std::uint8_t> level(nn, 0);
  std::vector<SourceLoc> vloc(nn);
  auto assign = [&](int n, const std::array<double, 3>& vel, std::uint8_t lvl, SourceLoc loc) {
    const auto k = static_cast<std::size_t>(n);
    if (level[k] > lvl) return;
    level[k] = lvl;
    v[k] = vel;
    vloc[k] = loc;
  };
  for (const VelocityRaw& iv : p.velocities) {
    if (iv.kind == VelocityRaw::Kind::node) {
      const int n = r.node(iv.id, iv.ref, "nid");
      if (n >= 0) assign(n, iv.v, 3, iv.ref.loc);
      continue;
    }
    const char* field = iv.kind == VelocityRaw::Kind::generation ? "id" : "nsid";
    const std::vector<int> nodes = target_nodes(r, iv.target, iv.id, iv.ref, field);
    if (iv.kind == VelocityRaw::Kind::set_or_all) {
      std::vector<char> exempt;
      if (iv.exempt_set > 0)
        if (const auto* ex = r.node_set(iv.exempt_set, iv.ref, "nsidex")) {
          exempt.assign(nn, 0);
          for (int n : *ex) exempt[static_cast<std::size_t>(n)] = 1;
        }
      for (int n : nodes)
        assign(n, !exempt.empty() && exempt[static_cast<std::size_t>(n)] ? iv.v_exempt : iv.v, 1, iv.ref.loc);
      continue;
    }
    for (int n : nodes) {  // v = v0 + omega n x (x - xc)
      const double* x = &m.coordinates[3 * static_cast<std::size_t>(n)];
      const double d[3] = {x[0] - iv.center[0], x[1] - iv.center[1], x[2] - iv.center[2]};
      const auto& a = iv.axis;
      const std::array<double, 3> vel = {iv.v[0] + iv.omega * (a[1] * d[2] - a[2] * d[1]),
                                         iv.v[1] + iv.omega * (a[2] * d[0] - a[0] * d[2]),
                                         iv.v[2] + iv.omega * (a[0] * d[1] - a[1] * d[0])};
      assign(n, vel, 2, iv.ref.loc);
    }
  }
  for (std::size_t n = 0; n < nn; ++n)
    if (level[n]) m.initial_velocities.push_back({static_cast<int>(n), v[n], vloc[n]});

  for (const DampingRaw& d : p.damping) {
    MassDamping md;
    md.curve_index = r.curve(d.lcid, d.ref, "lcid", d.target == Target::all_nodes);
    md.value = d.value;
    md.scale = d.scale;
    md.loc = d.ref.loc;
    if (d.target == Target::part_id) {
      const int part = r.part(d.id, d.ref, "pid");
      if (part < 0) continue;
      md.parts = {part};
    } else if (d.target == Target::part_set) {
      const auto* s = r.part_set(d.id, d.ref, "psid");
      if (!s) continue;
      md.parts = *s;
    }
    m.damping.push_back(std::move(md));
  }
}

void resolve_output(Resolver& r) {
  Model& m = r.m;
  Pending& p = r.ctx.pending;
  for (const HistoryRaw& h : p.history) {
    if (!h.set) {
      const int n = r.node(h.id, h.ref, h.heading.empty() ? "id1" : "id");
      if (n < 0) continue;
      m.output.history_nodes.push_back(n);
      m.output.history_node_headings.push_back(h.heading);
      continue;
    }
    if (const auto* s = r.node_set(h.id, h.ref, "id1"))
      for (int n : *s) {
        m.output.history_nodes.push_back(n);
        m.output.history_node_headings.emplace_back();
      }
  }
  for (const ElementHistoryRaw& h : p.element_history) {
    using K = ElementHistoryRaw::Kind;
    const int k = static_cast<int>(h.kind);
    std::vector<int>* outs[4] = {&m.output.history_beams, &m.output.history_discretes, &m.output.history_solids,
                                 &m.output.history_shells};
    std::vector<int>& out = *outs[k];
    static constexpr const char* kKind[4] = {"beam", "discrete", "solid", "shell"};
    static constexpr const char* kSetKeyword[4] = {"*SET_BEAM", "*SET_DISCRETE", "*SET_SOLID", "*SET_SHELL"};
    const char* kind = kKind[k];
    const std::string field = fmt::format("id{}", h.field + 1);
    if (!h.set) {
      const IdMap* maps[4] = {&r.beam_elements, &r.discrete_elements, &r.elements, &r.shell_elements};
      const int e = maps[k]->find(h.id);
      if (e < 0) r.ctx.error_at(h.ref, field, fmt::format("{} element {} is not defined", kind, h.id));
      else out.push_back(e);
      continue;
    }
    // Beam, discrete and solid sets are ElementSets; shell sets ShellSets (same members field).
    auto members = [&](auto& sets) -> const std::vector<int>* {
      const auto s = std::find_if(sets.begin(), sets.end(), [&](const auto& es) { return es.id == h.id; });
      return s == sets.end() ? nullptr : &s->elements;
    };
    const std::vector<int>* s = h.kind == K::beam       ? members(m.beam_sets)
                                : h.kind == K::discrete ? members(m.discrete_sets)
                                : h.kind == K::solid    ? members(m.solid_sets)
                                                        : members(m.shell_sets);
    if (!s) {
      // Name the set kind that does hold this id, if any (a set of the wrong kind).
      std::string other;
      const std::vector<int>* found[4] = {members(m.beam_sets), members(m.discrete_sets), members(m.solid_sets),
                                          members(m.shell_sets)};
      for (int j = 0; j < 4; ++j)
        if (j != k && found[j]) other = fmt::format(" (set {} is a {})", h.id, kSetKeyword[j]);
      r.ctx.error_at(h.ref, field, fmt::format("{} element set {} is not defined{}", kind, h.id, other));
    } else {
      out.insert(out.end(), s->begin(), s->end());
    }
  }
  // /elout lists each element once, at its first mention.
  for (std::vector<int>* v : {&m.output.history_solids, &m.output.history_shells}) {
    std::vector<int> once;
    for (int e : *v)
      if (std::find(once.begin(), once.end(), e) == once.end()) once.push_back(e);
    *v = std::move(once);
  }
  m.output.d3plot_curve = r.curve(p.d3plot_lcdt, p.d3plot_ref, "lcdt", true);
  if (p.d3plot_npltc > 0) {
    if (m.control.end_time > 0.0)
      m.output.d3plot_dt = m.control.end_time / p.d3plot_npltc;
    else
      r.ctx.error_at(p.d3plot_ref, "npltc", "NPLTC needs *CONTROL_TERMINATION ENDTIM > 0");
  }
  m.control.lctm_curve = r.curve(p.lctm, p.control_timestep_ref, "lctm", true);
}

}  // namespace hbm::deck
