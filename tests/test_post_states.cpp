// states.h5 + states.xdmf: written through StatesWriter, read back with the
// HDF5 C API (tests/scripts/post_h5read.hpp). Lengths in deck units.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include "post/results.hpp"
#include "tests/scripts/post_demo.hpp"
#include "tests/scripts/post_h5read.hpp"

namespace hbm {
namespace {

namespace fs = std::filesystem;
using namespace testing_h5;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::path(HBM_BINARY_DIR) / "test_post_out" / name;
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string state_name(int k) {
  char b[16];
  std::snprintf(b, sizeof b, "%06d", k);
  return b;
}

// Writes `states` states of the demo mesh (2x2x3 cells) to dir; finish() if asked.
ResultMesh write_demo(const fs::path& dir, int states, bool finish) {
  ResultMesh mesh = demo::make_mesh(2, 2, 3);
  StatesWriter w(dir, mesh);
  demo::StateData data;
  for (int s = 0; s < states; ++s) {
    data.fill(mesh, s);
    w.write(data.view(demo::state_time(s)));
  }
  EXPECT_EQ(w.states_written(), states);
  if (finish) w.finish();
  return mesh;
}

TEST(PostStates, MeshGroupShapesTypesAndValues) {
  fs::path dir = fresh_dir("mesh");
  ResultMesh mesh = write_demo(dir, 1, true);
  Id f{open_ro(dir / "states.h5"), H5Fclose};
  const hsize_t n = mesh.node_ids.size();
  EXPECT_EQ(attr_int(f, "/", "hbm_schema_version"), kResultSchemaVersion);
  EXPECT_EQ(attr_strings(f, "/", "program"), std::vector<std::string>{"hbm"});
  EXPECT_EQ(shape(f, "/mesh/node_ids"), (std::vector<hsize_t>{n}));
  EXPECT_TRUE(has_type(f, "/mesh/node_ids", H5T_STD_I32LE));
  EXPECT_EQ(read_i32(f, "/mesh/node_ids"), mesh.node_ids);
  EXPECT_EQ(shape(f, "/mesh/coordinates"), (std::vector<hsize_t>{n, 3}));
  EXPECT_TRUE(has_type(f, "/mesh/coordinates", H5T_IEEE_F64LE));
  EXPECT_EQ(read_f64(f, "/mesh/coordinates"), mesh.initial_coordinates);
  EXPECT_EQ(children(f, "/mesh/blocks"), (std::vector<std::string>{"hex_part1", "tet_part2"}));
  for (const auto& b : mesh.blocks) {
    const std::string g = "/mesh/blocks/" + b.name;
    const hsize_t e = b.element_ids.size();
    ASSERT_GT(e, 0u);
    EXPECT_EQ(shape(f, g + "/element_ids"), (std::vector<hsize_t>{e}));
    EXPECT_EQ(shape(f, g + "/part_ids"), (std::vector<hsize_t>{e}));
    EXPECT_EQ(shape(f, g + "/connectivity"), (std::vector<hsize_t>{e, hsize_t(b.nodes_per_element)}));
    EXPECT_TRUE(has_type(f, g + "/connectivity", H5T_STD_I32LE));
    EXPECT_EQ(read_i32(f, g + "/element_ids"), b.element_ids);
    EXPECT_EQ(read_i32(f, g + "/part_ids"), b.part_ids);
    EXPECT_EQ(read_i32(f, g + "/connectivity"), b.connectivity);
    EXPECT_EQ(attr_strings(f, g, "element_type"), std::vector<std::string>{b.element_type});
    EXPECT_EQ(attr_int(f, g, "nodes_per_element"), b.nodes_per_element);
    EXPECT_EQ(attr_strings(f, g, "history_names"), b.history_names);
  }
}

TEST(PostStates, ThreeStatesReadBackExactly) {
  fs::path dir = fresh_dir("three");
  ResultMesh mesh = write_demo(dir, 3, true);
  Id f{open_ro(dir / "states.h5"), H5Fclose};
  const long n = static_cast<long>(mesh.node_ids.size());
  EXPECT_EQ(children(f, "/states"), (std::vector<std::string>{"000000", "000001", "000002"}));
  EXPECT_EQ(read_f64(f, "/state_times"),
            (std::vector<double>{demo::state_time(0), demo::state_time(1), demo::state_time(2)}));
  for (int s = 0; s < 3; ++s) {
    const std::string g = "/states/" + state_name(s);
    EXPECT_DOUBLE_EQ(attr_f64(f, g, "time"), demo::state_time(s));
    for (const char* v : {"coordinates", "displacement", "velocity"}) {
      EXPECT_EQ(shape(f, g + "/" + v), (std::vector<hsize_t>{hsize_t(n), 3})) << v;
      EXPECT_TRUE(has_type(f, g + "/" + v, H5T_IEEE_F64LE));
    }
    auto x = read_f64(f, g + "/coordinates"), u = read_f64(f, g + "/displacement"), v = read_f64(f, g + "/velocity");
    for (long i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(u[3 * i + c], demo::displacement(s, i, c));
        ASSERT_EQ(x[3 * i + c], mesh.initial_coordinates[3 * i + c] + demo::displacement(s, i, c));
        ASSERT_EQ(v[3 * i + c], demo::velocity(s, i, c));
      }
    for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
      const auto& mb = mesh.blocks[b];
      const std::string bg = g + "/" + mb.name;
      const long e = static_cast<long>(mb.element_ids.size());
      const hsize_t h = mb.history_names.size();
      EXPECT_EQ(shape(f, bg + "/stress"), (std::vector<hsize_t>{hsize_t(e), 6}));
      EXPECT_EQ(shape(f, bg + "/plastic_strain"), (std::vector<hsize_t>{hsize_t(e)}));
      EXPECT_EQ(shape(f, bg + "/deleted"), (std::vector<hsize_t>{hsize_t(e)}));
      EXPECT_TRUE(has_type(f, bg + "/deleted", H5T_STD_U8LE));
      EXPECT_EQ(exists(f, bg + "/history"), h > 0);
      auto sig = read_f64(f, bg + "/stress"), ep = read_f64(f, bg + "/plastic_strain");
      auto del = read_u8(f, bg + "/deleted");
      for (long k = 0; k < e; ++k) {
        for (int c = 0; c < 6; ++c) ASSERT_EQ(sig[6 * k + c], demo::stress(s, int(b), k, c));
        ASSERT_EQ(ep[k], demo::plastic_strain(s, int(b), k));
        ASSERT_EQ(del[k], demo::deleted(s, k));
      }
      if (h > 0) {
        EXPECT_EQ(shape(f, bg + "/history"), (std::vector<hsize_t>{hsize_t(e), h}));
        auto hv = read_f64(f, bg + "/history");
        for (long k = 0; k < e; ++k)
          for (hsize_t q = 0; q < h; ++q) ASSERT_EQ(hv[h * k + q], demo::history(s, int(b), k, int(q)));
      }
    }
  }
}

TEST(PostStates, CompleteFlagIsZeroUntilFinish) {
  fs::path dir = fresh_dir("complete");
  ResultMesh mesh = demo::make_mesh(2, 2, 2);
  StatesWriter w(dir, mesh);
  demo::StateData data;
  for (int s = 0; s < 2; ++s) {
    data.fill(mesh, s);
    w.write(data.view(demo::state_time(s)));
    // Readable, with every state so far, while the writer is alive.
    Id f{open_ro(dir / "states.h5"), H5Fclose};
    EXPECT_EQ(attr_int(f, "/", "complete"), 0);
    EXPECT_EQ(children(f, "/states").size(), std::size_t(s + 1));
    EXPECT_EQ(shape(f, "/state_times"), (std::vector<hsize_t>{hsize_t(s + 1)}));
  }
  w.finish();
  Id f{open_ro(dir / "states.h5"), H5Fclose};
  EXPECT_EQ(attr_int(f, "/", "complete"), 1);
  EXPECT_THROW(w.write(data.view(1.0)), std::logic_error);
}

TEST(PostStates, ReaderWithFileOpenAndLockedDoesNotBlockTheWriter) {
  fs::path dir = fresh_dir("reader_open");
  ResultMesh mesh = demo::make_mesh(2, 2, 2);
  StatesWriter w(dir, mesh);
  demo::StateData data;
  data.fill(mesh, 0);
  w.write(data.view(0.0));
  // Another process (like h5py or ParaView, with HDF5's default file locking)
  // holds the file open while the solver writes the next states.
  int ready[2], done[2];
  ASSERT_EQ(pipe(ready), 0);
  ASSERT_EQ(pipe(done), 0);
  pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    hid_t f = H5Fopen((dir / "states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    char c = f >= 0 ? 'y' : 'n';
    (void)!::write(ready[1], &c, 1);
    (void)!::read(done[0], &c, 1);
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  EXPECT_EQ(c, 'y') << "the reader process could not open states.h5";
  data.fill(mesh, 1);
  EXPECT_NO_THROW(w.write(data.view(demo::state_time(1))));
  EXPECT_NO_THROW(w.finish());
  (void)!::write(done[1], &c, 1);
  waitpid(child, nullptr, 0);
  for (int fd : {ready[0], ready[1], done[0], done[1]}) ::close(fd);
  Id f{open_ro(dir / "states.h5"), H5Fclose};
  EXPECT_EQ(children(f, "/states").size(), 2u);
  EXPECT_EQ(attr_int(f, "/", "complete"), 1);
}

TEST(PostStates, DestroyedWithoutFinishKeepsStatesAndCompleteZero) {
  fs::path dir = fresh_dir("nofinish");
  write_demo(dir, 2, false);
  Id f{open_ro(dir / "states.h5"), H5Fclose};
  EXPECT_EQ(attr_int(f, "/", "complete"), 0);
  EXPECT_EQ(children(f, "/states"), (std::vector<std::string>{"000000", "000001"}));
}

// ---- XDMF -----------------------------------------------------------------

// Checks that tags nest properly (a minimal well-formedness check) and returns the element names in order.
std::vector<std::string> check_xml_nesting(const std::string& xml) {
  std::vector<std::string> stack, opened;
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) throw std::runtime_error("unterminated tag");
    std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?' || tag[0] == '!') continue;
    bool closing = tag[0] == '/';
    bool self_closing = tag.back() == '/';
    std::string name = tag.substr(closing ? 1 : 0);
    name = name.substr(0, name.find_first_of(" /\t\n"));
    if (closing) {
      if (stack.empty() || stack.back() != name) throw std::runtime_error("mismatched </" + name + ">");
      stack.pop_back();
    } else {
      opened.push_back(name);
      if (!self_closing) stack.push_back(name);
    }
  }
  if (!stack.empty()) throw std::runtime_error("unclosed <" + stack.back() + ">");
  return opened;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// Every "states.h5:/path" reference exists and has the Dimensions of its DataItem.
void check_references(const std::string& xml, const fs::path& h5) {
  Id f{open_ro(h5), H5Fclose};
  std::regex item(R"re(<DataItem Dimensions="([0-9 ]+)"[^>]*Format="HDF">states\.h5:([^<]+)</DataItem>)re");
  int n = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), item); it != std::sregex_iterator(); ++it, ++n) {
    const std::string path = (*it)[2];
    ASSERT_TRUE(exists(f, path)) << path;
    std::vector<hsize_t> dims;
    std::istringstream in((*it)[1].str());
    for (hsize_t d; in >> d;) dims.push_back(d);
    EXPECT_EQ(shape(f, path), dims) << path;
  }
  EXPECT_GT(n, 0);
}

