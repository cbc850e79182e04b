#pragma once
// Injury criteria on histories: resultant, HIC, 3 ms clip, BrIC, head excursion, Nij, VC,
// chest deflection, THOR-like Rmax and the rIRV normaliser. Formulas and constants:
// shared/reference/physics-digest.md §7.2-7.4 (each function names its section);
// docs/theory/injury-criteria.md. Inputs in SI (s, m, N, N·m, rad/s) except
// HIC and the clip, which take the acceleration in g.

#include <array>
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hbm {

using Vec3 = std::array<double, 3>;

/// sqrt(x² + y² + z²) per sample; the three channels must have the same length.
std::vector<double> resultant(std::span<const double> x, std::span<const double> y, std::span<const double> z);

// ---- Head (§7.2) ----------------------------------------------------------------

inline constexpr double kHic15Window = 0.015;  ///< s
inline constexpr double kHic36Window = 0.036;  ///< s

/// HIC and the window that gives it (t1, t2 in s; value 0 and t1 = t2 = t[0] when no window has a positive mean).
struct HicResult {
  double value = 0, t1 = 0, t2 = 0;
};
/// Exact HIC: max over all sample pairs t1 < t2 with t2 - t1 <= max_window of
/// (t2 - t1)·[∫a dt / (t2 - t1)]^2.5, the integral by the trapezoid rule of the sampled
/// curve (any time spacing). a in g, t in s. O(n·w), w = samples per window.
HicResult hic(std::span<const double> t, std::span<const double> a_g, double max_window);

/// Exceedance level and where it was found.
struct ClipResult {
  double level = 0;
  double t1 = 0, t2 = 0;  ///< single: the interval; cumulative: first and last time at or above the level
};
/// Cumulative clip ("C", §7.2): the largest level L such that the curve (linear between
/// samples) is at or above L for a total time >= duration (3 ms by default).
ClipResult clip_cumulative(std::span<const double> t, std::span<const double> a, double duration = 0.003);
/// Single-peak clip ("S", §7.2): the largest level exceeded continuously for >= duration.
ClipResult clip_single(std::span<const double> t, std::span<const double> a, double duration = 0.003);

/// BrIC critical angular velocities (rad/s) about x, y, z (Takhounts 2013, §7.2).
struct BricCritical {
  double wx, wy, wz;
};
inline constexpr BricCritical kBricMps{66.30, 53.80, 41.50};
inline constexpr BricCritical kBricCsdm{66.20, 59.10, 44.25};
inline constexpr BricCritical kBricAverage{66.25, 56.45, 42.87};  ///< the default
/// BrIC = sqrt(Σ (max|ω_k| / ω_kC)²), each axis its own channel (rad/s).
double bric(std::span<const double> wx, std::span<const double> wy, std::span<const double> wz,
            const BricCritical& critical = kBricAverage);

/// Vehicle (or seat) frame of a head excursion: forward, lateral and vertical unit axes, given by
/// their global components at t = 0 (when the frame turns with a reference rigid body, the axes
/// are fixed in that body, which coincides with the global axes at t = 0).
struct ExcursionFrame {
  Vec3 forward{1, 0, 0}, lateral{0, 1, 0}, vertical{0, 0, 1};
};
/// Each axis normalised; they must be mutually orthogonal (|e_i · e_j| <= 1e-6 after
/// normalising) and non-zero, else std::invalid_argument naming the axes.
ExcursionFrame checked_excursion_frame(const ExcursionFrame& frame);

struct ExcursionPeak {
  double value = 0, t = 0;
};
/// Head excursion (§7.2 [M]): e(t) = E^T [Q(t)^T p(t) - Q(0)^T p(0)], p = head - reference,
/// Q the reference body's rotation (global = Q body; identity for a fixed frame), E the frame axes.
/// forward: the largest e_forward (>= 0: the motion along +forward; 0 at t0); lateral and
/// vertical: the e component of largest magnitude, with its sign; resultant: max |e|.
struct ExcursionResult {
  ExcursionPeak forward, lateral, vertical, resultant;
  std::array<std::vector<double>, 4> series;  ///< e_forward, e_lateral, e_vertical, |e| per sample
};
/// head, reference: positions per sample (reference empty: the global origin); rotation: Q per
/// sample, row-major (empty: the fixed frame). All the same length as t.
ExcursionResult head_excursion(std::span<const double> t, std::span<const Vec3> head, std::span<const Vec3> reference,
                               std::span<const std::array<double, 9>> rotation, const ExcursionFrame& frame);

// ---- Neck (§7.3) ----------------------------------------------------------------

/// Nij intercepts: axial force (N) and occipital-condyle moment (N·m) by sign.
struct NijIntercepts {
  double fz_tension, fz_compression, my_flexion, my_extension;
};
/// By name: hybrid3_50m, hybrid3_5f, hybrid3_5f_oop, thor, hybrid3_6yo, hybrid3_3yo,
/// crabi_12m (table §7.3; the child rows are [M] in the digest). Unknown -> invalid_argument.
NijIntercepts nij_intercepts(std::string_view dummy);
/// Upper-neck load cell to occipital condyle lever (m): Hybrid III 50M/5F (§7.3).
inline constexpr double kNijCondyleOffsetHybrid3 = 0.01778;

/// The largest value of one mode and when it occurred.
struct NijPeak {
  double value = 0, t = 0;
};
struct NijResult {
  NijPeak nte, ntf, nce, ncf;  ///< tension/compression x extension/flexion
  NijPeak max;                 ///< largest of the four
  std::vector<double> series;  ///< Nij(t) of the quadrant each sample is in
};
/// Nij(t) = |Fz|/Fzc + |My_OC|/Myc with My_OC = My - Fx·d (§7.3), quadrant from the
/// signs of Fz (> 0 tension) and My_OC (> 0 flexion); zero counts as tension / flexion.
/// fx may be empty only when condyle_offset is 0 (no correction).
NijResult nij(std::span<const double> t, std::span<const double> fx, std::span<const double> fz,
              std::span<const double> my, const NijIntercepts& intercepts,
              double condyle_offset = kNijCondyleOffsetHybrid3);

// ---- Chest (§7.4) ---------------------------------------------------------------

/// VC scale factor SF and deformation constant DC (m).
struct VcConstants {
  double scale, deformation_constant;
};
/// By ISO-MME dummy code (§7.4): H3 HF HM Y6 Y7 YA BS E2 ER S2 WF WS.
VcConstants vc_constants(std::string_view dummy_code);
struct VcResult {
  double value = 0, t = 0;     ///< max of VC(t) (m/s): compression at compressing velocity
  std::vector<double> series;  ///< VC(t); 0 at the first and last two samples (no 5-point stencil there)
};
/// VC(t) = SF · V(t) · D(t)/DC, V by the 5-point stencil of §7.4 on the deflection D (m,
/// compression positive) after a CFC filter of class cfc (180 by default, the usual
/// chest class [M]; 0 = D is already filtered). t uniform.
VcResult viscous_criterion(std::span<const double> t, std::span<const double> deflection, const VcConstants& c,
                           int cfc = 180);

/// Deflection as the loss of distance between two points: |a(0) - b(0)| - |a(t) - b(t)|
/// (compression positive; §7.4 HBM equivalent).
std::vector<double> deflection_distance(std::span<const Vec3> a, std::span<const Vec3> b);
/// Deflection along a fixed unit axis e: ((a - b)(0) - (a - b)(t)) · e (e normalised here).
std::vector<double> deflection_along(std::span<const Vec3> a, std::span<const Vec3> b, const Vec3& axis);

/// Rmax and where: the largest |r_k(t) - r_k(0)| over channels k and time (§7.4,
/// THOR 3D IR-TRACC). Each channel is the history of a chest point relative to its
/// spine reference, in the frame the caller chose (e.g. the local spine frame).
struct RmaxResult {
  double value = 0, t = 0;
  std::size_t channel = 0;
};
RmaxResult rmax(std::span<const double> t, std::span<const std::vector<Vec3>> channels);
/// THOR IR-TRACC point (§7.4): X = δ sinθy + L cosθy cosθz, Y = L sinθz, Z = δ cosθy - L sinθy cosθz.
Vec3 irtracc_point(double length, double theta_y, double theta_z, double delta);

// ---- rIRV (issue 9) -------------------------------------------------------------

/// Injury reference values by criterion name; rIRV = value / IRV.
struct IrvTable {
  std::string name;
  std::map<std::string, double, std::less<>> values;
};
/// The 3-year-old table: HIC 570, head_excursion 0.55 m, Nij 1, lower_neck_Fy 273 N,
/// lower_neck_Fz -1380 N, lower_neck_Mx 16.5 N·m, sternum_displacement 0.034 m, VCmax 0.74 m/s.
IrvTable irv_table_3yo();
/// value / IRV of the named criterion; unknown name or a zero IRV -> invalid_argument.
double rirv(const IrvTable& table, std::string_view criterion, double value);

}  // namespace hbm
