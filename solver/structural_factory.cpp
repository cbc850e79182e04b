#include "solver/structural_factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include "elements/beam_block.hpp"
#include "elements/beam_bs_block.hpp"
#include "elements/discrete.hpp"
#include "elements/discrete_beam.hpp"
#include "elements/discrete_laws.hpp"
#include "elements/membrane_axes.hpp"
#include "elements/membrane_block.hpp"
#include "elements/muscle_line.hpp"
#include "elements/seatbelt.hpp"
#include "elements/shell_block.hpp"
#include "elements/shell_laws.hpp"
#include "elements/shell_plane_stress.hpp"
#include "elements/shell_fi_block.hpp"
#include "elements/shell_tri_block.hpp"
#include "elements/truss.hpp"
#include "materials/compression_tension/compression_tension.hpp"
#include "materials/plastic_kinematic/plastic_kinematic.hpp"
#include "solver/erosion_setup.hpp"
#include "solver/frames.hpp"
#include "solver/simulation.hpp"

namespace hbm {

namespace {

[[noreturn]] void reject(const Model& m, SourceLoc loc, const std::string& what) {
  throw SetupError(fmt::format("{}: {}", m.where(loc), what));
}

std::string material_name(const Material& mat) {
  return fmt::format("{} {}", mat.keyword.empty() ? "*MAT" : mat.keyword, mat.id);
}

/// A *MAT_ADD_EROSION on the material of an element kind that has no element
/// deletion (membranes, trusses, beams, discrete elements) is rejected by name,
/// never silently ignored (docs/theory/erosion.md).
void reject_add_erosion(const Model& m, const Part& part, const char* kind) {
  if (const AddErosion* ae = find_add_erosion(m, part.material_index))
    reject(m, ae->loc, fmt::format("*MAT_ADD_EROSION {}: element erosion is not implemented for {} (part {}); shells "
                                   "(ELFORM 2, 4, 16) and solids have it",
                                   m.materials[part.material_index].id, kind, part.id));
}

/// The Hill law of a muscle material; a curve it cannot use is an error at the material.
template <class Build>
HillMuscle muscle_law(const Model& m, const Material& mat, Build&& build) {
  try {
    return build();
  } catch (const std::invalid_argument& e) {
    reject(m, mat.loc, fmt::format("{}: {}", material_name(mat), e.what()));
  }
}

std::unique_ptr<StructuralBlock> make_truss(const Model& m, const Part& part, const SectionBeam& sec, int n) {
  const Material& mat = m.materials[part.material_index];
  reject_add_erosion(m, part, "trusses (*SECTION_BEAM ELFORM 3)");
  if (const auto* mu = std::get_if<MatMuscleParams>(&mat.params)) {
    if (!(sec.a > 0.0)) reject(m, sec.loc, fmt::format("*SECTION_BEAM {}: field A: a muscle truss needs its area > 0", sec.id));
    HillMuscle law = muscle_law(m, mat, [&] { return HillMuscle::mat156(*mu, m, sec.a); });
    return std::make_unique<MuscleBlock>(std::move(law), n, mu->rho / mu->sno, sec.a, 1.0 / mu->sno, false,
                                         part.averaged, StructuralKind::truss);
  }
  if (part.averaged)
    reject(m, part.loc, fmt::format("*PART_AVERAGED {}: averaged parts are implemented for *MAT_MUSCLE trusses only "
                                    "(material {})", part.id, material_name(mat)));
  const auto* el = std::get_if<MatElasticParams>(&mat.params);
  if (!el)
    reject(m, mat.loc, fmt::format("{} on truss part {}: trusses (*SECTION_BEAM ELFORM 3) support *MAT_ELASTIC only",
                                   material_name(mat), part.id));
  if (!(sec.a > 0.0)) reject(m, sec.loc, fmt::format("*SECTION_BEAM {}: field A: truss area must be > 0", sec.id));
  return std::make_unique<TrussBlock>(el->rho, el->E, sec.a, n);
}

// Per element of a beam part: the s-axis reference (n3 - n1, or
// beam::default_reference without N3) and the connectivity; rejects zero-length
// beams and orientation nodes on the axis.
void beam_references(const Model& m, const std::vector<int>& elems, std::vector<double>& ref,
                     std::vector<std::int32_t>& conn) {
  const BeamElements& be = m.beams;
  for (int e : elems) {
    const double* x1 = &m.coordinates[3 * static_cast<std::size_t>(be.nodes[e][0])];
    const double* x2 = &m.coordinates[3 * static_cast<std::size_t>(be.nodes[e][1])];
    double r[3], s[3];
    if (be.nodes[e][2] >= 0) {
      const double* x3 = &m.coordinates[3 * static_cast<std::size_t>(be.nodes[e][2])];
      for (int i = 0; i < 3; ++i) r[i] = x3[i] - x1[i];
    } else {
      beam::default_reference(x1, x2, r);
    }
    if (x1[0] == x2[0] && x1[1] == x2[1] && x1[2] == x2[2])
      reject(m, be.loc[e], fmt::format("*ELEMENT_BEAM {}: fields N1/N2: the beam has zero length", be.id[e]));
    if (!beam::initial_director(x1, x2, r, s))
      reject(m, be.loc[e], fmt::format("*ELEMENT_BEAM {}: field N3: the orientation node lies on the beam axis", be.id[e]));
    ref.insert(ref.end(), r, r + 3);
    conn.push_back(be.nodes[e][0]), conn.push_back(be.nodes[e][1]);
  }
}

// *SECTION_BEAM ELFORM 1: Hughes-Liu beam with *MAT_ELASTIC; sets the block's part, elements and connectivity.
std::unique_ptr<StructuralBlock> make_hughes_liu_beam(const Model& m, int part_index, const std::vector<int>& elems) {
  const Part& part = m.parts[part_index];
  const SectionBeam& sec = m.beam_sections[part.section_index];
  reject_add_erosion(m, part, "Hughes-Liu beams (*SECTION_BEAM ELFORM 1)");
  auto bad = [&](const char* field, const std::string& what) {
    reject(m, sec.loc, fmt::format("*SECTION_BEAM {}: field {}: {}", sec.id, field, what));
  };
  if (sec.cst != 0 && sec.cst != 1)
    bad("CST", fmt::format("CST {} is not supported by the Hughes-Liu beam (0 rectangular, 1 tubular are; 2 arbitrary "
                           "cross-sections are not)",
                           sec.cst));
  if (!beam::valid_rule(sec.cst, sec.qr))
    bad("QR/IRID", fmt::format("QR {} is not supported (1-5 are; user rules, QR < 0, are not)", sec.qr));
  if (!(sec.shrf > 0.0)) bad("SHRF", "must be > 0");
  if (!(sec.ts1 > 0.0) || !(sec.ts2 > 0.0))
    bad(sec.ts1 > 0.0 ? "TS2" : "TS1", sec.cst == 1 ? "outer diameter must be > 0" : "thickness in s must be > 0");
  if (sec.cst == 0 && (!(sec.tt1 > 0.0) || !(sec.tt2 > 0.0))) bad(sec.tt1 > 0.0 ? "TT2" : "TT1", "thickness in t must be > 0");
  if (sec.cst == 1 && (!(sec.tt1 >= 0.0 && sec.tt1 < sec.ts1) || !(sec.tt2 >= 0.0 && sec.tt2 < sec.ts2)))
    bad(sec.tt1 >= 0.0 && sec.tt1 < sec.ts1 ? "TT2" : "TT1", "inner diameter must be >= 0 and < the outer diameter");
  if (sec.nsloc != 0.0 || sec.ntloc != 0.0)
    bad(sec.nsloc != 0.0 ? "NSLOC" : "NTLOC", "reference-axis offsets are not implemented (must be 0: the axis through "
                                              "the section centre)");
  if (sec.nsm < 0.0) bad("NSM", "must be >= 0");
  const Material& mat = m.materials[part.material_index];
  const auto* el = std::get_if<MatElasticParams>(&mat.params);
  if (!el)
    reject(m, mat.loc, fmt::format("{} on beam part {}: the Hughes-Liu beam (*SECTION_BEAM ELFORM 1) supports "
                                   "*MAT_ELASTIC only",
                                   material_name(mat), part.id));
  if (!(el->rho > 0.0) || !(el->E > 0.0) || !(el->nu > -1.0 && el->nu < 0.5))
    reject(m, mat.loc, fmt::format("{}: fields RO/E/PR: need RO > 0, E > 0, -1 < PR < 0.5", material_name(mat)));
  // Tapered sections run with the mid-length dimensions (one point along the axis).
  const double ts = 0.5 * (sec.ts1 + sec.ts2), tt = 0.5 * (sec.tt1 + sec.tt2);
  const beam::Section section =
      sec.cst == 0 ? beam::rectangular_section(ts, tt, sec.qr) : beam::tubular_section(ts, tt, sec.qr);
  std::vector<double> ref;
  std::vector<std::int32_t> conn;
  beam_references(m, elems, ref, conn);
  BeamParams p;
  p.rho = el->rho;
  p.nsm = sec.nsm;
  p.shear_factor = sec.shrf;
  const double G = el->E / (2.0 * (1.0 + el->nu));
  auto b = std::make_unique<BeamBlock<beam::BeamElasticLaw>>(beam::BeamElasticLaw{el->E, G}, section, p, std::move(ref));
  b->part_index = part_index;
  b->element_index = elems;
  b->conn = std::move(conn);
  return b;
}

// *SECTION_BEAM ELFORM 2: Belytschko-Schwer resultant beam with *MAT_ELASTIC
// (EA, E ISS, E ITT, G J, G SA; J = 0: ISS + ITT, SA = 0: A).
std::unique_ptr<StructuralBlock> make_resultant_beam(const Model& m, int part_index, const std::vector<int>& elems) {
  const Part& part = m.parts[part_index];
  const SectionBeam& sec = m.beam_sections[part.section_index];
  reject_add_erosion(m, part, "resultant beams (*SECTION_BEAM ELFORM 2)");
  auto bad = [&](const char* field, const std::string& what) {
    reject(m, sec.loc, fmt::format("*SECTION_BEAM {}: field {}: {}", sec.id, field, what));
  };
  if (!(sec.a > 0.0)) bad("A", "cross-section area must be > 0");
  if (!(sec.iss > 0.0)) bad("ISS", "must be > 0");
  if (!(sec.itt > 0.0)) bad("ITT", "must be > 0");
  if (sec.ist != 0.0) bad("IST", "the product moment of inertia is not supported (principal section axes only)");
  if (sec.nsm < 0.0) bad("NSM", "must be >= 0");
  const Material& mat = m.materials[part.material_index];
  const auto* el = std::get_if<MatElasticParams>(&mat.params);
  if (!el)
    reject(m, mat.loc, fmt::format("{} on beam part {}: the resultant beam (*SECTION_BEAM ELFORM 2) supports "
                                   "*MAT_ELASTIC only",
                                   material_name(mat), part.id));
  if (!(el->rho > 0.0) || !(el->E > 0.0) || !(el->nu > -1.0 && el->nu < 0.5))
    reject(m, mat.loc, fmt::format("{}: fields RO/E/PR: need RO > 0, E > 0, -1 < PR < 0.5", material_name(mat)));
  std::vector<double> ref;
  std::vector<std::int32_t> conn;
  beam_references(m, elems, ref, conn);
  const double G = el->E / (2.0 * (1.0 + el->nu));
  beam::Resultant k;
  k.EA = el->E * sec.a;
  k.EIss = el->E * sec.iss;
  k.EItt = el->E * sec.itt;
  k.GJ = G * (sec.j > 0.0 ? sec.j : sec.iss + sec.itt);
  k.GAs = G * (sec.sa > 0.0 ? sec.sa : sec.a);
  beam::Section section;  // no section points: A and I for mass, inertia and the step
  section.area = sec.a, section.iss = sec.iss, section.itt = sec.itt;
  auto b = std::make_unique<BeamBsBlock>(k, section, el->E, G, el->rho, sec.nsm, std::move(ref));
  b->part_index = part_index;
  b->element_index = elems;
  b->conn = std::move(conn);
  return b;
}

DiscreteLaw discrete_law(const Model& m, const Part& part) {
  const Material& mat = m.materials[part.material_index];
  if (const auto* p = std::get_if<MatSpringElasticParams>(&mat.params)) return SpringElastic{p->k};
  if (const auto* p = std::get_if<MatDamperViscousParams>(&mat.params)) return DamperViscous{p->dc};
  if (const auto* p = std::get_if<MatSpringNonlinearElasticParams>(&mat.params)) {
    SpringNonlinearElastic s;
    s.f = SpringCurve(m.curves[p->lcd_curve]);
    if (p->lcr_curve >= 0) s.rate_factor = SpringCurve(m.curves[p->lcr_curve]), s.has_rate = true;
    return s;
  }
  if (const auto* p = std::get_if<MatSpringGeneralNonlinearParams>(&mat.params)) {
    const SpringCurve load(m.curves[p->lcdl_curve]);
    // Without a distinct unloading curve the law is nonlinear elastic on LCDL
    // (an unloading curve equal to LCDL shifted through a point of LCDL is LCDL).
    if (p->lcdu_curve < 0 || p->lcdu_curve == p->lcdl_curve) {
      SpringNonlinearElastic s;
      s.f = load;
      return s;
    }
    const SpringCurve unload(m.curves[p->lcdu_curve]);
    if (!unload.increasing())
      reject(m, mat.loc, fmt::format("{}: field LCDU: the unloading curve (curve {}) must have a force that strictly "
                                     "increases with the deflection (it is shifted through the unloading point)",
                                     material_name(mat), m.curves[p->lcdu_curve].id));
    if (p->beta != 0.0 && !load.non_decreasing())
      reject(m, mat.loc, fmt::format("{}: field BETA = {:g}: hardening (BETA != 0) allows no strain softening; the "
                                     "loading curve LCDL (curve {}) decreases somewhere (BETA = 0 allows it)",
                                     material_name(mat), p->beta, m.curves[p->lcdl_curve].id));
    return SpringHysteretic(load, unload, p->beta, p->tyi, p->cyi);
  }
  reject(m, mat.loc, fmt::format("{} on discrete part {}: *ELEMENT_DISCRETE supports *MAT_SPRING_ELASTIC, "
                                 "*MAT_DAMPER_VISCOUS, *MAT_SPRING_NONLINEAR_ELASTIC and *MAT_SPRING_GENERAL_NONLINEAR",
                                 material_name(mat), part.id));
}

/// *MAT_SPRING_MUSCLE on discrete elements: along n1-n2 only, none of the
/// section's spring options (they would change the law's force).
std::unique_ptr<StructuralBlock> make_discrete_muscle(const Model& m, const Part& part, const MatSpringMuscleParams& p,
                                                      const std::vector<int>& elems) {
  const SectionDiscrete& sec = m.discrete_sections[part.section_index];
  const Material& mat = m.materials[part.material_index];
  const char* bad = sec.dro != 0 ? "DRO" : sec.kd != 0.0 ? "KD" : sec.cl != 0.0 ? "CL" : sec.fd != 0.0 ? "FD"
                    : sec.cdl != 0.0 ? "CDL" : sec.tdl != 0.0 ? "TDL" : nullptr;
  if (bad)
    reject(m, sec.loc, fmt::format("*SECTION_DISCRETE {}: field {}: not implemented for muscles ({} on part {}); "
                                   "leave it 0", sec.id, bad, material_name(mat), part.id));
  const DiscreteElements& d = m.discretes;
  for (int e : elems) {
    if (d.nodes[e][1] < 0)
      reject(m, d.loc[e], fmt::format("*ELEMENT_DISCRETE {}: field N2: a muscle ({}) needs two nodes", d.id[e],
                                      material_name(mat)));
    if (d.vid[e] != 0 || d.offset[e] != 0.0 || d.scale[e] != 1.0)
      reject(m, d.loc[e], fmt::format("*ELEMENT_DISCRETE {}: fields VID/S/OFFSET: orientation, scale and offset are "
                                      "not implemented for muscles ({})", d.id[e], material_name(mat)));
  }
  HillMuscle law = muscle_law(m, mat, [&] { return HillMuscle::mat_s15(p, m); });
  return std::make_unique<MuscleBlock>(std::move(law), static_cast<int>(elems.size()), 0.0, 0.0, p.l0, true, false,
                                       StructuralKind::discrete);
}

std::unique_ptr<StructuralBlock> make_discrete(const Model& m, const Part& part, const std::vector<int>& elems) {
  const SectionDiscrete& sec = m.discrete_sections[part.section_index];
  reject_add_erosion(m, part, "discrete elements (*ELEMENT_DISCRETE)");
  if (const auto* mu = std::get_if<MatSpringMuscleParams>(&m.materials[part.material_index].params))
    return make_discrete_muscle(m, part, *mu, elems);
  if (sec.kd > 0.0 && !(sec.v0 > 0.0))
    reject(m, sec.loc, fmt::format("*SECTION_DISCRETE {}: field V0: the test velocity must be > 0 with KD = {:g}",
                                   sec.id, sec.kd));
  DiscreteOptions opt;
  opt.torsional = sec.dro == 1;
  opt.kd = sec.kd, opt.v0 = sec.v0, opt.cl = sec.cl, opt.fd = sec.fd;
  // CDL/TDL: magnitudes of the compressive / tensile deflection limits, a penalty past them.
  opt.cdl = std::abs(sec.cdl), opt.tdl = std::abs(sec.tdl);
  const DiscreteElements& d = m.discretes;
  std::vector<double> scale, offset;
  std::vector<std::uint8_t> grounded;
  std::map<int, const SdOrientation*> orientations;
  for (const SdOrientation& o : m.sd_orientations) orientations.emplace(o.id, &o);
  std::vector<DiscreteAxis> axis;
  bool oriented = false;
  for (int e : elems) {
    DiscreteAxis ax;
    if (d.vid[e] != 0) {
      const auto it = orientations.find(d.vid[e]);
      if (it == orientations.end())
        reject(m, d.loc[e], fmt::format("*ELEMENT_DISCRETE {}: field VID: orientation {} is not defined", d.id[e],
                                        d.vid[e]));
      const SdOrientation& o = *it->second;
      if (opt.torsional && (o.iop == 1 || o.iop == 3))
        reject(m, o.loc, fmt::format("*DEFINE_SD_ORIENTATION {}: field IOP = {}: a torsional spring (DRO 1, "
                                     "*ELEMENT_DISCRETE {}) turns about a vector (IOP 0 or 2); an axis projected on "
                                     "a plane is not implemented for it",
                                     o.id, o.iop, d.id[e]));
      ax.mode = static_cast<std::uint8_t>(o.iop + 1);
      if (o.iop <= 1) {
        const double l = std::sqrt(o.v[0] * o.v[0] + o.v[1] * o.v[1] + o.v[2] * o.v[2]);
        for (int k = 0; k < 3; ++k) ax.v[k] = o.v[k] / l;
      } else {
        ax.a = o.node1, ax.b = o.node2;
        double l2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          const double dk = m.coordinates[3 * o.node2 + k] - m.coordinates[3 * o.node1 + k];
          l2 += dk * dk;
        }
        if (!(l2 > 0.0))
          reject(m, o.loc, fmt::format("*DEFINE_SD_ORIENTATION {}: fields NID1/NID2: the nodes are coincident (no "
                                       "direction)",
                                       o.id));
      }
      oriented = true;
    }
    axis.push_back(ax);
    if (opt.torsional && ax.mode == 0) {
      // The twist axis is n1-n2: it needs two distinct nodes (a zero-length one needs VID).
      const int n1 = d.nodes[e][0], n2 = d.nodes[e][1];
      double l2 = 0.0;
      for (int k = 0; n2 >= 0 && k < 3; ++k) {
        const double dk = m.coordinates[3 * n2 + k] - m.coordinates[3 * n1 + k];
        l2 += dk * dk;
      }
      if (n2 < 0 || !(l2 > 0.0))
        reject(m, d.loc[e], fmt::format("*ELEMENT_DISCRETE {}: field N2: a torsional spring (DRO 1) needs two nodes "
                                        "at distinct positions (its axis is n1-n2; grounded or zero-length torsional "
                                        "springs need an orientation VID)",
                                        d.id[e]));
    }
    scale.push_back(d.scale[e]);
    offset.push_back(d.offset[e]);
    grounded.push_back(d.nodes[e][1] < 0 ? 1 : 0);
  }
  return std::visit(
      [&](const auto& law) -> std::unique_ptr<StructuralBlock> {
        using L = std::decay_t<decltype(law)>;
        return std::make_unique<DiscreteBlock<L>>(law, scale, offset, grounded, opt,
                                                  oriented ? axis : std::vector<DiscreteAxis>{});
      },
      [&]() {
        DiscreteLaw law = discrete_law(m, part);
        // The limit penalty is scaled on the law's stiffness: a pure damper has none.
        if ((opt.cdl > 0.0 || opt.tdl > 0.0) && std::holds_alternative<DamperViscous>(law))
          reject(m, sec.loc, fmt::format("*SECTION_DISCRETE {}: fields CDL/TDL: deflection limits on a damper "
                                         "(*MAT_DAMPER_VISCOUS, part {}) are not implemented (the limit penalty "
                                         "is scaled on the spring stiffness)",
                                         sec.id, part.id));
        return law;
      }());
}

// ---------------------------------------------------------------- discrete beams (ELFORM 6)

/// One MAT_119/121 degree of freedom from its curve indices (-1: none).
AxisLaw axis_law(const Model& m, int load, int unload, int damp, int scale, int unldopt, double k_unload) {
  AxisLaw a;
  a.unldopt = unldopt;
  a.k_unload = k_unload;
  if (load >= 0) a.stiff = true, a.load = SpringCurve(m.curves[load]);
  a.unload = unload >= 0 ? SpringCurve(m.curves[unload]) : a.load;
  if (damp >= 0) a.damped = true, a.damp = SpringCurve(m.curves[damp]);
  if (scale >= 0) {
    a.scaled = true;
    a.scale = SpringCurve(m.curves[scale]);
    a.scale_max = 0.0;
    for (double y : m.curves[scale].y) a.scale_max = std::max(a.scale_max, std::abs(y));
  }
  return a;
}

double beam_length(const Model& m, int e) {
  const auto& n = m.beams.nodes[e];
  double l2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double dk = m.coordinates[3 * n[1] + k] - m.coordinates[3 * n[0] + k];
    l2 += dk * dk;
  }
  return std::sqrt(l2);
}

