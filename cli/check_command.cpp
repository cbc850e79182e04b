#include <fmt/format.h>

#include <map>
#include <variant>

#include "cli/commands.hpp"
#include "cli/deck_loading.hpp"
#include "solver/simulation.hpp"

namespace hbm::cli {

namespace {
const char* formulation_name(SolidFormulation f) {
  switch (f) {
    case SolidFormulation::hex8_uniform: return "hex8 (ELFORM 1)";
    case SolidFormulation::hex8_selective: return "hex8 (ELFORM 2)";
    case SolidFormulation::tet4: return "tet4";
    case SolidFormulation::tet4_nodal: return "tet4 nodal pressure (ELFORM 13)";
  }
  return "?";
}
std::string structural_name(StructuralKind k, const Model& m, int part_index) {
  if (k == StructuralKind::membrane) {  // *SECTION_SHELL ELFORM 5 or 9, or a 2D belt (*SECTION_SEATBELT)
    const Part& p = m.parts[static_cast<std::size_t>(part_index)];
    if (p.material_index >= 0 && m.materials[static_cast<std::size_t>(p.material_index)].keyword == "*MAT_SEATBELT_2D")
      return "membrane (2D belt)";
    if (p.section_kind == SectionKind::shell && p.section_index >= 0)
      return fmt::format("membrane (ELFORM {})", m.shell_sections[static_cast<std::size_t>(p.section_index)].elform);
    return "membrane";
  }
  switch (k) {
    case StructuralKind::truss: return "truss (ELFORM 3)";
    case StructuralKind::discrete: return "discrete";
    case StructuralKind::shell: return "shell BT (ELFORM 2)";
    case StructuralKind::membrane: break;
    case StructuralKind::shell_tri: return "shell C0 tri (ELFORM 4)";
    case StructuralKind::beam: return "beam";
    case StructuralKind::seatbelt: return "seat belt (1D)";
  }
  return "?";
}
}  // namespace

int check(const CheckArgs& args) {
  auto model = load_deck(args.deck, args.strict);
  if (!model) return kBadInput;
  const Model& m = *model;
  try {
    Simulation sim(m);
    fmt::print("deck: {}\ntitle: {}\nfiles read: {}\n\nkeywords:\n", args.deck, m.title, m.files.size());
    for (const auto& [kw, n] : m.keyword_counts) fmt::print("  {:<40} {:>10}\n", kw, n);
    fmt::print("\nnodes: {}\nsolid elements: {}\nshell elements: {}\nbeam elements: {}\ndiscrete elements: {}\n"
               "nodal masses: {}\nnodal inertias: {}\n",
               m.num_nodes(), m.solids.size(), m.shells.size(), m.beams.size(), m.discretes.size(),
               m.nodal_masses.size(), m.nodal_inertias.size());
    {
      const RigidModel& r = m.rigid;
      long rigid_parts = 0;
      for (const Part& p : m.parts)
        rigid_parts += p.material_index >= 0 &&
                       std::holds_alternative<MatRigidParams>(m.materials[static_cast<std::size_t>(p.material_index)].params);
      static constexpr const char* kJoint[] = {"spherical", "revolute", "cylindrical", "universal", "translational", "locking"};
      std::map<std::string, long> joints;
      for (const Joint& j : r.joints) ++joints[kJoint[static_cast<int>(j.type)]];
      std::string jl;
      for (const auto& [t, n] : joints) jl += fmt::format("{}{} {}", jl.empty() ? " (" : ", ", n, t);
      if (!jl.empty()) jl += ")";
      fmt::print("rigid parts: {} (merges {}, extra-node sets {}), nodal rigid bodies: {}, spotwelds: {}\n"
                 "joints: {}{}, generalized joint stiffnesses: {}, interpolation constraints: {}\n",
                 rigid_parts, r.merges.size(), r.extra_nodes.size(), r.nodal_bodies.size(), r.spotwelds.size(),
                 r.joints.size(), jl, r.joint_stiffnesses.size(), r.interpolations.size());
    }
    if (const ModelFunctions& f = m.functions; !f.empty() || !f.switches.empty())
      fmt::print("curve functions: {}, functions: {}, sensors: {}, sensor switches: {} (compiled and linked; "
                 "functions/README.md)\n",
                 f.curve_functions.size(), f.functions.size(), f.sensors.size(), f.switches.size());
    if (const ModelControllers& c = m.controllers; !c.pid.empty() || !c.torque.empty()) {  // docs/controllers.md
      long axes3 = 0, optimising = 0, rows = 0;
      for (const PostureController& p : c.pid)
        axes3 += p.axis < 0, optimising += p.recruit == PostureController::Recruit::optimise,
            rows += static_cast<long>(p.muscles.size());
      fmt::print("posture controllers: {} ({} on all three axes, {} recruiting by optimisation; {} muscle rows), "
                 "torque actuators: {}\n",
                 c.pid.size(), axes3, optimising, rows, c.torque.size());
    }
    for (std::size_t a = 0; a < sim.airbags().size(); ++a) {  // docs/theory/airbags.md
      const Airbag& ab = sim.airbags().definition(a);
      fmt::print("airbag {}: {}, {} segments{}, initial volume {:.6g}{}{}\n", ab.id, ab.keyword, ab.segments.size(),
                 ab.flipped ? " (normals reversed)" : "", sim.airbags().state(a).volume,
                 ab.porous.empty() ? std::string()
                                   : fmt::format(", porous fabric area {:.6g} ({} *MAT_FABRIC)",
                                                 sim.airbags().state(a).porous_area, ab.porous.size()),
                 ab.variable_heats ? ", heats from A B MW GASC (CV = 0)" : "");
    }
    fmt::print("\nparts:\n");
    std::map<int, std::map<std::string, long>> per_part;
    std::map<std::string, long> per_type;
    for (const auto& b : sim.blocks()) {
      per_part[b->part_index][formulation_name(b->formulation)] += b->size();
      per_type[formulation_name(b->formulation)] += b->size();
    }
    for (const auto& b : sim.structural_blocks()) {
      const std::string name = structural_name(b->kind, m, b->part_index);
      per_part[b->part_index][name] += b->size();
      per_type[name] += b->size();
    }
    std::vector<long> rigid_elements(m.parts.size(), 0);
    for (std::size_t e = 0; e < m.solids.size(); ++e) ++rigid_elements[m.solids.part_index[e]];
    for (std::size_t e = 0; e < m.shells.size(); ++e) ++rigid_elements[m.shells.part_index[e]];
    for (std::size_t e = 0; e < m.beams.size(); ++e) ++rigid_elements[m.beams.part_index[e]];
    for (std::size_t pi = 0; pi < m.parts.size(); ++pi)
      if (sim.rigid_bodies().is_rigid_part(static_cast<int>(pi)) && rigid_elements[pi] > 0) {
        per_part[static_cast<int>(pi)]["rigid"] += rigid_elements[pi];
        per_type["rigid"] += rigid_elements[pi];
      }
    for (const auto& [pi, types] : per_part) {
      const Part& p = m.parts[pi];
      // A seat-belt part's material is a *MAT_SEATBELT (Model::belts), not in Model::materials.
      const int belt_mat = p.material_index < 0 ? m.belts.material_of_part(pi) : -1;
      const std::string mat_keyword = belt_mat >= 0 ? "*MAT_SEATBELT" : m.materials[p.material_index].keyword;
      const int mat_id = belt_mat >= 0 ? m.belts.materials[belt_mat].id : m.materials[p.material_index].id;
      for (const auto& [t, n] : types)
        fmt::print("  part {:>8}  {:<24} {:<18} {:>10}  {} {}\n", p.id, p.title.substr(0, 24), t, n, mat_keyword, mat_id);
    }
    fmt::print("\nelement types:\n");
    for (const auto& [t, n] : per_type) fmt::print("  {:<18} {:>10}\n", t, n);
    if (!sim.rigid_bodies().empty()) {
      fmt::print("\nrigid bodies: {}\n", sim.rigid_bodies().size());
      static constexpr const char* kOrigin[] = {"part", "nodal", "spotweld"};
      for (std::size_t b = 0; b < sim.rigid_bodies().size(); ++b) {
        const RigidBody& rb = sim.rigid_bodies().body(b);
        fmt::print("  {:<8} {:>10}  parts {:>3}  nodes {:>8}  mass {:.6g}  centre ({:.6g}, {:.6g}, {:.6g})\n",
                   kOrigin[static_cast<int>(rb.origin)], rb.id, rb.parts.size(), rb.nodes.size(), rb.mass,
                   rb.centre0[0], rb.centre0[1], rb.centre0[2]);
      }
    }
    fmt::print("\ntotal mass: {:.6g}\n", sim.total_mass());
    if (sim.added_mass() > 0) fmt::print("mass added by DT2MS: {:.6g}\n", sim.added_mass());
    fmt::print("initial time step: {:.6g} (TSSFAC {:.3g})\n", sim.next_dt(), m.control.tssfac);
    fmt::print("\nsmallest element steps (undeformed, before TSSFAC and mass scaling):\n");
    for (const ElementStep& s : sim.smallest_steps(10))
      fmt::print("  {:<18} {:>10}  part {:>8}  dt {:.6g}\n", s.keyword, s.element_id, s.part_id, s.dt);
    if (!sim.notes().empty()) {  // set-up notes: fitted constants, contact searches, initial penetrations, ties
      fmt::print("\nnotes:\n");
      for (const std::string& n : sim.notes()) fmt::print("  {}\n", n);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kBadInput;
  }
  return kOk;
}

}  // namespace hbm::cli
