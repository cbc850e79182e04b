#pragma once
// Keyword name -> handler table. Each cards_*.cpp registers its family.

#include <cstdint>
#include <string_view>
#include <unordered_map>

#include "decks/block.hpp"

namespace hbm::deck {

/// Reads the cards of one keyword occurrence into the Context.
using Handler = void (*)(Keyword&);

/// Properties of a keyword entry.
enum KeywordFlag : std::uint8_t {
  kTitleOption = 1,   ///< accepts the _TITLE suffix
  kIdOption = 2,      ///< accepts the _ID suffix
  kIgnored = 4,       ///< output-only: counted, data skipped, noted in Model::warnings once
  kLengthFree = 8,    ///< carries no length/mass/time data besides node coordinates (FCTLEN allowed)
  kDirectional = 16,  ///< carries global-direction data (refused in a rotated include)
  kMppOption = 32,    ///< accepts the _MPP suffix (after _ID/_TITLE: NAME_ID_MPP)
};

struct KeywordSpec {
  std::string_view name;  ///< without '*' and options, e.g. "SET_NODE_LIST"
  Handler handler = nullptr;
  std::uint8_t flags = 0;
};

/// The table of keywords the reader knows.
class Registry {
 public:
  /// Adds (or replaces) an entry.
  void add(const KeywordSpec& spec) { table_[spec.name] = spec; }
  /// A lookup result: the entry and the options found in the name.
  struct Match {
    const KeywordSpec* spec = nullptr;
    bool title = false, id = false, mpp = false;
  };
  /// Finds "NAME", "NAME_TITLE" or "NAME_ID" (upper case), each also with "_MPP"
  /// appended where the entry has kMppOption.
  Match find(std::string_view name) const;
  /// The registry with every card family registered.
  static const Registry& instance();

 private:
  std::unordered_map<std::string_view, KeywordSpec> table_;
};

// Registration functions, one per card family.
void register_control_cards(Registry& r);
void register_include_cards(Registry& r);
void register_parameter_cards(Registry& r);
void register_mesh_cards(Registry& r);
void register_part_cards(Registry& r);
void register_structural_cards(Registry& r);
void register_material_cards(Registry& r);
void register_discrete_beam_cards(Registry& r);
void register_add_erosion_cards(Registry& r);  ///< decks/cards_add_erosion.cpp
void register_set_cards(Registry& r);
void register_curve_cards(Registry& r);
void register_boundary_cards(Registry& r);
void register_load_cards(Registry& r);
void register_initial_cards(Registry& r);
void register_output_cards(Registry& r);
/// *DATABASE_CROSS_SECTION_PLANE/_SET(_ID), *DATABASE_SECFORC (decks/cards_database_sections.cpp).
void register_cross_section_cards(Registry& r);
void register_rigid_cards(Registry& r);       ///< decks/cards_rigid.cpp
void register_joint_cards(Registry& r);       ///< decks/cards_joints.cpp
void register_constraint_cards(Registry& r);  ///< decks/cards_constraints.cpp
void register_coordinate_cards(Registry& r);  ///< decks/cards_coordinates.cpp
void register_contact_cards(Registry& r);     ///< decks/cards_contact.cpp (*CONTACT_..., *CONTROL_CONTACT)
void register_shell_set_cards(Registry& r);
void register_function_cards(Registry& r);   ///< decks/cards_functions.cpp (*DEFINE_CURVE_FUNCTION, *DEFINE_FUNCTION)
void register_controller_cards(Registry& r);  ///< decks/cards_controllers.cpp (*HBM_CONTROLLER_*)
void register_actuator_cards(Registry& r);    ///< decks/cards_actuators.cpp (*HBM_CONTROLLER_TORQUE)
void register_belt_cards(Registry& r);       ///< decks/cards_belts.cpp (*MAT_SEATBELT, *ELEMENT_SEATBELT_*)
void register_sensor_cards(Registry& r);     ///< decks/cards_sensors.cpp (*SENSOR_*)   ///< decks/cards_sets_shell.cpp (*SET_SHELL_*, *SET_SEGMENT_GENERAL)

}  // namespace hbm::deck
