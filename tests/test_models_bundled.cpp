// The bundled occupant models (hbm_meshes/, issue 10): the shipped keyword files as hbm reads them,
// checked against their generation inputs (inputs.json: stature, mass, seated height, de Leva's mass
// and centre-of-mass fractions). Masses and centres come from hbm's own set-up (nodal masses, rigid
// bodies with their *PART_INERTIA), not from the generator's bookkeeping.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "decks/deck_reader.hpp"
#include "materials/muscle/params.hpp"
#include "solver/rotation.hpp"
#include "solver/simulation.hpp"

namespace hbm {
namespace {

using nlohmann::json;

const std::string kMeshes = std::string(HBM_SOURCE_DIR) + "/hbm_meshes/";

// Segment node-set ids and the de Leva fractions each holds (docs/models.md).
struct Segment {
  int set;
  const char* name;
  std::vector<const char*> fractions;
};
const std::vector<Segment> kSegments = {
    {1, "head_neck", {"head_neck"}}, {2, "torso", {"upper_trunk", "mid_trunk"}}, {3, "pelvis", {"lower_trunk"}},
    {11, "upper_arm_L", {"upper_arm"}}, {12, "forearm_L", {"forearm"}}, {13, "hand_L", {"hand"}},
    {14, "thigh_L", {"thigh"}}, {15, "shank_L", {"shank"}}, {16, "foot_L", {"foot"}},
    {21, "upper_arm_R", {"upper_arm"}}, {22, "forearm_R", {"forearm"}}, {23, "hand_R", {"hand"}},
    {24, "thigh_R", {"thigh"}}, {25, "shank_R", {"shank"}}, {26, "foot_R", {"foot"}}};

struct Loaded {
  json inputs;
  Model model;
  std::unique_ptr<Simulation> sim;
  std::map<std::string, int> named;  // reference point -> node index
  std::map<int, int> set_of_node;    // node index -> segment set id
  std::map<int, int> set_of_body;    // rigid body -> segment set id

