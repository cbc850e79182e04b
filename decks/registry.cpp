#include "decks/registry.hpp"

namespace hbm::deck {

void register_airbag_cards(Registry& r);  ///< decks/cards_airbags.cpp (*AIRBAG_SIMPLE_AIRBAG_MODEL, *AIRBAG_WANG_NEFSKE)

Registry::Match Registry::find(std::string_view name) const {
  if (auto it = table_.find(name); it != table_.end()) return {&it->second, false, false, false};
  constexpr std::string_view kMpp = "_MPP";
  if (name.size() > kMpp.size() && name.substr(name.size() - kMpp.size()) == kMpp) {
    Match m = find(name.substr(0, name.size() - kMpp.size()));
    if (m.spec && (m.spec->flags & kMppOption) && !m.mpp) {
      m.mpp = true;
      return m;
    }
  }
  auto strip = [&](std::string_view suffix, std::uint8_t flag) -> const KeywordSpec* {
    if (name.size() <= suffix.size() || name.substr(name.size() - suffix.size()) != suffix) return nullptr;
    auto it = table_.find(name.substr(0, name.size() - suffix.size()));
    return it != table_.end() && (it->second.flags & flag) ? &it->second : nullptr;
  };
  if (const KeywordSpec* s = strip("_TITLE", kTitleOption)) return {s, true, false, false};
  if (const KeywordSpec* s = strip("_ID", kIdOption)) return {s, false, true, false};
  return {};
}

const Registry& Registry::instance() {
  static const Registry r = [] {
    Registry reg;
    register_control_cards(reg);
    register_include_cards(reg);
    register_parameter_cards(reg);
    register_mesh_cards(reg);
    register_part_cards(reg);
    register_structural_cards(reg);
    register_material_cards(reg);
    register_discrete_beam_cards(reg);
    register_add_erosion_cards(reg);
    register_set_cards(reg);
    register_curve_cards(reg);
    register_boundary_cards(reg);
    register_load_cards(reg);
    register_initial_cards(reg);
    register_output_cards(reg);
    register_cross_section_cards(reg);
    register_rigid_cards(reg);
    register_joint_cards(reg);
    register_constraint_cards(reg);
    register_coordinate_cards(reg);
    register_contact_cards(reg);
    register_shell_set_cards(reg);
    register_function_cards(reg);
    register_sensor_cards(reg);
    register_controller_cards(reg);
    register_actuator_cards(reg);
    register_airbag_cards(reg);
    register_belt_cards(reg);
    return reg;
  }();
  return r;
}

}  // namespace hbm::deck