/// Whether a discrete beam counts as zero-length (coincident nodes up to round-off).
bool zero_length(const Model& m, int e) {
  const auto& n = m.beams.nodes[e];
  double scale = 1.0;
  for (int k = 0; k < 3; ++k) scale = std::max(scale, std::abs(m.coordinates[3 * n[0] + k]));
  return beam_length(m, e) <= 1e-12 * scale;
}

/// Initial triad of a MAT_119 beam with CID 0: r along n1-n2 and s in the
/// plane of n1, n2, n3 for a finite length; the global axes for zero length.
std::array<double, 9> initial_triad(const Model& m, int e) {
  std::array<double, 9> q{1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (zero_length(m, e)) return q;
  const auto& n = m.beams.nodes[e];
  const std::string id = fmt::format("*ELEMENT_BEAM {}", m.beams.id[e]);
  if (n[2] < 0)
    reject(m, m.beams.loc[e], id + ": field N3: a finite-length 6-DOF discrete beam with CID 0 needs an orientation "
                                   "node n3 for its local s axis");
  const double l = beam_length(m, e);
  double v[3];
  for (int k = 0; k < 3; ++k) {
    q[k] = (m.coordinates[3 * n[1] + k] - m.coordinates[3 * n[0] + k]) / l;
    v[k] = m.coordinates[3 * n[2] + k] - m.coordinates[3 * n[0] + k];
  }
  const double vr = v[0] * q[0] + v[1] * q[1] + v[2] * q[2];
  double ls = 0.0;
  for (int k = 0; k < 3; ++k) q[3 + k] = v[k] - vr * q[k], ls += q[3 + k] * q[3 + k];
  ls = std::sqrt(ls);
  if (!(ls > 1e-9 * std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])))
    reject(m, m.beams.loc[e], id + ": field N3: the orientation node lies on the line n1-n2");
  for (int k = 0; k < 3; ++k) q[3 + k] /= ls;
  q[6] = q[1] * q[5] - q[2] * q[4], q[7] = q[2] * q[3] - q[0] * q[5], q[8] = q[0] * q[4] - q[1] * q[3];
  return q;
}

