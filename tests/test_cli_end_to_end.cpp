// The hbm executable end to end: solve, check, --version, bad input,
// determinism across thread counts, a run killed with SIGKILL.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "head_neck_rig.hpp"

namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out;  // stdout and stderr
};

Result run(const std::string& args) {
  Result r;
  const std::string cmd = std::string(HBM_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("hbm_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// A hex block of n x n x nz unit cubes falling onto its fixed base (fixed format).
std::string block_deck(int n, int nz, double end_time, double d3plot_dt) {
  std::ostringstream s;
  char line[256];
  s << "*KEYWORD\n*TITLE\ncli test block\n*CONTROL_TERMINATION\n";
  std::snprintf(line, sizeof line, "%10.4g\n", end_time);
  s << line << "*DATABASE_BINARY_D3PLOT\n";
  std::snprintf(line, sizeof line, "%10.4g\n", d3plot_dt);
  s << line << "*PART\nblock\n         1         1         1\n*SECTION_SOLID\n         1         1\n";
  s << "*MAT_ELASTIC\n         1   7.85E-6     210.0       0.3\n*NODE\n";
  auto nid = [&](int i, int j, int k) { return 1 + i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        std::snprintf(line, sizeof line, "%8d%16.4f%16.4f%16.4f\n", nid(i, j, k), double(i), double(j), double(k));
        s << line;
      }
  s << "*ELEMENT_SOLID\n";
  int e = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::snprintf(line, sizeof line, "%8d%8d%8d%8d%8d%8d%8d%8d%8d%8d\n", ++e, 1, nid(i, j, k), nid(i + 1, j, k),
                      nid(i + 1, j + 1, k), nid(i, j + 1, k), nid(i, j, k + 1), nid(i + 1, j, k + 1),
                      nid(i + 1, j + 1, k + 1), nid(i, j + 1, k + 1));
        s << line;
      }
  s << "*INITIAL_VELOCITY\n         0\n       0.0       0.0      -5.0\n*SET_NODE_LIST\n         1\n";
  int count = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      std::snprintf(line, sizeof line, "%10d", nid(i, j, 0));
      s << line << (++count % 8 == 0 ? "\n" : "");
    }
  if (count % 8) s << "\n";
  s << "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n";
  s << "*DATABASE_HISTORY_NODE\n" << std::string(9, ' ') << nid(n / 2, n / 2, nz) << "\n*END\n";
  return s.str();
}

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

nlohmann::json summary(const fs::path& out) {
  std::ifstream in(out / "summary.json");
  return nlohmann::json::parse(in);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Cli, VersionPrintsTheVersion) {
  const Result r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("hbm ", 0), 0u) << r.out;
}

