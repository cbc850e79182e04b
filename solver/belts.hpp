#pragma once
// Seat belt devices between element passes (docs/theory/seatbelts.md):
// sensors, sliprings (capstan friction, length transfer between the two
// strands), retractors (pay-out/reel-in of the first element's unstretched
// length, locking by sensors + TDEL + PULL, force vs pull-out) and
// pretensioners (pull-in, force or energy vs time; springs switched or
// shortened). Runs once per cycle at
// t^{n+1} on x^{n+1}, before the element pass that turns the unstretched
// lengths into forces (elements/seatbelt.hpp).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "elements/seatbelt.hpp"
#include "post/results.hpp"
#include "solver/model.hpp"

namespace hbm {

class SensorSwitches;

class Belts {
 public:
  /// `solids`, `rigid` (a rigid body's nodes, may be null) and the model's SPCs
  /// and prescribed motions tell which belt nodes are free to pass a slipring;
  /// `mass` (the final nodal masses) is kept for the passed elements' steps.
  void setup(const Model& m, const std::vector<std::unique_ptr<StructuralBlock>>& blocks,
             const std::vector<const ElementBlock*>& solids, const std::uint8_t* rigid, const double* mass);
  bool empty() const { return elements_.empty() && pretensioners_.empty() && sensors_.empty(); }
  /// The *SENSOR_SWITCH states the retractors' load limiters (LCFL) read (null: no switch fires).
  void bind_switches(const SensorSwitches* s) { switches_ = s; }
  /// At t^{n+1}: x^{n+1}, v^{n+1/2} (a node passing a slipring moves to the
  /// other strand), a^n (null on the initial pass), the step just taken.
  void update(double time, double dt, double* x, double* v, const double* accel);

  /// /sbtout row (post/sbtout.hpp).
  SbtoutSample sample(double time) const;
  const std::vector<int>& belt_ids() const { return belt_ids_; }
  const std::vector<int>& retractor_ids() const { return retractor_ids_; }
  const std::vector<int>& slipring_ids() const { return slipring_ids_; }
  const std::vector<int>& pretensioner_ids() const { return pretensioner_ids_; }

  // State for tests and output.
  double retractor_pullout(int r) const { return retractors_[r].pullout; }
  bool retractor_locked(int r) const { return retractors_[r].locked; }
  double retractor_lock_time(int r) const { return retractors_[r].lock_time; }
  double slipring_slip(int s) const { return rings_[s].slip; }
  /// The last cycle's dynamic and static coefficients and normal force Fn (LCNFFD / LCNFFS) of slipring s.
  double slipring_mu_dynamic(int s) const { return rings_[s].mu_d; }
  double slipring_mu_static(int s) const { return rings_[s].mu_s; }
  double slipring_normal_force(int s) const { return rings_[s].normal; }
  /// The active LCFL load limit of retractor r (0: none).
  double retractor_load_limit(int r) const { return retractors_[r].lcfl_limit; }
  /// Elements fed off retractor r's spool and not wound back (LFED).
  int retractor_fed(int r) const { return static_cast<int>(retractors_[r].fed.size()); }
  /// Elements passed through slipring s so far.
  int slipring_passes(int s) const { return rings_[s].passes; }
  int pretensioner_state(int p) const { return pretensioners_[p].state; }
  double pretensioner_fire_time(int p) const { return pretensioners_[p].fire_time; }
  /// Net pull-in of a retractor type (1, 4, 5, 8), net shortening of the spring's free length (9).
  double pretensioner_pulled(int p) const { return pretensioners_[p].pulled; }
  bool sensor_fired(int s) const { return sensors_[s].fired; }
  double sensor_fire_time(int s) const { return sensors_[s].fire_time; }
  /// Messages for the user (a strand that reached LMIN at a slipring, once).
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  struct Ref {
    SeatbeltBlock* block = nullptr;
    int local = -1;
    int ring_end = 0;  ///< which end (0: n1, 1: n2) is at the slipring / retractor node
  };
  struct Sensor {
    BeltSensor def;
    bool fired = false;
    double fire_time = 0.0, since = -1.0;  ///< since: start of the present exceedance (-1: none)
  };
  struct Ring {
    BeltSlipring def;
    Ref a, b;
    double slip = 0.0;  ///< unstretched length passed from strand 1 to strand 2
    double rate = 0.0;  ///< slip rate of the last cycle
    int passes = 0;     ///< elements passed through the ring
    bool noted = false;
    Curve fc, fcs;      ///< FC, FCS < 0: the coefficients vs time (empty: the constants)
    Curve nffd, nffs;   ///< LCNFFD, LCNFFS: the coefficient increments vs normal force (empty: none)
    double mu_d = 0.0, mu_s = 0.0, normal = 0.0;  ///< the last cycle's coefficients and normal force
  };
  struct Retractor {
    BeltRetractor def;
    Ref el;
    BeltCurve load, unload;
    double pullout = 0.0;     ///< belt paid out since t = 0 (negative: pulled in)
    double rate = 0.0;        ///< d pullout / dt of the last cycle
    bool locked = false;
    double lock_time = -1.0;
    double count_from = 0.0;  ///< pull-out when TDEL ended (counting PULL)
    bool counting = false;
    double lock_pullout = 0.0, p_max = 0.0, shift = 0.0;  ///< locked: curve origin, largest pull-out, unload shift
    double force = 0.0;
    double force_limit = 0.0;  ///< locked: the belt force cap of a type 5/8 pretensioner's LMTFRC (0: none)
    std::vector<int> stored;   ///< LFED: elements still on the spool, next to come out first (model indices)
    std::vector<int> fed;      ///< elements fed off the spool before the present one, last fed last
    int pretensioner = -1;    ///< acting pretensioner (index), -1: none
    double lcfl_limit = 0.0;  ///< LCFL: the active load limit (0: none yet)
    std::size_t lcfl_next = 0;           ///< FLOPT 0: the next LCFL point to check
    std::vector<double> lcfl_taken;      ///< FLOPT 1, 2: per LCFL point, the fire time of its switch once taken (-1: not yet)
  };
  struct Pretensioner {
    BeltPretensioner def;
    Curve curve;              ///< pull-in (1, 5), force (4) or energy (8) vs time since firing (constant beyond its ends)
    int state = 0;            ///< 0 waiting, 1 acting, 2 done
    double fire_time = 0.0, pulled = 0.0, work = 0.0;  ///< pulled: net pull-in (9: shortening); work: type 8's work on the belt
    StructuralBlock* spring = nullptr;  ///< types 2, 3, 9: the block of the *ELEMENT_DISCRETE spring
    int spring_local = -1;
  };