/// The coordinate system of a discrete-beam section with CID != 0 (nullptr for CID 0).
const CoordinateSystem* section_system(const Model& m, const SectionBeam& sec, const std::string& sid) {
  if (sec.cid == 0) return nullptr;
  const auto& all = m.rigid.coordinate_systems;
  if (sec.cid_index < 0 || static_cast<std::size_t>(sec.cid_index) >= all.size())
    reject(m, sec.loc, fmt::format("{}: field CID: coordinate system {} is not defined", sid, sec.cid));
  return &all[static_cast<std::size_t>(sec.cid_index)];
}

/// Initial triad (columns r, s, t) of a MAT_119 beam whose section has a
/// CID: the axes of that system at t = 0 (solver/frames.hpp; for a nodes
/// system rebuilt here from the model's coordinates, as the reader does).
std::array<double, 9> system_triad(const Model& m, const CoordinateSystem& cs) {
  frames::Frame f = frames::initial(cs);
  if (cs.kind == CoordinateSystem::Kind::nodes) {
    CoordinateSystem now = cs;
    now.flag = 1;  // evaluate at the given coordinates
    if (!frames::nodes_frame(now, m.coordinates.data(), f))
      reject(m, cs.loc, fmt::format("*DEFINE_COORDINATE_NODES {}: fields N1/N2/N3: the nodes are coincident or "
                                    "collinear",
                                    cs.id));
  }
  return f.axes;  // rows e1, e2, e3 = columns r, s, t of Q
}