  Vec3 x(int node) const {
    const double* p = &model.coordinates[3 * static_cast<std::size_t>(node)];
    return {p[0], p[1], p[2]};
  }
  Vec3 at(const std::string& name) const { return x(named.at(name)); }
};

int part_id(const Model& m, int index) { return m.parts[static_cast<std::size_t>(index)].id; }

// The segment of a rigid body, by the part numbering of hbm_meshes/generator/parts.py: the head and
// C1-C7 to the head and neck, T1-L5 to the torso or the pelvis by their height against the L3/L4 joint,
// the pelvis to the pelvis, limb bones (side base 100/200 + 2, 4, ..., 12) to their limb.
int segment_of_part(const Loaded& l, int pid, const Vec3& centre) {
  if (pid == 1 || (pid >= 21 && pid <= 27)) return 1;
  if (pid == 11) return 3;
  if ((pid >= 31 && pid <= 42) || (pid >= 51 && pid <= 55)) return centre[2] > l.at("L3_L4")[2] ? 2 : 3;
  if (pid > 100 && pid <= 212 && pid % 2 == 0) return (pid > 200 ? 20 : 10) + (pid % 100) / 2;
  return 0;
}

const Loaded& load(const std::string& name, const std::string& deck = "gravity_active.k") {
  static std::map<std::string, std::unique_ptr<Loaded>> cache;
  const std::string key = name + "/" + deck;
  if (auto it = cache.find(key); it != cache.end()) return *it->second;
  auto l = std::make_unique<Loaded>();
  std::ifstream in(kMeshes + name + "/inputs.json");
  l->inputs = json::parse(in);
  ReadOptions strict;
  strict.strict = true;  // an unsupported or unknown keyword is an error
  l->model = read_deck(kMeshes + name + "/" + deck, strict);
  l->sim = std::make_unique<Simulation>(l->model);
  const auto& out = l->model.output;
  for (std::size_t k = 0; k < out.history_nodes.size(); ++k) {
    const std::string& h = out.history_node_headings[k];
    const std::string word = h.substr(0, h.find_first_of(" ,"));
    l->named.emplace(word, out.history_nodes[k]);
  }
  for (const NodeSet& s : l->model.node_sets)
    if (s.id < 100)
      for (int n : s.nodes) l->set_of_node[n] = s.id;
  const RigidBodies& rb = l->sim->rigid_bodies();
  for (std::size_t b = 0; b < rb.size(); ++b) {
    const RigidBody& body = rb.body(b);
    if (body.parts.empty()) continue;
    // the anatomical centre of a spine body: its own box's nodes (the part's elements), not its centre of mass
    const int pid = part_id(l->model, body.parts[0]);
    Vec3 c{};
    int count = 0;
    for (std::size_t e = 0; e < l->model.solids.size(); ++e)
      if (l->model.solids.part_index[e] == body.parts[0])
        for (int a = 0; a < 8; ++a) {
          const Vec3 p = l->x(l->model.solids.nodes[e][static_cast<std::size_t>(a)]);
          for (int i = 0; i < 3; ++i) c[i] += p[i];
          ++count;
        }
    if (count) for (double& v : c) v /= count;
    l->set_of_body[static_cast<int>(b)] = segment_of_part(*l, pid, count ? c : body.centre0);
  }
  return *cache.emplace(key, std::move(l)).first->second;
}

struct MassMoment {
  double m = 0;
  Vec3 mx{};
  void add(double mass, const Vec3& p) {
    m += mass;
    for (int i = 0; i < 3; ++i) mx[i] += mass * p[i];
  }
  Vec3 centre() const { return {mx[0] / m, mx[1] / m, mx[2] / m}; }
};

// Mass and centre of the segments `sets` from hbm's set-up: nodal masses of the deformable nodes
// (a rigid body's nodes carry none after set-up) plus the rigid bodies of those segments.
MassMoment segment_mass(const Loaded& l, const std::set<int>& sets) {
  MassMoment mm;
  const std::vector<double>& mass = l.sim->nodal_mass();
  for (const auto& [n, s] : l.set_of_node)
    if (sets.count(s)) mm.add(mass[static_cast<std::size_t>(n)], l.x(n));
  const RigidBodies& rb = l.sim->rigid_bodies();
  for (const auto& [b, s] : l.set_of_body)
    if (sets.count(s)) mm.add(rb.body(static_cast<std::size_t>(b)).mass, rb.body(static_cast<std::size_t>(b)).centre0);
  return mm;
}

// The centre of the torso's cross-section (front and back skin) at height z, interpolated between
// the torso's node levels.
double torso_section_centre(const Loaded& l, double z) {
  std::map<long, std::pair<double, double>> levels;  // z (1e-6 mm) -> min, max x
  for (const auto& [n, s] : l.set_of_node) {
    if (s != 2 && s != 3) continue;
    const Vec3 p = l.x(n);
    if (std::abs(p[1]) > 1e-6) continue;  // the mid-sagittal nodes: front and back skin are among them
    auto [it, fresh] = levels.try_emplace(std::lround(p[2] * 1e6), p[0], p[0]);
    it->second.first = std::min(it->second.first, p[0]);
    it->second.second = std::max(it->second.second, p[0]);
  }
  auto hi = levels.lower_bound(std::lround(z * 1e6));
  EXPECT_TRUE(hi != levels.begin() && hi != levels.end()) << "z " << z << " outside the torso";
  auto lo = std::prev(hi);
  const double z0 = lo->first * 1e-6, z1 = hi->first * 1e-6;
  const double c0 = 0.5 * (lo->second.first + lo->second.second), c1 = 0.5 * (hi->second.first + hi->second.second);
  return c0 + (c1 - c0) * (z - z0) / (z1 - z0);
}

class BundledModel : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledModel, TotalAndSegmentMassesWithinFivePercentOfTheirTargets) {
  const Loaded& l = load(GetParam());
  const double body_mass = l.inputs["mass"];
  double total = 0;
  for (const Segment& s : kSegments) {
    double fraction = 0;
    for (const char* f : s.fractions) fraction += l.inputs["mass_fractions"][f].get<double>();
    const double target = fraction * body_mass, got = segment_mass(l, {s.set}).m;
    total += got;
    std::printf("%s %-12s target %8.4f kg  model %8.4f kg  (%+.3f %%)\n", GetParam(), s.name, target, got,
                100.0 * (got - target) / target);
    EXPECT_NEAR(got, target, 0.05 * target) << s.name;  // the issue's bound
    // the generator balances each segment exactly (its flesh from the mesh, the rest on its bones);
    // 1e-3 covers hbm's one-point hexahedron volumes against the generator's exact ones
    EXPECT_NEAR(got, target, 1e-3 * target) << s.name;
  }
  EXPECT_NEAR(total, body_mass, 0.05 * body_mass);
  EXPECT_NEAR(total, body_mass, 1e-3 * body_mass);  // as above
  // every mass of the occupant is in a segment: the whole model (without the seat) is the sum
  double all = 0;
  const std::vector<double>& mass = l.sim->nodal_mass();
  const RigidBodies& rb = l.sim->rigid_bodies();
  for (std::size_t n = 0; n < mass.size(); ++n) all += mass[n];
  for (std::size_t b = 0; b < rb.size(); ++b)
    if (!rb.body(b).parts.empty() && part_id(l.model, rb.body(b).parts[0]) != 900) all += rb.body(b).mass;
  EXPECT_NEAR(all, total, 1e-6 * total);  // muscle trusses are massless lines (1e-9 density)
}

TEST_P(BundledModel, CentresOfGravityOfHeadTorsoAndPelvisWithinOneCentimetre) {
  const Loaded& l = load(GetParam());
  const double S = l.inputs["stature"], H = l.inputs["proportions"]["head_height"].get<double>() * S;
  // head: its rigid body; target 0.011 S in front of and 0.17 head heights above the condyles (docs/models.md)
  const RigidBodies& rb = l.sim->rigid_bodies();
  const RigidBody* head = nullptr;
  for (std::size_t b = 0; b < rb.size(); ++b)
    if (!rb.body(b).parts.empty() && part_id(l.model, rb.body(b).parts[0]) == 1) head = &rb.body(b);
  ASSERT_NE(head, nullptr);
  const Vec3 oc = l.at("OC");
  const Vec3 head_target{oc[0] + 0.011 * S, 0.0, oc[2] + 0.17 * H};
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += std::pow(head->centre0[i] - head_target[i], 2);
  std::printf("%s head CoG error %.2f mm\n", GetParam(), std::sqrt(d2));
  EXPECT_LT(std::sqrt(d2), 10.0);  // the issue's 1 cm
  // trunk (torso + pelvis) and pelvis: de Leva's fractions along the axis from C7/T1 (the omphalion
  // level L3/L4 for the pelvis) to the H-point; AP position at the centre of the cross-section there
  const Vec3 hp = l.at("H_POINT");
  for (const auto& [label, top_name, fraction, sets] :
       {std::tuple{"trunk", "C7_T1", l.inputs["com_fractions"]["trunk"].get<double>(), std::set<int>{2, 3}},
        std::tuple{"pelvis", "L3_L4", l.inputs["com_fractions"]["lower_trunk"].get<double>(), std::set<int>{3}}}) {
    const Vec3 top = l.at(top_name);
    const double z = top[2] + fraction * (hp[2] - top[2]);
    const Vec3 target{torso_section_centre(l, z), 0.0, z};
    const Vec3 c = segment_mass(l, sets).centre();
    double e2 = 0;
    for (int i = 0; i < 3; ++i) e2 += std::pow(c[i] - target[i], 2);
    std::printf("%s %s CoG error %.2f mm (%+.2f, %+.2f, %+.2f)\n", GetParam(), label, std::sqrt(e2), c[0] - target[0],
                c[1] - target[1], c[2] - target[2]);
    EXPECT_LT(std::sqrt(e2), 10.0) << label;  // the issue's 1 cm
  }
}

TEST_P(BundledModel, StatureAndSeatedHeightWithinOnePercent) {
  const Loaded& l = load(GetParam());
  const double S = l.inputs["stature"], SH = l.inputs["seated_height"];
  double z_min = 1e30;  // the seat surface: the lowest point of buttocks and thighs
  for (const auto& [n, s] : l.set_of_node)
    if (s == 2 || s == 3 || s == 14 || s == 24) z_min = std::min(z_min, l.x(n)[2]);
  const Vec3 v = l.at("VERTEX"), hp = l.at("H_POINT"), k = l.at("KNEE_L"), a = l.at("ANKLE_L"), heel = l.at("HEEL_L");
  const double seated = v[2] - z_min;
  // standing stature from the seated posture: vertex over the hip joints, thigh (horizontal), shank
  // (vertical), ankle over the sole
  const double stature = (v[2] - hp[2]) + (k[0] - hp[0]) + (k[2] - a[2]) + (a[2] - heel[2]);
  std::printf("%s seated height %.2f mm (target %.0f), stature %.2f mm (target %.0f)\n", GetParam(), seated, SH, stature, S);
  EXPECT_NEAR(seated, SH, 0.01 * SH);  // the issue's 1 %
  EXPECT_NEAR(stature, S, 0.01 * S);   // the issue's 1 %
}

TEST_P(BundledModel, PassesCheckWithoutPenetrationAndWithAStepAboveHalfAMicrosecond) {
  for (const char* deck : {"gravity_active.k", "gravity_passive.k"}) {
    const Loaded& l = load(GetParam(), deck);  // strict reading: no unsupported or unknown keyword
    for (const std::string& note : l.sim->notes()) {
      const auto at = note.find("deepest ");
      if (note.find("initial penetration") == std::string::npos || at == std::string::npos) continue;
      EXPECT_LE(std::stod(note.substr(at + 8)), 0.1) << note;  // the issue's 0.1 mm
    }
    // 0.5 us (deck time in ms), without mass scaling
    EXPECT_EQ(l.model.control.dt2ms, 0.0);
    EXPECT_GE(l.sim->next_dt(), 5e-4);
    for (const ElementStep& s : l.sim->smallest_steps(1)) EXPECT_GE(s.dt, 5e-4) << s.keyword << " " << s.element_id;
  }
  const Loaded& active = load(GetParam(), "gravity_active.k");
  const Loaded& passive = load(GetParam(), "gravity_passive.k");
  EXPECT_EQ(active.model.controllers.pid.size(), 3u);  // head in space, cervical, lumbar
  EXPECT_TRUE(passive.model.controllers.pid.empty());
  const std::size_t elements = active.model.solids.size() + active.model.shells.size() + active.model.beams.size();
  const bool child = std::string(GetParam()).rfind("child", 0) == 0;
  std::printf("%s elements %zu (solids %zu, shells %zu, trusses %zu), nodes %zu, step %.4g us\n", GetParam(), elements,
              active.model.solids.size(), active.model.shells.size(), active.model.beams.size(), active.model.num_nodes(),
              1e3 * active.sim->next_dt());
  EXPECT_LE(elements, child ? 50000u : 150000u);  // the issue's sizes
}

TEST_P(BundledModel, HasTheNamedReferencePointsAndTwentyMusclesPerSideInNeckAndLumbarSpine) {
  const Loaded& l = load(GetParam());
  for (const char* name : {"HEAD_CG", "NASION", "FOREHEAD", "TRAGION_L", "TRAGION_R", "T1", "T8", "T12", "STERNUM_UPPER",
                           "STERNUM_MID", "STERNUM_LOWER", "SPINE_UPPER", "SPINE_MID", "SPINE_LOWER", "H_POINT"})
    EXPECT_TRUE(l.named.count(name)) << name;
  // a muscle is a part of *MAT_MUSCLE trusses (a chain through via points is one muscle); a neck
  // muscle reaches above C7/T1, a lumbar one below the L3/L4 level; sides by y
  const double z_c7 = l.at("C7_T1")[2], z_l34 = l.at("L3_L4")[2];
  std::map<int, std::array<double, 3>> span;  // part index -> max z, min z, sum y
  for (std::size_t e = 0; e < l.model.beams.size(); ++e) {
    const int pi = l.model.beams.part_index[e];
    const Part& p = l.model.parts[static_cast<std::size_t>(pi)];
    if (l.model.materials[static_cast<std::size_t>(p.material_index)].keyword.find("MUSCLE") == std::string::npos) continue;
    auto [it, fresh] = span.try_emplace(pi, std::array<double, 3>{-1e30, 1e30, 0.0});
    for (int a = 0; a < 2; ++a) {
      const Vec3 x = l.x(l.model.beams.nodes[e][static_cast<std::size_t>(a)]);
      it->second[0] = std::max(it->second[0], x[2]);
      it->second[1] = std::min(it->second[1], x[2]);
      it->second[2] += x[1];
    }
  }
  std::map<std::string, int> count;
  for (const auto& [pi, sp] : span) {
    const std::string side = sp[2] > 0 ? "L" : "R";
    if (sp[0] > z_c7) ++count["neck_" + side];
    if (sp[1] < z_l34) ++count["lumbar_" + side];
  }
  std::printf("%s muscles: neck %d/%d, lumbar %d/%d (left/right)\n", GetParam(), count["neck_L"], count["neck_R"],
              count["lumbar_L"], count["lumbar_R"]);
  for (const char* k : {"neck_L", "neck_R", "lumbar_L", "lumbar_R"}) EXPECT_GE(count[k], 20) << k;  // the issue's 20
}


// The moment a muscle part exerts at full excitation on the body above a spinal level: its force
// Fmax = PIS A (*MAT_MUSCLE with constant SVS, SVR: no force-length or -velocity factor) along the truss
// of its chain that crosses the level's height, pulling the upper end down the chain, about the joint
// centre. kN mm = N m. Empty when the part does not cross the level.
struct FullPull {
  Vec3 moment;  // kN mm = N m
  double fmax;  // kN
};
std::optional<FullPull> full_pull(const Loaded& l, int part_index, const Vec3& joint) {
  const Part& p = l.model.parts[static_cast<std::size_t>(part_index)];
  const double area = l.model.beam_sections[static_cast<std::size_t>(p.section_index)].a;
  const double pis = std::get<MatMuscleParams>(l.model.materials[static_cast<std::size_t>(p.material_index)].params).pis;
  for (std::size_t e = 0; e < l.model.beams.size(); ++e) {
    if (l.model.beams.part_index[e] != part_index) continue;
    Vec3 a = l.x(l.model.beams.nodes[e][0]), b = l.x(l.model.beams.nodes[e][1]);
    if ((a[2] - joint[2]) * (b[2] - joint[2]) >= 0) continue;
    if (a[2] < b[2]) std::swap(a, b);
    const double len = std::sqrt(std::pow(b[0] - a[0], 2) + std::pow(b[1] - a[1], 2) + std::pow(b[2] - a[2], 2));
    Vec3 f, r;
    for (int i = 0; i < 3; ++i) f[i] = pis * area * (b[i] - a[i]) / len, r[i] = a[i] - joint[i];
    return FullPull{{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]}, pis * area};
  }
  return std::nullopt;
}