TEST(PostXdmf, OneGridPerStateAndBlockWithTimesAndValidReferences) {
  fs::path dir = fresh_dir("xdmf");
  ResultMesh mesh = write_demo(dir, 3, true);
  const std::string xml = slurp(dir / "states.xdmf");
  ASSERT_NO_THROW(check_xml_nesting(xml));
  EXPECT_EQ(count(xml, "CollectionType=\"Temporal\""), 1);
  EXPECT_EQ(count(xml, "CollectionType=\"Spatial\""), 3);
  EXPECT_EQ(count(xml, "GridType=\"Uniform\""), 3 * 2);
  EXPECT_EQ(count(xml, "TopologyType=\"Hexahedron\""), 3);
  EXPECT_EQ(count(xml, "TopologyType=\"Tetrahedron\""), 3);
  for (int s = 0; s < 3; ++s) {
    const std::string st = "<Grid Name=\"state_" + state_name(s) + "\"";
    std::size_t p = xml.find(st);
    ASSERT_NE(p, std::string::npos);
    std::ostringstream t;
    t << "<Time Value=\"" << demo::state_time(s) << "\"/>";
    EXPECT_NE(xml.find(t.str(), p), std::string::npos) << t.str();
    EXPECT_EQ(count(xml, "states.h5:/states/" + state_name(s) + "/coordinates<"), 2);
  }
  for (const char* a : {"displacement", "velocity", "node_id", "plastic_strain", "deleted", "element_id", "part_id"})
    EXPECT_EQ(count(xml, std::string("Attribute Name=\"") + a + "\""), 6) << a;
  EXPECT_EQ(count(xml, "Attribute Name=\"stress\" AttributeType=\"Matrix\" Center=\"Cell\""), 6);
  EXPECT_EQ(count(xml, "Attribute Name=\"history\" AttributeType=\"Matrix\" Center=\"Cell\""), 3);  // hex block only
  EXPECT_EQ(count(xml, "NumberType=\"UChar\" Precision=\"1\""), 6);
  check_references(xml, dir / "states.h5");
}