std::unique_ptr<StructuralBlock> make_discrete_beam(const Model& m, const Part& part, const SectionBeam& sec,
                                                    const std::vector<int>& elems, std::vector<std::string>& notes) {
  const Material& mat = m.materials[part.material_index];
  reject_add_erosion(m, part, "discrete beams (*SECTION_BEAM ELFORM 6)");
  const std::string sid = fmt::format("*SECTION_BEAM {}", sec.id);
  const std::string mid = material_name(mat);
  const CoordinateSystem* cs = section_system(m, sec, sid);
  if (cs && !std::holds_alternative<MatGeneralNonlinear6dofParams>(mat.params))
    reject(m, sec.loc, fmt::format("{}: field CID: a local system (CID {}) is implemented for "
                                   "*MAT_GENERAL_NONLINEAR_6DOF_DISCRETE_BEAM only; {} acts along n1-n2 (CID 0)",
                                   sid, sec.cid, mid));
  if (cs && std::abs(sec.scoor) == 2)
    reject(m, sec.loc, fmt::format("{}: field SCOOR: SCOOR {} (r re-aligned with n1-n2) with a local system (CID {}) "
                                   "is not implemented (SCOOR -1, 0, 1 are)",
                                   sid, sec.scoor, sec.cid));
  if (sec.rrcon != 0.0 || sec.srcon != 0.0 || sec.trcon != 0.0)
    reject(m, sec.loc, sid + ": fields RRCON/SRCON/TRCON: rotational constraints are not implemented (must be 0)");
  if (!(std::abs(sec.scoor) <= 2))
    reject(m, sec.loc, fmt::format("{}: field SCOOR: SCOOR {} is not implemented (-2 to 2 are)", sid, sec.scoor));
  DiscreteBeamSection s;
  s.mass = mat.density() * sec.vol;
  s.inertia = sec.iner;
  s.scoor = sec.scoor;
  if (cs && cs->kind == CoordinateSystem::Kind::nodes && cs->flag == 1) {
    s.frame_nodes = cs->nodes;
    s.frame_dir = frames::dir_index(cs->dir);
  }
  const int n = static_cast<int>(elems.size());
  auto common_1dof = [&](int unldopt, double dampf) {
    // Per the manual DAMPF (stability damping) acts only with a local system (CID != 0); its formula is not
    // documented, so it is not computed: said once per material (docs/theory/structural.md).
    if (dampf != 0.0 && cs)
      notes.push_back(fmt::format("{}: DAMPF {:g} (stability damping, active with the local system CID {} of {}) is "
                                  "read but not computed: the beam has no damping besides its damping curves",
                                  mid, dampf, sec.cid, sid));
    if (unldopt == 3)
      reject(m, mat.loc, mid + ": field UNLDOPT: UNLDOPT 3 (quadratic unloading to a permanent set) is not implemented "
                               "(0, 1, 2 are)");
  };
  if (const auto* p = std::get_if<MatGeneralNonlinear6dofParams>(&mat.params)) {
    common_1dof(p->unldopt, p->dampf);
    if (p->iflag != 0)
      reject(m, mat.loc, mid + ": field IFLAG: the strain formulation (IFLAG 1) is not implemented (IFLAG 0 is)");
    static constexpr const char* tnames[6] = {"UTFAILR", "UTFAILS", "UTFAILT", "WTFAILR", "WTFAILS", "WTFAILT"};
    static constexpr const char* cnames[6] = {"UCFAILR", "UCFAILS", "UCFAILT", "WCFAILR", "WCFAILS", "WCFAILT"};
    for (int k = 0; k < 6; ++k) {
      if (p->tfail[k] != 0.0)
        reject(m, mat.loc, fmt::format("{}: field {}: failure is not implemented (must be 0)", mid, tnames[k]));
      if (p->cfail[k] != 0.0)
        reject(m, mat.loc, fmt::format("{}: field {}: failure is not implemented (must be 0)", mid, cnames[k]));
    }
    if (p->fcrit != 0.0) reject(m, mat.loc, mid + ": field FCRIT: failure is not implemented (must be 0)");
    std::array<AxisLaw, 6> laws;
    bool rotations = false;
    for (int k = 0; k < 6; ++k) {
      const double ku = k < 3 ? p->kt : p->kr;
      if (p->unldopt == 2 && p->curve[k] >= 0 && !(ku > 0.0))
        reject(m, mat.loc, fmt::format("{}: field {}: UNLDOPT 2 needs an unloading stiffness > 0", mid, k < 3 ? "KT" : "KR"));
      laws[k] = axis_law(m, p->curve[k], p->curve[6 + k], p->curve[12 + k], p->curve[18 + k], p->unldopt, ku);
      if (k >= 3 && (laws[k].stiff || laws[k].damped)) rotations = true;
    }
    if (rotations && !(sec.iner > 0.0))
      reject(m, sec.loc, sid + ": field INER: must be > 0 when the material has rotational curves (the nodes' "
                               "rotational inertia)");
    std::vector<double> q;
    for (int e : elems) {
      if (std::abs(sec.scoor) == 2 && zero_length(m, e))
        reject(m, m.beams.loc[e], fmt::format("*ELEMENT_BEAM {}: SCOOR +-2 (r along n1-n2) needs a finite length",
                                              m.beams.id[e]));
      const auto t = cs ? system_triad(m, *cs) : initial_triad(m, e);
      q.insert(q.end(), t.begin(), t.end());
    }
    return std::make_unique<DiscreteBeam6Block>(laws, p->initial, s, std::move(q));
  }
  // Axial laws act along n1-n2: they need a finite length.
  for (int e : elems)
    if (zero_length(m, e))
      reject(m, m.beams.loc[e], fmt::format("*ELEMENT_BEAM {}: a zero-length discrete beam with {} needs a local "
                                            "system (CID), which is not implemented",
                                            m.beams.id[e], mid));
  if (const auto* p = std::get_if<MatGeneralNonlinear1dofParams>(&mat.params)) {
    common_1dof(p->unldopt, p->dampf);
    if (p->utfail != 0.0) reject(m, mat.loc, mid + ": field UTFAIL: failure is not implemented (must be 0)");
    if (p->ucfail != 0.0) reject(m, mat.loc, mid + ": field UCFAIL: failure is not implemented (must be 0)");
    if (p->unldopt == 2 && !(p->k > 0.0)) reject(m, mat.loc, mid + ": field K: UNLDOPT 2 needs an unloading stiffness > 0");
    AxialGeneral law{axis_law(m, p->curve[0], p->curve[1], p->curve[2], p->curve[3], p->unldopt, p->k), p->iu};
    return std::make_unique<AxialDiscreteBeamBlock<AxialGeneral>>(law, s, n);
  }
  if (const auto* p = std::get_if<MatCableDiscreteBeamParams>(&mat.params)) {
    if (p->tmaxf0 != 0.0)
      reject(m, mat.loc, mid + ": field TMAXF0: releasing the pre-tension after a hold time is not implemented "
                               "(must be 0: F0, ramped over TRAMP, acts throughout)");
    AxialCable law;
    law.law.e = p->e;
    law.law.area = sec.ca;
    law.law.f0 = p->f0;
    law.law.tramp = p->tramp;
    law.offset = sec.offset;
    if (p->lcid_curve >= 0) law.law.curve = true, law.law.stress = SpringCurve(m.curves[p->lcid_curve]);
    if ((law.law.curve || p->e > 0.0) && !(sec.ca > 0.0))
      reject(m, sec.loc, sid + ": field CA: the cable area must be > 0 (E > 0 or LCID)");
    for (int e : elems)
      if (!(beam_length(m, e) - sec.offset > 0.0))
        reject(m, m.beams.loc[e], fmt::format("*ELEMENT_BEAM {}: initial length minus OFFSET ({:g}) must be > 0",
                                              m.beams.id[e], sec.offset));
    return std::make_unique<AxialDiscreteBeamBlock<AxialCable>>(law, s, n);
  }
  reject(m, mat.loc, fmt::format("{} on discrete beam part {}: discrete beams (*SECTION_BEAM ELFORM 6) support "
                                 "*MAT_GENERAL_NONLINEAR_6DOF_DISCRETE_BEAM, *MAT_GENERAL_NONLINEAR_1DOF_DISCRETE_BEAM "
                                 "and *MAT_CABLE_DISCRETE_BEAM",
                                 mid, part.id));
}

}  // namespace