// The cervical (C4 against T1) and lumbar (T12 against the pelvis) controllers drive table rows: a
// flexion-extension row (AXIS 2, DIR +1 flexors, -1 extensors) and a lateral-bending row (AXIS 1, DIR +1
// right side, -1 left side). At the level each controller spans (C7/T1, L3/L4), every driven muscle
// crossing it must turn the upper body the way its rows say, with a moment arm of at least 4 mm (scaled
// with stature) in the sagittal plane: an "extensor" whose line passes through the joint would make
// the controller push on nothing. And the extensors driven there (table and head-in-space rows) must
// hold the body above the level flexed 30 degrees against gravity, as a seated person can.
TEST_P(BundledModel, DrivenMusclesPullAsTheirRowsSayAndHoldThirtyDegreesOfFlexion) {
  const Loaded& l = load(GetParam());
  const double s = l.inputs["stature"].get<double>() / 1750.0;
  struct Level {
    int controller;
    const char* joint;
    std::set<int> above;  // segment sets above the level
  };
  for (const Level& lv : {Level{2, "C7_T1", {1}}, Level{3, "L3_L4", {1, 2, 11, 12, 13, 21, 22, 23}}}) {
    const Vec3 j = l.at(lv.joint);
    std::map<int, int> rows_checked;  // AXIS component -> rows
    std::set<int> extensors;          // driven part indices with an extension moment here
    double extension = 0;
    for (const PostureController& c : l.model.controllers.pid)
      for (const ControlledMuscle& row : c.muscles) {
        const std::optional<FullPull> pull = full_pull(l, row.part_index, j);
        if (!pull) continue;
        const Vec3& m = pull->moment;
        if (m[1] < 0 && extensors.insert(row.part_index).second) extension -= m[1];
        if (c.id != lv.controller) continue;
        const std::string& name = l.model.parts[static_cast<std::size_t>(row.part_index)].title;
        ASSERT_TRUE(row.axis == 0 || row.axis == 1) << name;
        EXPECT_GT(row.dir * m[static_cast<std::size_t>(row.axis)], 0.0) << name << " axis " << row.axis + 1;
        if (row.axis == 1) {
          EXPECT_GE(std::abs(m[1]) / pull->fmax, 4.0 * s) << name << ": sagittal moment arm (mm)";
        }
        ++rows_checked[row.axis];
      }
    EXPECT_GE(rows_checked[0], 10) << lv.joint;  // lateral rows: both sides' muscles crossing the level
    EXPECT_GE(rows_checked[1], 10) << lv.joint;
    // the gravity moment of the body above the level when it is flexed 30 degrees forward about the joint
    const MassMoment mm = segment_mass(l, lv.above);
    const Vec3 c = mm.centre();
    const double dx = c[0] - j[0], dz = c[2] - j[2], q = M_PI / 6;
    const double lever = dx * std::cos(q) + dz * std::sin(q);
    const double gravity = mm.m * 9.81e-3 * lever;  // kg mm/ms^2 mm = N m
    std::printf("%s %s: extensors %.2f N m at full excitation; gravity flexed 30 deg %.2f N m (%.2f kg, lever %.1f mm)\n",
                GetParam(), lv.joint, extension, gravity, mm.m, lever);
    EXPECT_GT(extension, gravity) << lv.joint;
  }
}