TEST(Cli, SolveWritesAllResultsForTheDefaultExample) {
  const fs::path out = temp_dir("default");
  const Result r = run(std::string("solve ") + HBM_SOURCE_DIR + "/examples/default.k --out " + out.string() + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("normal termination"), std::string::npos) << r.out;
  for (const char* f : {"states.h5", "states.xdmf", "history.h5", "summary.json"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto s = summary(out);
  EXPECT_EQ(s["termination"], "normal");
  EXPECT_EQ(s["elements"], 448);
  EXPECT_GT(s["cycles"].get<long>(), 1000);
  // Energy balance of the example (prescribed plate work, damping, hourglass):
  // within 1 % of 1, the usual acceptance for an explicit run.
  EXPECT_NEAR(s["final_energies"]["energy_ratio"].get<double>(), 1.0, 0.01);
  hid_t f = H5Fopen((out / "states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  int complete = 0;
  hid_t a = H5Aopen(f, "complete", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT, &complete);
  H5Aclose(a);
  H5G_info_t info;
  H5Gget_info_by_name(f, "states", &info, H5P_DEFAULT);
  H5Fclose(f);
  EXPECT_EQ(complete, 1);
  EXPECT_EQ(info.nlinks, 17u);  // t = 0, 0.5, ..., 8.0 and no extra final state
  fs::remove_all(out);
}

TEST(Cli, StatesAreBitwiseIdenticalForOneAndTwoThreads) {
  const fs::path dir = temp_dir("threads");
  const fs::path deck = write(dir, "block.k", block_deck(16, 10, 0.02, 0.005));  // 2560 elements: parallel path
  const Result a = run("solve " + deck.string() + " --out " + (dir / "t1").string() + " --threads 1 -q");
  const Result b = run("solve " + deck.string() + " --out " + (dir / "t2").string() + " --threads 2 -q");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_EQ(summary(dir / "t2")["threads"], 2);
  EXPECT_TRUE(slurp(dir / "t1/states.h5") == slurp(dir / "t2/states.h5"));
  EXPECT_TRUE(slurp(dir / "t1/history.h5") == slurp(dir / "t2/history.h5"));
  fs::remove_all(dir);
}

TEST(Cli, CheckPrintsTheModelSummary) {
  const Result r = run(std::string("check ") + HBM_SOURCE_DIR + "/examples/default.k");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"*NODE", "*ELEMENT_SOLID", "total mass: 0.07296", "initial time step:", "smallest element steps",
                        "hex8 (ELFORM 1)", "hex8 (ELFORM 2)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, CheckNamesEachMembraneFormulation) {
  // The driver deck has *SECTION_SHELL ELFORM 9 airbag fabric and 2D belt straps (*SECTION_SEATBELT):
  // both are membrane blocks, and check used to call every one "ELFORM 5".
  const Result r = run(std::string("check ") + HBM_SOURCE_DIR + "/examples/loadcases/adult_aeb_crash_t650.k");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("membrane (ELFORM 9)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("membrane (2D belt)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("ELFORM 5"), std::string::npos) << r.out;
}

// Two unit hexes, the upper one started 0.1 mm inside the lower one (nodes 1-8 and 11-18),
// surface-to-surface contact, *CONTROL_CONTACT IGNORE 1.
std::string overlap_deck() {
  std::ostringstream s;
  char line[256];
  s << "*KEYWORD\n*CONTROL_TERMINATION\n      0.01\n*CONTROL_CONTACT\n\n\n\n         1\n";
  s << "*PART\nlower\n         1         1         1\n*PART\nupper\n         2         1         1\n";
  s << "*SECTION_SOLID\n         1         1\n*MAT_ELASTIC\n         1    1.0E-6      0.01       0.3\n*NODE\n";
  const double c[8][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int b = 0; b < 2; ++b)
    for (int i = 0; i < 8; ++i) {
      std::snprintf(line, sizeof line, "%8d%16.4f%16.4f%16.4f\n", 10 * b + i + 1, c[i][0], c[i][1], (i < 4 ? 0.0 : 1.0) + 0.9 * b);
      s << line;
    }
  s << "*ELEMENT_SOLID\n       1       1       1       2       3       4       5       6       7       8\n"
    << "       2       2      11      12      13      14      15      16      17      18\n";
  s << "*SET_NODE_LIST\n         1\n         1         2         3         4\n";
  s << "*BOUNDARY_SPC_SET\n         1         0         1         1         1\n";
  s << "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n         2         1         3         3\n\n\n*END\n";
  return s.str();
}

// The initial-penetration report reaches the user: `hbm check` lists it under notes,
// `hbm solve` prints it as a note.
TEST(Cli, CheckAndSolveReportInitialPenetrations) {
  const fs::path dir = temp_dir("overlap");
  const fs::path deck = write(dir, "overlap.k", overlap_deck());
  // 4 upper bottom nodes into the lower top face and 4 lower top nodes into the upper bottom face.
  const char* expected[] = {"8 initial penetration(s) at t = 0, deepest 0.1 at node ", "IGNORE 1: tracked"};
  const Result c = run("check " + deck.string());
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("notes:"), std::string::npos) << c.out;
  for (const char* e : expected) EXPECT_NE(c.out.find(e), std::string::npos) << e << "\n" << c.out;
  const Result r = run("solve " + deck.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("note: "), std::string::npos) << r.out;
  for (const char* e : expected) EXPECT_NE(r.out.find(e), std::string::npos) << e << "\n" << r.out;
  fs::remove_all(dir);
}

// `hbm check` counts the posture controllers; a RECRUIT 1 muscle with no node on the sensed body is
// refused by check itself (set-up), with the file and line of its row, before any cycle.
TEST(Cli, CheckCountsControllersAndReportsTheirSetupErrors) {
  const fs::path dir = temp_dir("controllers");
  const std::string ctl = "*HBM_CONTROLLER_PID\n" + hbm::test::cols({"1", "2", "0", "0"}) +
                          hbm::test::cols({"10.0"}) + hbm::test::cols({"", "0.01", "0.04"}) +
                          hbm::test::cols({"1", "", "21"}) + "*HBM_CONTROLLER_MUSCLES\n" + hbm::test::cols({"1"}) +
                          hbm::test::cols({"3", "1"}) + hbm::test::cols({"4", "-1"});
  const Result c = run("check " + write(dir, "ok.k", hbm::test::head_neck_deck(ctl, 0.01, 1e-4)).string());
  ASSERT_EQ(c.status, 0) << c.out;
  EXPECT_NE(c.out.find("posture controllers: 1 (1 on all three axes, 1 recruiting by optimisation; 2 muscle rows), "
                       "torque actuators: 0"),
            std::string::npos)
      << c.out;
  // A third muscle between two torso nodes: it cannot pull on the head.
  const std::string loose = "*NODE\n" + hbm::test::node_line(51, 0.0, 0.05, -0.09) +
                            hbm::test::node_line(52, 0.0, 0.05, -0.01) + "*PART\nloose\n" +
                            hbm::test::cols({"5", "2", "3"}) + "*ELEMENT_BEAM\n" +
                            hbm::test::cols({"3", "5", "51", "52"}, 8) + "*CONSTRAINED_EXTRA_NODES_NODE\n" +
                            hbm::test::cols({"1", "51"}) + hbm::test::cols({"1", "52"});
  std::string bad_ctl = ctl;
  bad_ctl += hbm::test::cols({"5", "1"});  // appended to the *HBM_CONTROLLER_MUSCLES rows (the block's last)
  const Result b = run("check " + write(dir, "bad.k", hbm::test::head_neck_deck(loose + bad_ctl, 0.01, 1e-4)).string());
  EXPECT_NE(b.status, 0) << b.out;
  EXPECT_NE(b.out.find("muscle part 5 has no node on the rigid body of part 2"), std::string::npos) << b.out;
  fs::remove_all(dir);
}

TEST(Cli, BadInputNamesTheLineAndLeavesNoResult) {
  const fs::path dir = temp_dir("bad");
  std::string deck = block_deck(2, 1, 0.01, 0.005);
  deck.replace(deck.find("   7.85E-6"), 10, "   7.8xE-6");  // malformed RO
  const fs::path path = write(dir, "bad.k", deck);
  const Result r = run("solve " + path.string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("bad.k:14"), std::string::npos) << r.out;  // the *MAT_ELASTIC data line
  EXPECT_NE(r.out.find("*MAT_ELASTIC"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "states.h5"));
  fs::remove_all(dir);
}

TEST(Cli, InvertedElementAtStartIsAnInputError) {
  const fs::path dir = temp_dir("inverted");
  std::string deck = block_deck(1, 1, 0.01, 0.005);
  // Swap bottom and top faces of the only element.
  const std::string good = "       1       1       1       2       4       3       5       6       8       7";
  const std::string bad = "       1       1       5       6       8       7       1       2       4       3";
  ASSERT_NE(deck.find(good), std::string::npos);
  deck.replace(deck.find(good), good.size(), bad);
  const Result r = run("solve " + write(dir, "inv.k", deck).string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("inv.k:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("non-positive initial volume"), std::string::npos) << r.out;
  fs::remove_all(dir);
}

// A run killed with SIGKILL keeps every state it completed readable.
TEST(Cli, KilledRunLeavesCompletedStatesReadable) {
  const fs::path dir = temp_dir("kill");
  const fs::path deck = write(dir, "long.k", block_deck(20, 20, 1e3, 1e-3));  // far longer than we wait
  const fs::path out = dir / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(HBM_EXE, HBM_EXE, "solve", deck.c_str(), "--out", out.c_str(), "-q", "--threads", "1", (char*)nullptr);
    _exit(127);
  }
  // Wait until a few states were written (the xdmf is rewritten after each completed state).
  const auto t0 = std::chrono::steady_clock::now();
  int states_seen = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string x = fs::exists(out / "states.xdmf") ? slurp(out / "states.xdmf") : "";
    states_seen = 0;
    for (std::size_t p = x.find("Name=\"state_"); p != std::string::npos; p = x.find("Name=\"state_", p + 1)) ++states_seen;
    if (states_seen >= 3) break;
  }
  kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_GE(states_seen, 3) << "the run did not write states in time";
  EXPECT_FALSE(fs::exists(out / "summary.json"));  // nothing claims the run finished
  hid_t f = H5Fopen((out / "states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5G_info_t info;
  ASSERT_GE(H5Gget_info_by_name(f, "states", &info, H5P_DEFAULT), 0);
  EXPECT_GE(static_cast<int>(info.nlinks), states_seen);
  // Every state the XDMF lists reads back in full.
  for (int k = 0; k < states_seen; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "states/%06d/coordinates", k);
    hid_t d = H5Dopen(f, name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << name;
    std::vector<double> xyz(21 * 21 * 21 * 3);
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data()), 0) << name;
    EXPECT_DOUBLE_EQ(xyz[3], 1.0);  // node 2 sits on the fixed base at x = 1
    H5Dclose(d);
  }
  int complete = 1;
  hid_t a = H5Aopen(f, "complete", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_INT, &complete);
  H5Aclose(a);
  H5Fclose(f);
  EXPECT_EQ(complete, 0);
  fs::remove_all(dir);
}

// The structural example (BT shells on rotational DOFs, a truss, a grounded
// spring and damper, a nodal mass, gravity) runs, writes one states.h5 block
// per structural part with its result field, and gives bitwise-identical files
// for 1 and 2 threads.
TEST(Cli, StructuralExampleWritesShellTrussAndSpringBlocks) {
  const fs::path dir = temp_dir("structural");
  const std::string deck = std::string(HBM_SOURCE_DIR) + "/examples/structural.k";
  const Result a = run("solve " + deck + " --out " + (dir / "t1").string() + " --threads 1 -q");
  const Result b = run("solve " + deck + " --out " + (dir / "t2").string() + " --threads 2 -q");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_TRUE(slurp(dir / "t1/states.h5") == slurp(dir / "t2/states.h5"));
  EXPECT_TRUE(slurp(dir / "t1/history.h5") == slurp(dir / "t2/history.h5"));
  hid_t f = H5Fopen((dir / "t1/states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* path : {"states/000010/part1_shell/von_mises_max", "states/000010/part1_shell/resultant_mxx",
                           "states/000010/part1_shell/resultant_qzx", "states/000010/part2_truss/axial_force",
                           "states/000010/part3_discrete/axial_force", "states/000010/part4_discrete/axial_force",
                           "mesh/blocks/part1_shell/connectivity"})
    EXPECT_GT(H5Lexists(f, path, H5P_DEFAULT), 0) << path;
  // Gravity pulls the mass away from its ground point, so the grounded spring
  // is in tension; the sagging strip pushes on the hanger. Both stay of the
  // order of the weight 0.01 kg x 9.81e-3 (no instability, no sign flip).
  auto last = [&](const char* path) {
    hid_t d = H5Dopen(f, path, H5P_DEFAULT);
    double v = 0;
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v);
    H5Dclose(d);
    return v;
  };
  const double spring = last("states/000010/part3_discrete/axial_force");
  const double truss = last("states/000010/part2_truss/axial_force");
  H5Fclose(f);
  const double weight = 0.01 * 9.81e-3;
  EXPECT_GT(spring, 0.0);
  EXPECT_LT(spring, 10 * weight);
  EXPECT_LT(std::abs(truss), 10 * weight);
  fs::remove_all(dir);
}

}  // namespace

namespace {

// examples/rigid_seat.k: a *MAT_RIGID seat driven by *BOUNDARY_PRESCRIBED_MOTION_RIGID
// (velocity ramp to 10 mm/ms in 20 ms) carries an elastic block; /rbdout follows the
// pulse, the energy balance closes, and 1 and 2 threads give identical files.
TEST(Cli, RigidSeatExampleWritesRbdout) {
  const fs::path dir = temp_dir("rigid_seat");
  const std::string deck = std::string(HBM_SOURCE_DIR) + "/examples/rigid_seat.k";
  const Result a = run("solve " + deck + " --out " + (dir / "t1").string() + " --threads 1 -q");
  const Result b = run("solve " + deck + " --out " + (dir / "t2").string() + " --threads 2 -q");
  ASSERT_EQ(a.status, 0) << a.out;
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_TRUE(slurp(dir / "t1/states.h5") == slurp(dir / "t2/states.h5"));
  EXPECT_TRUE(slurp(dir / "t1/history.h5") == slurp(dir / "t2/history.h5"));
  hid_t f = H5Fopen((dir / "t1/history.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto read = [&](const char* path) {
    hid_t d = H5Dopen(f, path, H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    std::vector<double> v(H5Sget_simple_extent_npoints(sp));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(sp);
    H5Dclose(d);
    return v;
  };
  const std::vector<double> t = read("rbdout/time"), x = read("rbdout/position"), rot = read("rbdout/rotation");
  H5Fclose(f);
  ASSERT_GT(t.size(), 10u);
  // Displacement of the centre: 0.5 * 20 * 10 + 10 (t - 20) after the ramp. The velocity is taken
  // at mid-steps: exact except over the step with the kink at 20 ms, error <= slope dt^2/8 = 0.5 * 0.37^2 / 8.
  const double tl = t.back(), dx = x[3 * (t.size() - 1)] - x[0];
  EXPECT_NEAR(dx, 100.0 + 10.0 * (tl - 20.0), 0.01);
  // CON2 7 holds every rotation: the rotation stays the identity (round-off).
  const std::size_t r = 9 * (t.size() - 1);
  EXPECT_NEAR(rot[r], 1.0, 1e-14);
  EXPECT_NEAR(rot[r + 1], 0.0, 1e-14);
  std::ifstream js(dir / "t1/summary.json");
  const auto summary = nlohmann::json::parse(js);
  // The prescribed motion's reaction supplies the energy; bulk viscosity and the first-order
  // booking of its work leave 1e-3.
  EXPECT_NEAR(summary["final_energies"]["energy_ratio"].get<double>(), 1.0, 1e-3);
  fs::remove_all(dir);
}

}  // namespace

namespace {

// examples/double_pendulum.k: two rigid links on spherical joints released horizontally under
// gravity for 0.5 s: /jntforc and /rbdout are written, the first link's centre stays at its
// distance from the pivot, and the energy balance closes.
TEST(Cli, DoublePendulumExampleWritesJntforc) {
  const fs::path dir = temp_dir("double_pendulum");
  const std::string deck = std::string(HBM_SOURCE_DIR) + "/examples/double_pendulum.k";
  const Result a = run("solve " + deck + " --out " + (dir / "t1").string() + " -q");
  ASSERT_EQ(a.status, 0) << a.out;
  hid_t f = H5Fopen((dir / "t1/history.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto read = [&](const char* path, std::vector<hsize_t>& dims) {
    hid_t d = H5Dopen(f, path, H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    dims.resize(H5Sget_simple_extent_ndims(sp));
    H5Sget_simple_extent_dims(sp, dims.data(), nullptr);
    std::vector<double> v(H5Sget_simple_extent_npoints(sp));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(sp);
    H5Dclose(d);
    return v;
  };
  std::vector<hsize_t> fd, pd;
  const std::vector<double> force = read("jntforc/force", fd), pos = read("rbdout/position", pd);
  H5Fclose(f);
  ASSERT_EQ(fd.size(), 3u);
  EXPECT_EQ(fd[1], 2u);  // two joints
  EXPECT_EQ(fd[2], 3u);
  ASSERT_EQ(pd[1], 3u);  // base and two links
  // Link 1 (body 2) centre: 50 mm from the pivot at the origin; the penalty joint opens by
  // far less than the 1e-4 of the link length (100 mm).
  double worst = 0.0;
  for (hsize_t t = 0; t < pd[0]; ++t) {
    const double* c = &pos[(t * 3 + 1) * 3];
    worst = std::max(worst, std::abs(std::hypot(c[0], c[1], c[2]) - 50.0));
  }
  EXPECT_LT(worst, 1e-4 * 100.0);
  std::ifstream js(dir / "t1/summary.json");
  const auto summary = nlohmann::json::parse(js);
  // The double-pendulum bound: energy within 0.5 %.
  EXPECT_NEAR(summary["final_energies"]["energy_ratio"].get<double>(), 1.0, 5e-3);
  fs::remove_all(dir);
}

}  // namespace
