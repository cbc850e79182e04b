#include "decks/resolve.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace hbm::deck {

void Resolver::error(SourceLoc loc, std::string_view keyword, std::string_view field, std::string message) {
  DeckError e;
  if (loc.file >= 0 && static_cast<std::size_t>(loc.file) < m.files.size())
    e.file = m.files[static_cast<std::size_t>(loc.file)];
  e.line = loc.line;
  e.keyword = std::string(keyword);
  e.field = std::string(field);
  e.message = std::move(message);
  ctx.add_error(std::move(e));
}

int Resolver::curve(int id, const Ref& ref, std::string_view field, bool optional) {
  if (id == 0 && optional) return -1;
  const int k = curves_tables.find(id);
  if (k >= 0 && static_cast<std::size_t>(k) < m.curves.size()) return function_curve_refused(k, ref, field) ? -1 : k;
  ctx.error_at(ref, field,
               k >= 0 ? "id " + std::to_string(id) + " is a *DEFINE_TABLE; a curve is expected here"
                      : "curve " + std::to_string(id) + " is not defined");
  return -1;
}

bool Resolver::function_curve_refused(int k, const Ref& ref, std::string_view field) {
  const Curve& c = m.curves[static_cast<std::size_t>(k)];
  if (c.function < 0) return false;
  ctx.error_at(ref, field,
               fmt::format("curve {} is a *DEFINE_CURVE_FUNCTION (defined at {}); hbm reads and compiles curve functions "
                           "but does not yet evaluate them in place of a load or material curve",
                           c.id, m.where(c.loc)));
  return true;
}

int Resolver::node(int id, const Ref& ref, std::string_view field) {
  const int k = nodes.find(id);
  if (k < 0) ctx.error_at(ref, field, "node " + std::to_string(id) + " is not defined");
  return k;
}

int Resolver::part(int id, const Ref& ref, std::string_view field) {
  const int k = parts.find(id);
  if (k < 0) ctx.error_at(ref, field, "part " + std::to_string(id) + " is not defined");
  return k;
}

int Resolver::coordinate_system(int id, const Ref& ref, std::string_view field, bool optional) {
  if (id == 0 && optional) return -1;
  const int k = coordinate_systems.find(id);
  if (k < 0) ctx.error_at(ref, field, "coordinate system " + std::to_string(id) + " is not defined");
  return k;
}

const std::vector<int>* Resolver::node_set(int id, const Ref& ref, std::string_view field) {
  const int k = node_sets.find(id);
  if (k < 0) {
    ctx.error_at(ref, field, "node set " + std::to_string(id) + " is not defined");
    return nullptr;
  }
  return &m.node_sets[static_cast<std::size_t>(k)].nodes;
}

const std::vector<int>* Resolver::part_set(int id, const Ref& ref, std::string_view field) {
  const int k = part_sets.find(id);
  if (k < 0) {
    ctx.error_at(ref, field, "part set " + std::to_string(id) + " is not defined");
    return nullptr;
  }
  return &m.part_sets[static_cast<std::size_t>(k)].parts;
}

std::vector<int> Resolver::nodes_of_parts(const std::vector<int>& part_indices) const {
  std::vector<char> in_part(m.parts.size(), 0), used(m.num_nodes(), 0);
  for (int p : part_indices) in_part[static_cast<std::size_t>(p)] = 1;
  // `count` nodes of each element (a beam's third node only orients it).
  auto mark = [&](const std::vector<int>& part_index, const auto& nodes, std::size_t count) {
    for (std::size_t e = 0; e < part_index.size(); ++e) {
      const int p = part_index[e];
      if (p < 0 || !in_part[static_cast<std::size_t>(p)]) continue;
      for (std::size_t k = 0; k < count; ++k)
        if (const int n = nodes[e][k]; n >= 0) used[static_cast<std::size_t>(n)] = 1;
    }
  };
  mark(m.solids.part_index, m.solids.nodes, 8);
  mark(m.shells.part_index, m.shells.nodes, 4);
  mark(m.beams.part_index, m.beams.nodes, 2);
  mark(m.discretes.part_index, m.discretes.nodes, 2);
  std::vector<int> out;
  for (std::size_t n = 0; n < used.size(); ++n)
    if (used[n]) out.push_back(static_cast<int>(n));
  return out;
}

void resolve(Context& ctx) {
  Resolver r(ctx);
  apply_include_transforms(r);
  build_id_maps(r);
  resolve_mesh_and_parts(r);
  resolve_coordinates(r);
  resolve_add_erosion(r);
  resolve_structural_elements(r);
  resolve_sets(r);
  resolve_contact(r);
  resolve_nodal_masses(r);
  resolve_boundary_conditions(r);
  resolve_loads_and_initial(r);
  resolve_output(r);
  resolve_cross_sections(r);
  resolve_rigid(r);
  resolve_functions(r);
  resolve_controllers(r);
  resolve_actuators(r);
  resolve_airbags(r);
  resolve_belts(r);
}

}  // namespace hbm::deck