// The active files put a joint torque actuator (*HBM_CONTROLLER_TORQUE) at every spinal joint, OC/C1
// to L5/S1, and at each hip: on the body above, reacting on the one below, about all three axes. Each
// must be stiffer than gravity's destabilising stiffness m g h of what it carries (everything above the
// joint's height, at distance h from the joint; a hip half of it), or the column above it would fall
// over from its settled posture.
TEST_P(BundledModel, ActiveFilesHoldEverySpinalLevelStifferThanGravity) {
  const Loaded& l = load(GetParam());
  const std::vector<double>& mass = l.sim->nodal_mass();
  const RigidBodies& rb = l.sim->rigid_bodies();
  // the spine from the top (hbm_meshes/generator/parts.py): head, C1-C7, T1-T12, L1-L5, pelvis
  std::vector<int> chain = {1};
  for (int k = 21; k <= 27; ++k) chain.push_back(k);
  for (int k = 31; k <= 42; ++k) chain.push_back(k);
  for (int k = 51; k <= 55; ++k) chain.push_back(k);
  chain.push_back(11);
  std::set<int> held;  // part ids of the bodies the actuators turn
  std::set<int> hips;  // femur part ids the pelvis is held on
  for (const TorqueActuator& ta : l.model.controllers.torque) {
    const bool hip = part_id(l.model, ta.part_index) == 11;  // the pelvis, held on a femur (108, 208)
    const JointStiffness* js = nullptr;
    for (const JointStiffness& j : l.model.rigid.joint_stiffnesses)
      if ((j.part_a == ta.part_index && j.part_b == ta.prox_part_index) ||
          (j.part_b == ta.part_index && j.part_a == ta.prox_part_index))
        js = &j;
    ASSERT_NE(js, nullptr) << ta.title << ": not at a joint";
    ASSERT_GE(js->joint_index, 0) << ta.title;
    const Vec3 centre = l.x(l.model.rigid.joints[static_cast<std::size_t>(js->joint_index)].nodes[0]);
    if (hip) {
      hips.insert(part_id(l.model, ta.prox_part_index));
    } else {
      const auto k = std::find(chain.begin(), chain.end(), part_id(l.model, ta.part_index));
      ASSERT_TRUE(k != chain.end() && k + 1 != chain.end()) << ta.title;
      EXPECT_EQ(part_id(l.model, ta.prox_part_index), *(k + 1)) << ta.title << ": reacts on the body below";
    }
    MassMoment above;
    for (std::size_t n = 0; n < mass.size(); ++n)
      if (l.x(static_cast<int>(n))[2] > centre[2]) above.add(mass[n], l.x(static_cast<int>(n)));
    for (std::size_t b = 0; b < rb.size(); ++b)
      if (!rb.body(b).parts.empty() && part_id(l.model, rb.body(b).parts[0]) != 900 && rb.body(b).centre0[2] > centre[2])
        above.add(rb.body(b).mass, rb.body(b).centre0);
    const Vec3 c = above.centre();
    const double h = std::sqrt(std::pow(c[0] - centre[0], 2) + std::pow(c[1] - centre[1], 2) + std::pow(c[2] - centre[2], 2));
    const double mgh = (hip ? 0.5 : 1.0) * above.m * 9.81e-3 * h;  // kN mm per rad = N m per rad; two hips share
    for (const TorqueAxis& ax : ta.axis) {
      EXPECT_TRUE(ax.active) << ta.title;
      EXPECT_GT(ax.kp, mgh) << ta.title;
      EXPECT_GT(ax.kd, 0.0) << ta.title;
    }
    if (!hip) held.insert(part_id(l.model, ta.part_index));
  }
  const std::set<int> spine(chain.begin(), chain.end() - 1);  // every body but the pelvis
  EXPECT_EQ(held, spine);
  EXPECT_EQ(hips, (std::set<int>{108, 208}));
  EXPECT_EQ(l.model.controllers.torque.size(), spine.size() + 2);  // one per level and one per hip
}

