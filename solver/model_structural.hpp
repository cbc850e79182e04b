#pragma once
// Model entities of the structural elements: shells, membranes, beams,
// trusses, discrete springs and dampers, nodal masses and inertias, and the
// material parameter sets used only by them. Included by solver/model.hpp;
// same conventions (deck values after defaults, `_index` fields are vector
// indices, -1 = none).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/source_loc.hpp"

namespace hbm {

// ------------------------------------------------------------ materials
/// *MAT_NULL (009) on shells and solids: no deviatoric stiffness (a contact
/// skin); PC, MU, TEROD, CEROD are read; without an equation of state it
/// carries no stress at all.
struct MatNullParams {
  double rho = 0, pc = 0, mu = 0, terod = 0, cerod = 0, ym = 0, pr = 0;
};

/// *MAT_FABRIC (034) on membranes: orthotropic elastic fabric in the material
/// (a, b) axes, compression eliminated (no compressive stress). EA, EB, PRBA,
/// GAB; CSE 0: no compression elimination, 1: eliminated; EL, PRL, LRATIO,
/// DAMP: liner (read); AOPT 0/2/3 with A, V, BETA: material axes; FLC/FAC:
/// airbag porosity (later issues); FORM 0, 1, 12 (linear orthotropic), 4, 14,
/// -14 (fibre law with the curves LCA, LCB, LCAB; see docs/theory/membranes.md);
/// X0/X1 (MAT_FABRIC_MAP) are not supported.
struct MatFabricParams {
  double rho = 0, ea = 0, eb = 0, ec = 0, prba = 0, prca = 0, prcb = 0;
  double gab = 0, gbc = 0, gca = 0, cse = 0, el = 0, prl = 0, lratio = 0, damp = 0;
  double aopt = 0, flc = 0, fac = 0, ela = 0, lnrc = 0, form = 0, fvopt = 0, tsrfac = 0;
  /// FLC < 0 / FAC < 0: curve ids |FLC| (leakage coefficient vs time) and |FAC| (area
  /// coefficient vs absolute pressure), include offset applied; flc / fac are then 0.
  /// Used by *AIRBAG_WANG_NEFSKE OPT 1 (fabric porosity, docs/theory/airbags.md).
  int flc_curve_id = 0, fac_curve_id = 0;
  SourceLoc card3_loc;  ///< the card of FLC FAC FVOPT (for messages)
  int rgbrth = 0, a0ref = 0;
  std::array<double, 3> a{1, 0, 0}, v{0, 0, 0}, d{0, 1, 0};  ///< AOPT vectors (A1-A3, V1-V3, D1-D3)
  double beta = 0;                                   ///< degrees
  int lca_curve = -1, lcb_curve = -1, lcab_curve = -1;  ///< FORM 4/14/-14 curves (indices), -1: none
  int lca_table = -1, lcb_table = -1;                  ///< LCA/LCB given as strain-rate tables (indices)
  double dt = 0;                                     ///< FORM -14 card 8 DT (read; see docs/keywords.md)
};

/// *AIRBAG_REFERENCE_GEOMETRY: reference coordinates of some nodes; *MAT_FABRIC
/// membranes measure their strains from them (other nodes: the initial mesh).
struct ReferenceGeometry {
  std::vector<int> nodes;     ///< node indices
  std::vector<double> xyz;    ///< 3 per node
  std::vector<SourceLoc> loc;
  bool empty() const { return nodes.empty(); }
};

/// *MAT_SPRING_ELASTIC (S01): F = K dl (translational) or M = K dtheta.
struct MatSpringElasticParams {
  double rho = 0;  ///< always 0: springs take their mass from nodes or *ELEMENT_MASS
  double k = 0;
};

/// *MAT_DAMPER_VISCOUS (S02): F = DC dl/dt.
struct MatDamperViscousParams {
  double rho = 0;
  double dc = 0;
};

/// *MAT_SPRING_NONLINEAR_ELASTIC (S04): F = curve(dl) (LCD), optionally
/// scaled by a rate curve (LCR, factor vs dl/dt).
struct MatSpringNonlinearElasticParams {
  double rho = 0;
  int lcd_curve = -1, lcr_curve = -1;
};

/// *MAT_SPRING_GENERAL_NONLINEAR (S06): loading curve LCDL, unloading curve
/// LCDU, hardening BETA, initial yield in tension TYI and compression CYI.
struct MatSpringGeneralNonlinearParams {
  double rho = 0;
  int lcdl_curve = -1, lcdu_curve = -1;
  double beta = 0, tyi = 0, cyi = 0;
};

/// *MAT_CABLE_DISCRETE_BEAM (071): tension-only cable, F = K max(dl - slack, 0)
/// with K = E A / L0 (E > 0) or the load curve LCID (force vs engineering
/// strain, E <= 0); F0 initial tension (pre-tension), TMAXF0, TRAMP, IREAD.
struct MatCableDiscreteBeamParams {
  double rho = 0, e = 0;
  int lcid_curve = -1;
  double f0 = 0, tmaxf0 = 0, tramp = 0;
  int iread = 0, output = 0;
};

/// *MAT_GENERAL_NONLINEAR_6DOF_DISCRETE_BEAM (119) on discrete beams
/// (*SECTION_BEAM ELFORM 6): per local axis r, s, t a translational and a
/// rotational law from a loading curve (force vs relative displacement,
/// moment vs relative rotation), an unloading curve (UNLDOPT), a damping
/// curve (force vs relative velocity) times a scale-factor curve vs
/// displacement. curve[] holds curve indices (-1: none) in card order:
/// 0-5 LCIDTR..LCIDRT, 6-11 LCIDTUR..LCIDRUT, 12-17 LCIDTDR..LCIDRDT,
/// 18-23 LCIDTER..LCIDRET. Failure (cards 6, 7) and initial displacements
/// (card 8, IUR..IWT) per axis r, s, t translation then rotation.
struct MatGeneralNonlinear6dofParams {
  double rho = 0, kt = 0, kr = 0;
  int unldopt = 0;
  double offset = 0, dampf = 0;
  int iflag = 0;
  std::array<int, 24> curve{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1,
                            -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  std::array<double, 6> tfail{}, cfail{};  ///< UTFAILR..WTFAILT, UCFAILR..WCFAILT
  double fcrit = 0;
  std::array<double, 6> initial{};  ///< IUR IUS IUT IWR IWS IWT
};

/// *MAT_GENERAL_NONLINEAR_1DOF_DISCRETE_BEAM (121): the axial (r) law of
/// MAT_119 alone. curve[] = LCIDT, LCIDTU, LCIDTD, LCIDTE (-1: none).
struct MatGeneralNonlinear1dofParams {
  double rho = 0, k = 0;
  int unldopt = 0;
  double offset = 0, dampf = 0;
  std::array<int, 4> curve{-1, -1, -1, -1};
  double utfail = 0, ucfail = 0, iu = 0;
};

// ------------------------------------------------------------ sections
/// *SECTION_SHELL.
struct SectionShell {
  int id = 0;
  int elform = 2;  ///< 2 BT, 16 fully integrated, 4 C0 triangle, 5 membrane, 9 fully integrated membrane
  double shrf = 1.0;  ///< shear correction factor (LS-DYNA default 1; 5/6 is usual)
  int nip = 2;        ///< points through the thickness (0 -> 2; membranes use 1)
  double propt = 1;
  int qr = 0;         ///< QR/IRID: 0 Gauss, 1 trapezoidal; < 0 user rule (unsupported)
  int icomp = 0;
  int setyp = 1;
  std::array<double, 4> t{0, 0, 0, 0};  ///< T1-T4 nodal thicknesses
  double nloc = 0, marea = 0;
  int idof = 0, edgset = 0;
  SourceLoc loc;
};

/// *SECTION_BEAM. Card 2 depends on ELFORM: 1 (Hughes-Liu) TS1 TS2 TT1 TT2
/// NSLOC NTLOC with CST 0 rectangular / 1 tubular (circular); 2 (resultant
/// beam) A ISS ITT J SA IST; 3 (truss) A;
/// 6 (discrete beam) VOL INER CID CA OFFSET RRCON SRCON TRCON.
struct SectionBeam {
  int id = 0;
  int elform = 1;
  double shrf = 1.0;
  int qr = 2;     ///< QR/IRID (Hughes-Liu integration rule)
  int cst = 0;    ///< cross-section type: 0 rectangular, 1 tubular/circular, 2 arbitrary (unsupported)
  int scoor = 0;  ///< discrete beam: coordinate update option
  double nsm = 0;  ///< non-structural mass per length
  // ELFORM 1
  double ts1 = 0, ts2 = 0, tt1 = 0, tt2 = 0, nsloc = 0, ntloc = 0;
  // ELFORM 2 (Belytschko-Schwer resultant beam): A (in `a`), ISS, ITT, J, SA; IST must be 0
  double iss = 0, itt = 0, j = 0, sa = 0, ist = 0;
  // ELFORM 3
  double a = 0;  ///< truss (ELFORM 3) and resultant beam (ELFORM 2) cross-section area
  double rampt = 0, stress = 0;
  // ELFORM 6
  double vol = 0, iner = 0, ca = 0, offset = 0;
  int cid = 0;  ///< coordinate system id (0: global / nodes)
  int cid_index = -1;  ///< CID resolved: index into Model::rigid.coordinate_systems (-1: CID 0)
  double rrcon = 0, srcon = 0, trcon = 0;
  SourceLoc loc;
};

/// *SECTION_DISCRETE: DRO 0 translational, 1 torsional spring; KD dynamic
/// magnification; V0 test velocity; CL clearance; FD failure deflection;
/// CDL/TDL deflection limits in compression/tension.
struct SectionDiscrete {
  int id = 0;
  int dro = 0;
  double kd = 0, v0 = 0, cl = 0, fd = 0, cdl = 0, tdl = 0;
  SourceLoc loc;
};

// ------------------------------------------------------------ elements
/// *ELEMENT_SHELL (+_THICKNESS): 4 node indices; a triangle repeats n3 as n4.
/// thickness[e] holds THIC1-4 of _THICKNESS (all 0: the section's T1-T4).
struct ShellElements {
  std::vector<int> id;
  std::vector<int> part_index;
  std::vector<std::array<int, 4>> nodes;
  std::vector<std::array<double, 4>> thickness;
  std::vector<SourceLoc> loc;
  std::size_t size() const { return id.size(); }
};

/// *ELEMENT_BEAM: n1, n2 and the orientation node n3 (-1: none).
struct BeamElements {
  std::vector<int> id;
  std::vector<int> part_index;
  std::vector<std::array<int, 3>> nodes;
  std::vector<SourceLoc> loc;
  std::size_t size() const { return id.size(); }
};

/// *ELEMENT_DISCRETE: spring/damper between n1 and n2 (n2 = -1: grounded at
/// the initial position of n1). VID orientation (0: along n1-n2), S force
/// scale factor, PF print flag, OFFSET initial offset.
struct DiscreteElements {
  std::vector<int> id;
  std::vector<int> part_index;
  std::vector<std::array<int, 2>> nodes;
  std::vector<int> vid;
  std::vector<double> scale;
  std::vector<double> offset;
  std::vector<SourceLoc> loc;
  std::size_t size() const { return id.size(); }
};

/// *DEFINE_SD_ORIENTATION: orientation of discrete springs (VID). IOP 0:
/// along the fixed vector (XT, YT, ZT); 1: along the spring axis projected on
/// the plane normal to it; 2: along NID1->NID2 (current positions); 3: along
/// the spring axis projected on the plane normal to NID1->NID2.
struct SdOrientation {
  int id = 0;
  int iop = 0;
  double v[3] = {0, 0, 0};
  int node1 = -1, node2 = -1;  ///< node indices after resolution (ids before)
  SourceLoc loc;
};

/// *ELEMENT_MASS (lumped mass on a node; _NODE_SET spreads it: PID not used).
struct NodalMass {
  int id = 0;
  int node = -1;
  double mass = 0;
  SourceLoc loc;
};

/// *ELEMENT_INERTIA: translational mass and the inertia tensor at a node
/// (global axes unless CID; only the isotropic part enters the lumped
/// rotational mass of shell/beam nodes).
struct NodalInertia {
  int id = 0;
  int node = -1;
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
  double mass = 0;
  int cid = 0;
  SourceLoc loc;
};

}  // namespace hbm