TEST(PostXdmf, RewrittenAfterEveryState) {
  fs::path dir = fresh_dir("xdmf_each");
  ResultMesh mesh = demo::make_mesh(2, 2, 2);
  StatesWriter w(dir, mesh);
  EXPECT_EQ(count(slurp(dir / "states.xdmf"), "CollectionType=\"Spatial\""), 0);
  demo::StateData data;
  for (int s = 0; s < 3; ++s) {
    data.fill(mesh, s);
    w.write(data.view(demo::state_time(s)));
    const std::string xml = slurp(dir / "states.xdmf");
    ASSERT_NO_THROW(check_xml_nesting(xml));
    EXPECT_EQ(count(xml, "CollectionType=\"Spatial\""), s + 1);
    check_references(xml, dir / "states.h5");
  }
  EXPECT_FALSE(fs::exists(dir / "states.xdmf.tmp"));
}

// ---- errors ---------------------------------------------------------------

TEST(PostStates, BadMeshAndStateAreRejected) {
  fs::path dir = fresh_dir("bad");
  ResultMesh m = demo::make_mesh(2, 2, 2);
  ResultMesh wrong = m;
  wrong.blocks[0].connectivity[3] = static_cast<int>(m.node_ids.size());
  EXPECT_THROW(StatesWriter(dir, wrong), std::invalid_argument);
  wrong = m;
  wrong.blocks[1].element_type = "hex20";
  EXPECT_THROW(StatesWriter(dir, wrong), std::invalid_argument);
  wrong = m;
  wrong.blocks[1].name = m.blocks[0].name;
  EXPECT_THROW(StatesWriter(dir, wrong), std::invalid_argument);
  StatesWriter w(dir, m);
  demo::StateData data;
  data.fill(m, 0);
  StateView v = data.view(0.0);
  v.blocks.pop_back();
  EXPECT_THROW(w.write(v), std::invalid_argument);
  v = data.view(0.0);
  v.blocks[0].history = nullptr;  // block 0 has 2 history variables
  EXPECT_THROW(w.write(v), std::invalid_argument);
  EXPECT_EQ(w.states_written(), 0);
  EXPECT_NO_THROW(w.write(data.view(0.0)));
}

TEST(PostStates, FailuresThrowWithPathAndPrintNothing) {
  fs::path dir = fresh_dir("errors");
  fs::create_directories(dir);
  std::ofstream(dir / "plain_file") << "x";
  ResultMesh m = demo::make_mesh(2, 2, 2);
  try {
    StatesWriter w(dir / "plain_file" / "sub", m);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plain_file"), std::string::npos) << e.what();
  }
  // states.h5 taken by a directory: H5Fcreate fails inside HDF5.
  fs::create_directories(dir / "out" / "states.h5");
  ::testing::internal::CaptureStderr();
  try {
    StatesWriter w(dir / "out", m);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "out" / "states.h5").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace hbm