// An isolated chain of the skeleton (hbm_meshes/generator/flexion.py: the model's joint cards, no flesh
// or muscles, light bodies so that the chain is quasi-static), its top body rotated quasi-statically by
// `angle` about y from its fixed bottom body. With no other load every level carries the same moment, so
// each level's angle must sit where its own moment-angle curve gives that common moment: a level with a
// wrong curve, axis or sign would take a different share. `chain` lists the part ids bottom to top.
void check_isolated_chain(const char* model, const char* deck, const std::vector<int>& chain, double angle) {
  ReadOptions strict;
  strict.strict = true;
  const Model m = read_deck(kMeshes + model + "/" + deck, strict);
  Simulation sim(m);
  while (!sim.finished()) sim.step();
  const RigidBodies& rb = sim.rigid_bodies();
  auto part = [&](int id) {
    for (std::size_t i = 0; i < m.parts.size(); ++i)
      if (m.parts[i].id == id) return static_cast<int>(i);
    return -1;
  };
  double sum = 0, mean = 0;
  std::vector<double> moments;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const int a = part(chain[k]), b = part(chain[k + 1]);
    const Mat3& ra = rb.rotation(rb.body_of_part(a));
    const Mat3& rbb = rb.rotation(rb.body_of_part(b));
    const double theta = rotation_vector(matmul(transpose(ra), rbb))[1];  // relative flexion, the lower body's axes
    const JointStiffness* js = nullptr;
    for (const JointStiffness& j : m.rigid.joint_stiffnesses)
      if ((j.part_a == a && j.part_b == b) || (j.part_a == b && j.part_b == a)) js = &j;
    ASSERT_NE(js, nullptr) << chain[k] << "-" << chain[k + 1];
    ASSERT_GE(js->lcid[1], 0);
    const double moment = m.curves[static_cast<std::size_t>(js->lcid[1])](theta);  // kN mm = N m
    std::printf("%s %s level %d-%d: %.3f deg, %.4f N m\n", model, deck, chain[k], chain[k + 1], theta * 180.0 / M_PI,
                moment);
    sum += theta;
    moments.push_back(moment);
    mean += moment / static_cast<double>(chain.size() - 1);
  }
  EXPECT_NEAR(sum, angle, 1e-6) << deck;  // the levels' rotations add up to the top body's prescribed rotation
  EXPECT_GT(mean * angle, 0.0) << deck;   // flexion resisted by a flexion moment
  // 0.5 %: the levels' residual damping moments and the joints' penalty play at the end of the hold
  // (measured spread below 0.1 %)
  for (double mk : moments) EXPECT_NEAR(mk, mean, 0.005 * std::abs(mean)) << deck;
}