  void update_sensors(double time, const double* x, const double* accel);
  void update_pretensioners(double time);
  /// SBPRTY 9: this cycle's shortening of the spring's free length.
  void shorten_spring(Pretensioner& p, double time);
  void update_retractor(Retractor& r, double time, double dt, double* x, double* v);
  void update_ring(Ring& s, double time, double dt, double* x, double* v);
  /// Passes strand `from`'s ring element (at LMIN) through ring s to the other
  /// strand; false (nothing changed) when its far node cannot move.
  bool pass_element(Ring& s, int from, double* x, double* v);
  /// LFED: the retractor's element has grown to LFED + LMIN: the next stored
  /// element comes off the spool (false: nothing changed).
  bool feed(Retractor& r, double* x, double* v);
  /// The retractor's element has shrunk to LMIN: it goes back onto the spool.
  bool wind_in(Retractor& r, double* x, double* v);
  /// Whether node n may take position xn and velocity vn (3 each): its SPC'd DOFs must keep
  /// theirs (positions to 1e-9 `scale`, velocities exactly).
  bool may_move(int n, const double* xn, const double* vn, const double* x, const double* v, double scale) const;
  /// Replaces node `from` by `to` in model belt element e (nodes_ and node_elements_).
  void renode(int e, int from, int to);
  /// The belt element other than `e` at node n (-1: none or more than one).
  int other_element(int n, int e) const;
  Ref ref_of(int e, int node) const;
  double length(const Ref& r, const double* x) const;
  /// Earliest firing time of the listed sensors (1e300: none fired).
  double fired_at(const std::vector<int>& sensors) const;

  std::vector<std::pair<SeatbeltBlock*, int>> elements_;  ///< per model belt element: block and local index
  std::vector<Sensor> sensors_;
  std::vector<Ring> rings_;
  std::vector<Retractor> retractors_;
  std::vector<Pretensioner> pretensioners_;
  std::vector<int> belt_ids_, retractor_ids_, slipring_ids_, pretensioner_ids_;
  std::vector<std::array<int, 2>> nodes_;  ///< per model belt element (updated when elements pass a ring)
  std::unordered_map<int, std::vector<int>> node_elements_;  ///< belt elements at each belt node
  std::unordered_map<int, bool> pinned_;  ///< belt nodes that cannot pass a ring (other elements, prescribed, rigid, devices)
  std::unordered_map<int, std::uint8_t> spc_;  ///< SPC DOF bits of belt nodes (a pass must not move a held DOF)
  const double* mass_ = nullptr;
  const SensorSwitches* switches_ = nullptr;
  std::vector<std::string> notes_;
};

}  // namespace hbm