std::vector<double> shell_thicknesses(const Model& m, const SectionShell& sec, const std::vector<int>& elems) {
  std::vector<double> t;
  for (int e : elems) {
    const auto& te = m.shells.thickness[e];
    const auto& tt = te[0] > 0 ? te : sec.t;
    // Nodal thicknesses enter as their mean (no thickness variation over the element).
    const bool tri = m.shells.nodes[e][3] == m.shells.nodes[e][2];
    const double mean = tri ? (tt[0] + tt[1] + tt[2]) / 3.0 : 0.25 * (tt[0] + tt[1] + tt[2] + tt[3]);
    if (!(mean > 0.0))
      reject(m, m.shells.loc[e], fmt::format("*ELEMENT_SHELL {}: thickness must be > 0", m.shells.id[e]));
    t.push_back(mean);
  }
  return t;
}

namespace {

/// IHQ and QM of a shell or membrane part: its *HOURGLASS, else *CONTROL_HOURGLASS.
/// Shells (BT, ELFORM 2) take 1-5 and 8: IHQ 8 is LS-DYNA's full-projection
/// warping stiffness of ELFORM 9/16/-16 only ("only shell forms 9, 16 and -16
/// use the warping stiffness invoked by IHQ = 8"); for BT it runs as the
/// stiffness form IHQ 4 (docs/theory/shells.md). Membranes take 1-5.
void shell_hourglass(const Model& m, const Part& part, const char* what, int& ihq, double& qm, bool allow8 = false) {
  ihq = m.control.ihq > 0 ? m.control.ihq : 1;
  qm = m.control.qh;
  if (part.hourglass_index >= 0) {
    const Hourglass& h = m.hourglasses[part.hourglass_index];
    if (h.ihq > 0) ihq = h.ihq;
    qm = h.qm;
  }
  if (ihq == 8 && allow8) ihq = 4;
  if (ihq > 5)
    reject(m, part.loc, fmt::format("*PART {}: hourglass type IHQ {} is not implemented for {} (1-5{} are)", part.id, ihq,
                                    what, allow8 ? " and 8" : ""));
}

/// A fabric stress-strain curve (FORM 4/14/-14) as a SpringCurve; strictly increasing abscissas, >= 2 points.
SpringCurve fabric_curve(const Model& m, const Material& mat, int index, const char* field) {
  const Curve& c = m.curves[index];
  bool ok = c.x.size() >= 2;
  for (std::size_t i = 0; ok && i + 1 < c.x.size(); ++i) ok = c.x[i + 1] > c.x[i];
  if (!ok)
    reject(m, mat.loc, fmt::format("{}: field {}: curve {} needs at least 2 points with strictly increasing strains",
                                   material_name(mat), field, c.id));
  return SpringCurve(c);
}

template <class Law>
std::unique_ptr<StructuralBlock> membrane_block(int elform, Law law, const MembraneParams& p, std::vector<double> t,
                                                std::vector<double> theta = {}, std::vector<double> ref = {}) {
  if (elform == 9)
    return std::make_unique<MembraneBlock<Law, 4>>(std::move(law), p, std::move(t), std::move(theta), std::move(ref));
  return std::make_unique<MembraneBlock<Law, 1>>(std::move(law), p, std::move(t), std::move(theta), std::move(ref));
}

// *SECTION_SHELL ELFORM 5 (Belytschko-Tsay membrane, one point) and 9 (fully
// integrated BT membrane, 2 x 2 points) with *MAT_ELASTIC or *MAT_FABRIC.
std::unique_ptr<StructuralBlock> make_membrane(const Model& m, const Part& part, const SectionShell& sec,
                                               const std::vector<int>& elems) {
  const Material& mat = m.materials[part.material_index];
  reject_add_erosion(m, part, "membranes (*SECTION_SHELL ELFORM 5, 9)");
  MembraneParams p{};
  if (sec.elform == 5) shell_hourglass(m, part, "membranes", p.ihq, p.qm);  // ELFORM 9 needs no hourglass control
  std::vector<double> t = shell_thicknesses(m, sec, elems);
  if (const auto* el = std::get_if<MatElasticParams>(&mat.params)) {
    p.rho = el->rho;
    return membrane_block(sec.elform, membrane::ElasticLaw{el->E, el->nu}, p, std::move(t));
  }
  const auto* fb = std::get_if<MatFabricParams>(&mat.params);
  if (!fb)
    reject(m, mat.loc, fmt::format("{} on membrane part {}: membranes (*SECTION_SHELL ELFORM 5, 9) support "
                                   "*MAT_ELASTIC and *MAT_FABRIC",
                                   material_name(mat), part.id));
  if (fb->aopt != 0.0 && fb->aopt != 2.0 && fb->aopt != 3.0)
    reject(m, mat.loc, fmt::format("{}: field AOPT: AOPT {:g} is not implemented (0, 2, 3 are)", material_name(mat),
                                   fb->aopt));
  const int form = static_cast<int>(fb->form);
  const bool fibres = form == 4 || form == 14 || form == -14;
  if (!fibres && form != 0 && form != 1 && form != 12)
    reject(m, mat.loc, fmt::format("{}: field FORM: FORM {:g} is not implemented (0, 1, 12: linear orthotropic; 4, "
                                   "14, -14: fibre law with curves)",
                                   material_name(mat), fb->form));
  if (fb->cse != 0.0 && fb->cse != 1.0)
    reject(m, mat.loc, fmt::format("{}: field CSE: must be 0 or 1, got {:g}", material_name(mat), fb->cse));
  // The internal fabric of a 2D belt has no longitudinal stiffness (its edges' 1D elements carry it).
  const bool belt_2d = mat.keyword == "*MAT_SEATBELT_2D";
  if (!(fb->ea > 0.0 || (belt_2d && fb->ea == 0.0)) || !(fb->eb > 0.0) || !(fb->gab > 0.0))
    reject(m, mat.loc, fmt::format("{}: fields EA/EB/GAB: must be > 0", material_name(mat)));
  if (!(fb->prba * fb->prba * fb->ea / fb->eb < 1.0))
    reject(m, mat.loc, fmt::format("{}: field PRBA: nu_ab nu_ba = PRBA^2 EA/EB must be < 1", material_name(mat)));
  p.rho = fb->rho;

  // Reference coordinates of each element's node slots: *AIRBAG_REFERENCE_GEOMETRY, else the initial mesh.
  std::vector<int> ref_slot(m.node_ids.size(), -1);
  for (std::size_t k = 0; k < m.airbag_reference.nodes.size(); ++k) ref_slot[m.airbag_reference.nodes[k]] = static_cast<int>(k);
  bool uses_ref = false;
  std::vector<double> ref;
  ref.reserve(12 * elems.size());
  for (int e : elems)
    for (int a = 0; a < 4; ++a) {
      const int n = m.shells.nodes[e][a], k = ref_slot[n];
      const double* x = k >= 0 ? &m.airbag_reference.xyz[3 * k] : &m.coordinates[3 * n];
      uses_ref = uses_ref || k >= 0;
      ref.insert(ref.end(), {x[0], x[1], x[2]});
    }
  if (uses_ref && fb->tsrfac != 0.0)
    reject(m, mat.loc, fmt::format("{}: field TSRFAC: strain restoration from the reference geometry (TSRFAC {:g}) is "
                                   "not implemented (must be 0)",
                                   material_name(mat), fb->tsrfac));

  // Material angle of each element in its reference co-rotational frame (AOPT 0/2/3, BETA).
  membrane::MaterialAxes ax;
  ax.aopt = static_cast<int>(fb->aopt);
  ax.beta = fb->beta * std::numbers::pi / 180.0;
  for (int i = 0; i < 3; ++i) ax.a[i] = fb->a[i], ax.v[i] = fb->v[i];
  std::vector<double> theta;
  for (std::size_t k = 0; k < elems.size(); ++k) {
    const double* X = &ref[12 * k];
    const double xs[4] = {X[0], X[3], X[6], X[9]}, ys[4] = {X[1], X[4], X[7], X[10]}, zs[4] = {X[2], X[5], X[8], X[11]};
    shell::Geometry g;
    double th = 0.0;
    if (!shell::corotational_geometry(xs, ys, zs, g))
      reject(m, m.shells.loc[elems[k]], fmt::format("*ELEMENT_SHELL {}: degenerate {} geometry", m.shells.id[elems[k]],
                                                   uses_ref ? "reference" : "initial"));
    if (!membrane::material_angle(ax, g.e1, g.e2, g.e3, th))
      reject(m, m.shells.loc[elems[k]], fmt::format("*ELEMENT_SHELL {}: {}: the AOPT {} vector is normal to the element, "
                                                   "so it defines no material axis in its plane",
                                                   m.shells.id[elems[k]], material_name(mat), ax.aopt));
    theta.push_back(th);
  }

  if (!fibres && !uses_ref) {
    membrane::FabricLaw law{fb->ea, fb->eb, fb->prba, fb->gab, fb->cse == 1.0};
    return membrane_block(sec.elform, law, p, std::move(t), std::move(theta));
  }
  membrane::FiberLaw law;
  law.ea = fb->ea, law.eb = fb->eb, law.prba = fb->prba, law.gab = fb->gab, law.cse = fb->cse == 1.0;
  if (fb->lca_curve >= 0) law.lca = fabric_curve(m, mat, fb->lca_curve, "LCA"), law.has_a = true;
  if (fb->lcb_curve >= 0) law.lcb = fabric_curve(m, mat, fb->lcb_curve, "LCB"), law.has_b = true;
  auto rate_table = [&](int index, const char* field) {
    membrane::RateTable rt;
    const Table& tb = m.tables[index];
    rt.rates = tb.values;
    for (int c : tb.curve_index) rt.curves.push_back(fabric_curve(m, mat, c, field));
    if (rt.curves.empty() || rt.curves.size() != rt.rates.size())
      reject(m, mat.loc, fmt::format("{}: field {}: table {} has no curves", material_name(mat), field, tb.id));
    return rt;
  };
  if (fb->lca_table >= 0) law.tla = rate_table(fb->lca_table, "LCA"), law.rate_a = law.has_a = true;
  if (fb->lcb_table >= 0) law.tlb = rate_table(fb->lcb_table, "LCB"), law.rate_b = law.has_b = true;
  if (fb->dt < 0.0)
    reject(m, mat.loc, fmt::format("{}: field DT: DT < 0 (strain-rate averaging over the last steps) is not "
                                   "implemented (DT >= 0 is)",
                                   material_name(mat)));
  law.dt_avg = form == -14 ? fb->dt : 0.0;
  if (fb->lcab_curve >= 0) law.lcab = fabric_curve(m, mat, fb->lcab_curve, "LCAB"), law.has_ab = true;
  if (!(law.wave_modulus() > 0.0))
    reject(m, mat.loc, fmt::format("{}: fields LCA/LCB: the curves have no positive slope (no stable time step)",
                                   material_name(mat)));
  return membrane_block(sec.elform, law, p, std::move(t), std::move(theta), uses_ref ? std::move(ref) : std::vector<double>{});
}

/// Calls f(law, rho) with the plane-stress shell law of the part's material
/// (elements/shell_laws.hpp): *MAT_ELASTIC, *MAT_VISCOELASTIC,
/// *MAT_PIECEWISE_LINEAR_PLASTICITY or *MAT_NULL; wrapped in
/// shell::ErodingShellLaw when the law can fail (FAIL, TDEL) or the material
/// has a *MAT_ADD_EROSION. Any shell formulation written against the Law
/// interface of elements/shell_bt.hpp can use it; `what` names the
/// formulation in messages.
template <class F>
auto visit_shell_law(const Model& m, const Part& part, const char* what, F&& f) {
  const Material& mat = m.materials[part.material_index];
  const AddErosion* ae = find_add_erosion(m, part.material_index);
  auto with_erosion = [&](auto law, double rho, bool law_can_fail) {
    using L = decltype(law);
    if (ae) {
      if (ae->voleps != 0.0)
        reject(m, ae->loc, fmt::format("*MAT_ADD_EROSION {}: field VOLEPS: the volumetric strain criterion is not "
                                       "implemented for shells (solids only)",
                                       mat.id));
      if constexpr (!shell::law_carries_stress<L>()) {
        reject(m, ae->loc, fmt::format("*MAT_ADD_EROSION {}: *MAT_NULL shells carry no stress and cannot erode", mat.id));
      } else {
        return f(shell::ErodingShellLaw<L>(std::move(law), erosion_criteria(*ae), true), rho);
      }
    }
    if constexpr (shell::law_carries_stress<L>())
      if (law_can_fail) return f(shell::ErodingShellLaw<L>(std::move(law), ErosionCriteria{}, false), rho);
    return f(std::move(law), rho);
  };
  try {
    if (const auto* el = std::get_if<MatElasticParams>(&mat.params))
      return with_erosion(shell::ShellElasticLaw{el->E, el->nu}, el->rho, false);
    if (const auto* ve = std::get_if<MatViscoelasticParams>(&mat.params))
      return with_erosion(shell::ShellViscoelasticLaw(Viscoelastic(*ve)), ve->rho, false);
    if (const auto* pl = std::get_if<MatPiecewiseLinearPlasticityParams>(&mat.params)) {
      if (pl->vp == 1.0 && (pl->c > 0.0 || pl->p > 0.0 || pl->lcsr_curve >= 0 || pl->lcss_table >= 0))
        throw std::invalid_argument("field VP: VP = 1 (viscoplastic rate form) is not implemented for shells");
      shell::ShellPlasticityLaw law{PiecewiseLinearPlasticity(*pl, m)};
      const bool can_fail = law.failure_strain() < 1e20 || law.tdel() > 0.0;
      return with_erosion(std::move(law), pl->rho, can_fail);
    }
    // *MAT_003 and *MAT_124: the solid law in plane stress (elements/shell_plane_stress.hpp).
    if (const auto* pk = std::get_if<MatPlasticKinematicParams>(&mat.params)) {
      PlasticKinematic solid(*pk);
      const bool can_fail = solid.failure_strain() < 1e20;
      return with_erosion(shell::ShellPlaneStressLaw<PlasticKinematic>(solid, pk->E, pk->nu), pk->rho, can_fail);
    }
    if (const auto* ct = std::get_if<MatPlasticityCompressionTensionParams>(&mat.params)) {
      PlasticityCompressionTension solid(*ct, m);
      const bool can_fail = solid.failure_strain() < 1e20 || solid.tdel() > 0.0;
      // EC works through the adapter (the modulus weight is the start-of-step pressure's, fixed during
      // the sigma_zz iteration); the shell's step and hourglass use the stiffer of E and EC.
      const double e_max = std::max(solid.youngs_modulus(), solid.compression_modulus());
      return with_erosion(shell::ShellPlaneStressLaw<PlasticityCompressionTension>(std::move(solid), e_max, ct->nu),
                          ct->rho, can_fail);
    }
    if (const auto* nl = std::get_if<MatNullParams>(&mat.params)) {
      if (nl->pc != 0.0 || nl->mu != 0.0 || nl->terod != 0.0 || nl->cerod != 0.0)
        throw std::invalid_argument("fields PC/MU/TEROD/CEROD: must be 0 on shells (a null shell carries no stress)");
      return with_erosion(shell::ShellNullLaw{nl->ym, nl->pr}, nl->rho, false);
    }
  } catch (const std::invalid_argument& e) {
    reject(m, mat.loc, fmt::format("{} on shell part {}: {}", material_name(mat), part.id, e.what()));
  }
  reject(m, mat.loc, fmt::format("{} on shell part {}: {} support *MAT_ELASTIC, *MAT_VISCOELASTIC, "
                                 "*MAT_PIECEWISE_LINEAR_PLASTICITY, *MAT_PLASTIC_KINEMATIC, "
                                 "*MAT_PLASTICITY_COMPRESSION_TENSION and *MAT_NULL",
                                 material_name(mat), part.id, what));
}

/// The shell block of a point law: C0 triangles (ELFORM 4, or the triangles of
/// an ELFORM 2 part sorted out by *CONTROL_SHELL ESORT), ELFORM 16 or BT. A
/// *MAT_NULL shell carries no stress, so its formulation does not matter: it
/// always gets the BT block (mass only). Eroding laws (shell::ErodingShellLaw)
/// delete elements in all three blocks (elements/shell_erosion.hpp).
template <class Law>
std::unique_ptr<StructuralBlock> shell_block(int elform, bool c0, Law law, const shell::ShellParams& p,
                                             std::vector<double> t, double rotascl) {
  if constexpr (shell::law_carries_stress<Law>()) {
    if (c0) return std::make_unique<ShellTriBlock<Law>>(std::move(law), p, std::move(t), rotascl);
    if (elform == 16) return std::make_unique<ShellFiBlock<Law>>(std::move(law), p, std::move(t));
  }
  return std::make_unique<ShellBlock<Law>>(std::move(law), p, std::move(t), rotascl);
}

/// Shell parts: ELFORM 2 (BT), 4 (C0 triangle), 16 (fully integrated) and 5
/// (membrane). `c0_triangles`: the elements are the triangles of an ELFORM 2
/// part sorted out by *CONTROL_SHELL ESORT.
std::unique_ptr<StructuralBlock> make_shell(const Model& m, const Part& part, const std::vector<int>& elems,
                                            bool c0_triangles = false) {
  const SectionShell& sec = m.shell_sections[part.section_index];
  if (sec.elform == 5 || sec.elform == 9) return make_membrane(m, part, sec, elems);
  if (sec.elform != 2 && sec.elform != 4 && sec.elform != 16)
    reject(m, sec.loc, fmt::format("*SECTION_SHELL {}: field ELFORM: ELFORM {} is read but not yet computed by the "
                                   "solver (Belytschko-Tsay, ELFORM 2, the C0 triangle, ELFORM 4, the membranes, "
                                   "ELFORM 5 and 9, and the fully integrated shell, ELFORM 16, are)",
                                   sec.id, sec.elform));
  const bool c0 = c0_triangles || sec.elform == 4;
  if (sec.elform == 4)
    for (int e : elems)
      if (m.shells.nodes[e][3] != m.shells.nodes[e][2])
        reject(m, m.shells.loc[e], fmt::format("*ELEMENT_SHELL {}: part {} has *SECTION_SHELL {} ELFORM 4 (C0 triangle) "
                                               "but the element is a quadrilateral (n4 != n3)",
                                               m.shells.id[e], part.id, sec.id));
  shell::ShellParams p{};
  p.nip = sec.nip > 0 ? sec.nip : 2;
  p.lobatto = m.control.intgrd == 1;
  if (sec.qr != 0)
    reject(m, sec.loc, fmt::format("*SECTION_SHELL {}: field QR: only the Gauss (QR 0) or, with *CONTROL_SHELL INTGRD 1, "
                                   "Lobatto rules are supported",
                                   sec.id));
  if (p.lobatto ? p.nip < 3 || p.nip > 10 : !shell::valid_thickness_rule(p.nip, false))
    reject(m, sec.loc, fmt::format("*SECTION_SHELL {}: field NIP: NIP {} is not supported with {} integration ({})",
                                   sec.id, p.nip, p.lobatto ? "Lobatto (*CONTROL_SHELL INTGRD 1)" : "Gauss",
                                   p.lobatto ? "3-10: Lobatto with 2 points triples the bending stiffness" : "1-10"));
  p.shear_factor = sec.shrf > 0 ? sec.shrf : 1.0;
  p.thickness_update = m.control.istupd == 1 || m.control.istupd == 3;
  if (p.thickness_update && sec.elform == 16)
    reject(m, sec.loc, fmt::format("*SECTION_SHELL {}: ELFORM 16 with *CONTROL_SHELL ISTUPD {}: the thickness update "
                                   "is implemented for ELFORM 2 and 4 only",
                                   sec.id, m.control.istupd));
  if (c0) {
    p.ihq = 0, p.qm = 0.0;  // no hourglass modes
  } else {
    shell_hourglass(m, part, "shells", p.ihq, p.qm, true);
  }
  std::vector<double> t = shell_thicknesses(m, sec, elems);
  p.thickness = t.empty() ? 0.0 : t[0];
  return visit_shell_law(m, part, "shells (ELFORM 2, 4, 16)",
                         [&](auto law, double rho) -> std::unique_ptr<StructuralBlock> {
                           p.rho = rho;
                           return shell_block(sec.elform, c0, std::move(law), p, std::move(t), m.control.rotascl);
                         });
}

/// *ELEMENT_SEATBELT: one block per belt part (elements/seatbelt.hpp).
void add_seatbelt_blocks(const Model& m, std::vector<std::unique_ptr<StructuralBlock>>& blocks) {
  const BeltElements& be = m.belts.elements;
  std::map<int, std::vector<int>> parts;
  for (std::size_t e = 0; e < be.size(); ++e) parts[be.part_index[e]].push_back(static_cast<int>(e));
  auto curve = [&](int k) {
    BeltCurve c;
    if (k >= 0) c.x = m.curves[k].x, c.y = m.curves[k].y;
    return c;
  };
  for (const auto& [pi, elems] : parts) {
    const BeltMaterial& mat = m.belts.materials[m.belts.material_of_part(pi)];
    auto b = std::make_unique<SeatbeltBlock>(curve(mat.load_curve), curve(mat.unload_curve), mat.mpul, mat.lmin,
                                             static_cast<int>(elems.size()));
    std::vector<double> slack;
    for (int e : elems) {
      b->conn.push_back(be.nodes[e][0]), b->conn.push_back(be.nodes[e][1]);
      slack.push_back(be.slen[e]);
    }
    b->set_slack(std::move(slack));
    // Elements stored on a retractor's spool (LFED): inactive until fed, each with LFED of belt's mass.
    std::vector<double> stored(elems.size(), 0.0);
    bool any = false;
    for (const BeltRetractor& rt : m.belts.retractors)
      for (const int e : rt.stored)
        for (std::size_t k = 0; k < elems.size(); ++k)
          if (elems[k] == e) stored[k] = rt.lfed, any = true;
    if (any) b->set_stored(std::move(stored));
    if (!be.share.empty()) {  // 2D belts' internal edge elements: a width share of the force, no mass
      std::vector<double> force, mass;
      for (int e : elems) force.push_back(be.share_of(e)), mass.push_back(be.is_internal(e) ? 0.0 : 1.0);
      b->set_shares(std::move(force), std::move(mass));
    }
    b->part_index = pi;
    b->element_index = elems;
    blocks.push_back(std::move(b));
  }
}

}  // namespace