// The head-neck: head, C1-C7 on a fixed T1, the head turned +/-0.5 rad.
TEST_P(BundledModel, IsolatedHeadNeckLevelsFollowTheirMomentAngleCurves) {
  const std::vector<int> chain = {31, 27, 26, 25, 24, 23, 22, 21, 1};  // T1, C7 .. C1, head
  check_isolated_chain(GetParam(), "headneck_flexion.k", chain, 0.5);
  check_isolated_chain(GetParam(), "headneck_extension.k", chain, -0.5);
}

// The thoracolumbar spine: T1-T12, L1-L5 on a fixed pelvis, T1 turned +/-0.3 rad.
TEST_P(BundledModel, IsolatedThoracolumbarLevelsFollowTheirMomentAngleCurves) {
  std::vector<int> chain = {11};  // pelvis, L5 .. L1, T12 .. T1
  for (int k = 55; k >= 51; --k) chain.push_back(k);
  for (int k = 42; k >= 31; --k) chain.push_back(k);
  check_isolated_chain(GetParam(), "spine_flexion.k", chain, 0.3);
  check_isolated_chain(GetParam(), "spine_extension.k", chain, -0.3);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModel, ::testing::Values("child6", "adult50m", "adult50f"));

}  // namespace
}  // namespace hbm