ElementRef element_ref(const Model& m, const StructuralBlock& b, int e) {
  const int i = b.element_index[e];
  switch (b.kind) {
    case StructuralKind::discrete: return {"*ELEMENT_DISCRETE", m.discretes.id[i], m.discretes.loc[i]};
    case StructuralKind::seatbelt: return {"*ELEMENT_SEATBELT", m.belts.elements.id[i], m.belts.elements.loc[i]};
    case StructuralKind::shell:
    case StructuralKind::shell_tri:
    case StructuralKind::membrane: return {"*ELEMENT_SHELL", m.shells.id[i], m.shells.loc[i]};
    default: return {"*ELEMENT_BEAM", m.beams.id[i], m.beams.loc[i]};
  }
}

std::vector<std::unique_ptr<StructuralBlock>> build_structural_blocks(const Model& m, std::vector<std::string>& notes) {
  std::vector<std::unique_ptr<StructuralBlock>> blocks;
  std::map<int, std::vector<int>> shell_parts;
  // Elements of rigid parts are not computed (solver/rigid_bodies.cpp).
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (!part_is_rigid(m, m.shells.part_index[e])) shell_parts[m.shells.part_index[e]].push_back(static_cast<int>(e));
  std::vector<char> fabric_noted(m.materials.size(), 0);
  auto add_shell_block = [&](int pi, const std::vector<int>& elems, bool c0_triangles) {
    auto b = make_shell(m, m.parts[pi], elems, c0_triangles);
    // *MAT_FABRIC fields read but not computed: say so once per material.
    const int mi = m.parts[pi].material_index;
    if (const auto* fb = std::get_if<MatFabricParams>(&m.materials[mi].params);
        fb && b->kind == StructuralKind::membrane && !fabric_noted[mi] && (fb->lratio > 0.0 || fb->damp > 0.0)) {
      fabric_noted[mi] = 1;
      notes.push_back(fmt::format("{}: the elastic liner (LRATIO {:g}, EL {:g}) and the damping DAMP {:g} are read "
                                  "but not computed (docs/theory/membranes.md)",
                                  material_name(m.materials[mi]), fb->lratio, fb->el, fb->damp));
    }
    b->part_index = pi;
    b->element_index = elems;
    for (int e : elems)
      for (int a = 0; a < 4; ++a) b->conn.push_back(m.shells.nodes[e][a]);
    blocks.push_back(std::move(b));
  };
  for (const auto& [pi, elems] : shell_parts) {
    // *CONTROL_SHELL ESORT 1/2: the triangles (n4 == n3) of an ELFORM 2 part form a C0 triangle block of that part.
    // ELFORM 16: its triangles always run as C0 triangles (as LS-DYNA does).
    const int elform = m.shell_sections[m.parts[pi].section_index].elform;
    const bool sort = (m.control.esort != 0 && elform == 2) || elform == 16;
    std::vector<int> quads, tris;
    for (int e : elems) (sort && m.shells.nodes[e][3] == m.shells.nodes[e][2] ? tris : quads).push_back(e);
    if (!quads.empty()) add_shell_block(pi, quads, false);
    if (!tris.empty()) add_shell_block(pi, tris, true);
  }
  // Beams: Hughes-Liu (ELFORM 1), resultant (ELFORM 2), trusses (ELFORM 3); one block per part.
  std::map<int, std::vector<int>> beam_parts, discrete_parts;
  for (std::size_t e = 0; e < m.beams.size(); ++e)
    if (!part_is_rigid(m, m.beams.part_index[e])) beam_parts[m.beams.part_index[e]].push_back(static_cast<int>(e));
  for (std::size_t e = 0; e < m.discretes.size(); ++e)
    discrete_parts[m.discretes.part_index[e]].push_back(static_cast<int>(e));
  for (const auto& [pi, elems] : beam_parts) {
    const Part& part = m.parts[pi];
    const SectionBeam& sec = m.beam_sections[part.section_index];
    if (sec.elform == 1 || sec.elform == 2) {
      blocks.push_back(sec.elform == 1 ? make_hughes_liu_beam(m, pi, elems) : make_resultant_beam(m, pi, elems));
      continue;
    }
    if (sec.elform != 3 && sec.elform != 6)
      reject(m, sec.loc, fmt::format("*SECTION_BEAM {}: field ELFORM: ELFORM {} is read but not yet computed by the solver "
                                     "(Hughes-Liu, ELFORM 1, resultant beams, ELFORM 2, trusses, ELFORM 3, and discrete beams, ELFORM 6, are)",
                                     sec.id, sec.elform));
    auto b = sec.elform == 6 ? make_discrete_beam(m, part, sec, elems, notes) : make_truss(m, part, sec, static_cast<int>(elems.size()));
    b->part_index = pi;
    b->element_index = elems;
    for (int e : elems) b->conn.push_back(m.beams.nodes[e][0]), b->conn.push_back(m.beams.nodes[e][1]);
    blocks.push_back(std::move(b));
  }
  for (const auto& [pi, elems] : discrete_parts) {
    auto b = make_discrete(m, m.parts[pi], elems);
    b->part_index = pi;
    b->element_index = elems;
    for (int e : elems) {
      const auto& nd = m.discretes.nodes[e];
      b->conn.push_back(nd[0]);
      b->conn.push_back(nd[1] >= 0 ? nd[1] : nd[0]);  // grounded: n1 twice (the colouring sees one node)
    }
    blocks.push_back(std::move(b));
  }
  add_seatbelt_blocks(m, blocks);
  return blocks;
}

}  // namespace hbm
