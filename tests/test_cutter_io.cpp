#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/cutter_io.h"
#include "core/file_bytes.h"
#include "cutter_bytes.h"

using namespace hexcut;
using namespace hexcut::test;
using nlohmann::json;

namespace {

std::string model_path(const std::string& file) {
  return std::string(HEXCUT_MODELS_DIR) + "/" + file;
}

Result<CutterSet> from_bytes(const std::string& bytes, const std::string& name) {
  return load_cutters_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                  name);
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

bool any_has(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines) {
    if (has(l, part)) return true;
  }
  return false;
}

// Loading `bytes` as `name` fails with a message naming the file and holding `part`.
void check_fails(const std::string& bytes, const std::string& name, const std::string& part) {
  Result<CutterSet> set = from_bytes(bytes, name);
  REQUIRE_FALSE(set.ok());
  INFO(set.message());
  CHECK(has(set.message(), name + ": "));
  CHECK(has(set.message(), part));
}

// The one surface of a set, checked to be the only one.
const SurfaceReport& only_report(const Result<CutterSet>& set) {
  REQUIRE(set.ok());
  REQUIRE(set->reports.size() == 1);
  return set->reports[0];
}

// Sum of the triangles' doubled area vectors: its direction is where they face.
Vec3 facing(const TriSurface& s) {
  Vec3 sum = Vec3::Zero();
  for (const auto& t : s.triangles) {
    sum += (s.vertices[t[1]] - s.vertices[t[0]]).cross(s.vertices[t[2]] - s.vertices[t[0]]);
  }
  return sum;
}

double tet_volume(const TriSurface& s) {
  double v = 0;
  for (const auto& t : s.triangles) {
    v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]])) / 6;
  }
  return v;
}

GltfBuilder cube_gltf(const json& node_extra = json::object(), int index_type = 5125) {
  GltfBuilder b;
  const int positions = b.add_positions(cube_corners());            // accessor 0, view 0
  const int indices = b.add_indices(cube_triangles(), index_type);  // accessor 1, view 1
  const int mesh = b.add_mesh(positions, indices, 4, "cube");
  json node = {{"name", "cube"}, {"mesh", mesh}};
  node.update(node_extra);
  b.add_node(node);
  return b;
}

void check_unit_cube(const Result<CutterSet>& set) {
  const SurfaceReport& r = only_report(set);
  CHECK(r.triangles == 12);
  CHECK(r.vertices == 8);
  CHECK(r.closed);
  CHECK_FALSE(r.flipped);
  CHECK(r.signed_volume == Approx(1.0).margin(1e-12));
  CHECK(r.area == Approx(6.0).margin(1e-12));
}

}  // namespace

TEST_CASE("cutter_io: every good model loads with the counts and volumes of models.json") {
  Result<std::string> text = read_file_bytes(model_path("models.json"));
  REQUIRE(text.ok());
  const json models = json::parse(text.value());
  int files = 0;
  for (const auto& [model, facts] : models.items()) {
    if (!facts.contains("files")) continue;  // the bad/ files, tested below
    for (const std::string file : facts["files"]) {
      INFO(file);
      Result<CutterSet> set = load_cutters(model_path(file));
      REQUIRE(set.ok());
      ++files;
      const json& parts = facts["parts"];
      REQUIRE(set->reports.size() == parts.size());
      REQUIRE(set->surfaces.size() == parts.size());
      for (size_t i = 0; i < parts.size(); ++i) {
        const SurfaceReport& r = set->reports[i];
        const json& p = parts[i];
        INFO(r.name);
        CHECK(r.vertices == p["vertices"].get<int64_t>());
        CHECK(r.triangles == p["triangles"].get<int64_t>());
        CHECK(r.closed == p["watertight"].get<bool>());
        CHECK(r.open_edges == p["boundary_edges"].get<int64_t>());
        CHECK(r.signed_volume == Approx(p["signed_volume_mesh"].get<double>()).margin(1e-6));
        CHECK(r.area == Approx(p["area_mesh"].get<double>()).margin(1e-6));
        for (int k = 0; k < 3; ++k) {
          CHECK(r.bbox.lo[k] == Approx(p["bbox"][0][k].get<double>()).margin(1e-6));
          CHECK(r.bbox.hi[k] == Approx(p["bbox"][1][k].get<double>()).margin(1e-6));
        }
        CHECK_FALSE(r.flipped);
        CHECK(r.degenerate_dropped == 0);
        CHECK(r.inconsistent_edges == 0);
        CHECK(set->surfaces[i].vertices.size() == static_cast<size_t>(r.vertices));
        CHECK(set->surfaces[i].closed == r.closed);
      }
      CHECK(set->warnings.empty());
    }
  }
  CHECK(files == 11);
}

TEST_CASE("cutter_io: glTF part names come from the nodes") {
  Result<CutterSet> set = load_cutters(model_path("two_cylinders.glb"));
  REQUIRE(set.ok());
  REQUIRE(set->surfaces.size() == 2);
  CHECK(set->surfaces[0].name == "cyl_z");
  CHECK(set->surfaces[1].name == "cyl_x");
}

TEST_CASE("cutter_io: two primitives of one mesh are two surfaces, never welded together") {
  Result<CutterSet> set = load_cutters(model_path("two_cylinders_one_mesh.glb"));
  REQUIRE(set.ok());
  REQUIRE(set->surfaces.size() == 2);
  for (const TriSurface& s : set->surfaces) {
    CHECK(s.vertices.size() == 4226);
    CHECK(s.closed);
  }
  CHECK(set->surfaces[0].name == "two_cylinders/0");
  CHECK(set->surfaces[1].name == "two_cylinders/1");
}

TEST_CASE("cutter_io: loading from memory gives what loading the file gives") {
  Result<std::string> bytes = read_file_bytes(model_path("torus.glb"));
  REQUIRE(bytes.ok());
  Result<CutterSet> memory = from_bytes(bytes.value(), "torus.glb");
  Result<CutterSet> file = load_cutters(model_path("torus.glb"));
  REQUIRE(memory.ok());
  REQUIRE(file.ok());
  CHECK(memory->surfaces[0].vertices == file->surfaces[0].vertices);
  CHECK(memory->surfaces[0].triangles == file->surfaces[0].triangles);
  CHECK(memory->source == "torus.glb");
}

TEST_CASE("cutter_io: each bad file fails with its own message") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.glb",
       "truncated.glb: truncated GLB: header declares 152760 bytes, file has 76380"},
      {"bad_indices.glb",
       "bad_indices.glb: mesh 'sphere_bad_indices' primitive 0: index 2567 out of range (2562 "
       "vertices)"},
      {"missing_buffer.gltf", "missing_buffer.gltf: buffer 0 'missing_buffer.bin' not found"},
      {"nan_positions.glb",
       "nan_positions.glb: mesh 'sphere_nan' primitive 0: non-finite coordinate at vertex 3"},
      {"nan_positions.stl", "nan_positions.stl: non-finite coordinate in triangle "},
      {"empty_mesh.glb", "empty_mesh.glb: no triangles"},
      {"no_mesh.glb", "no_mesh.glb: no triangle meshes in the scene"},
      {"empty.stl", "empty.stl: no triangles"},
      {"not_gltf.glb",
       "not_gltf.glb: not a glTF file (starts with \"solid no\"), and as STL: no "
       "triangles"},
  };
  // Every bad file models.json lists is either here or among the geometric ones below.
  Result<std::string> text = read_file_bytes(model_path("models.json"));
  REQUIRE(text.ok());
  std::set<std::string> listed;
  const json models = json::parse(text.value());  // items() does not keep a temporary alive
  for (const auto& [key, facts] : models.items()) {
    if (key.rfind("bad/", 0) == 0) listed.insert(key.substr(4));
  }
  std::set<std::string> covered = {"open_sphere.glb", "open_sphere_cap.glb", "inverted_sphere.glb",
                                   "mixed_winding_sphere.glb"};
  for (const auto& c : cases) covered.insert(c.first);
  for (const std::string& file : listed) CHECK(covered.count(file) == 1);

  std::set<std::string> messages;
  for (const auto& [file, expected] : cases) {
    INFO(file);
    Result<CutterSet> set = load_cutters(model_path("bad/" + file));
    REQUIRE_FALSE(set.ok());
    CHECK(has(set.message(), expected));
    messages.insert(set.message());
  }
  CHECK(messages.size() == cases.size());
}

TEST_CASE("cutter_io: open, inverted and mixed-winding spheres load with their problem") {
  for (const char* file : {"bad/open_sphere.glb", "bad/open_sphere.stl"}) {
    INFO(file);
    const SurfaceReport r = only_report(load_cutters(model_path(file)));
    CHECK(r.open_edges == 3);
    CHECK(r.triangles == 5119);
    CHECK_FALSE(r.closed);
    CHECK(r.nonmanifold_edges == 0);
    CHECK(r.inconsistent_edges == 0);
    CHECK(surface_orientation(r) == "open");
  }
  {
    const SurfaceReport r = only_report(load_cutters(model_path("bad/open_sphere_cap.glb")));
    CHECK(r.triangles == 5120 - 356);
    CHECK(r.open_edges > 3);
    CHECK_FALSE(r.closed);
  }
  for (const char* file : {"bad/inverted_sphere.glb", "bad/inverted_sphere.stl"}) {
    INFO(file);
    Result<CutterSet> set = load_cutters(model_path(file));
    const SurfaceReport r = only_report(set);
    CHECK(r.closed);
    CHECK(r.flipped);
    CHECK(r.signed_volume == Approx(0.1792063).margin(1e-6));
    CHECK(surface_orientation(r) == "inward, flipped");
    CHECK(any_has(set->warnings, "flipped to outward"));
    // The surface itself now faces outward, not just its report.
    CHECK(tet_volume(set->surfaces[0]) == Approx(0.1792063).margin(1e-6));
  }
  {
    // The triangles of its x > 0 half reversed: those, the fewer, are turned back.
    Result<CutterSet> set = load_cutters(model_path("bad/mixed_winding_sphere.glb"));
    const SurfaceReport r = only_report(set);
    CHECK(r.rewound == 2528);
    CHECK(r.inconsistent_edges == 0);
    CHECK(r.open_edges == 0);
    CHECK(r.closed);
    CHECK_FALSE(r.flipped);
    CHECK(surface_orientation(r) == "outward");
    CHECK(r.signed_volume == Approx(0.1792063).margin(1e-6));
    CHECK(tet_volume(set->surfaces[0]) == Approx(0.1792063).margin(1e-6));
    CHECK(any_has(set->warnings, "2528 triangles wound against their neighbours reversed"));
  }
}

TEST_CASE("cutter_io: triangles wound against their neighbours are reversed, the most kept") {
  auto cube_with_reversed = [](int count) {
    Triangles triangles = cube_triangles();
    for (int i = 0; i < count; ++i) std::swap(triangles[i][1], triangles[i][2]);
    return from_bytes(binary_stl(cube_corners(), triangles), "cube.stl");
  };
  {
    const Result<CutterSet> set = cube_with_reversed(1);
    const SurfaceReport& r = only_report(set);
    CHECK(r.rewound == 1);
    CHECK(r.closed);
    CHECK_FALSE(r.flipped);
    CHECK(r.signed_volume == Approx(1.0).margin(1e-12));
    CHECK(any_has(set->warnings, "1 triangles wound against their neighbours reversed"));
  }
  {
    // Seven of twelve reversed: the five others are turned to agree with them, inward, and
    // the closed surface is then turned outward as a whole.
    const Result<CutterSet> set = cube_with_reversed(7);
    const SurfaceReport& r = only_report(set);
    CHECK(r.rewound == 5);
    CHECK(r.closed);
    CHECK(r.flipped);
    CHECK(tet_volume(set->surfaces[0]) == Approx(1.0).margin(1e-12));
  }
  {
    // A Moebius strip has no consistent winding: it stays as it came, reported inconsistent.
    const int segments = 12;
    std::vector<Vec3> corners;
    for (int k = 0; k < segments; ++k) {
      const double angle = 2 * M_PI * k / segments;
      const Vec3 centre(std::cos(angle), std::sin(angle), 0);
      const Vec3 across =
          0.2 * (std::cos(angle / 2) * centre + std::sin(angle / 2) * Vec3::UnitZ());
      corners.push_back(centre + across);
      corners.push_back(centre - across);
    }
    Triangles triangles;
    for (int k = 0; k < segments; ++k) {
      const uint32_t a = 2 * k, b = 2 * k + 1;
      // After the last segment the strip comes back turned over: the sides swap.
      const uint32_t c = k + 1 < segments ? a + 2 : 1, d = k + 1 < segments ? b + 2 : 0;
      triangles.push_back({a, b, d});
      triangles.push_back({a, d, c});
    }
    const Result<CutterSet> set = from_bytes(binary_stl(corners, triangles), "moebius.stl");
    const SurfaceReport& r = only_report(set);
    CHECK(r.rewound == 0);
    CHECK(r.inconsistent_edges > 0);
    CHECK(r.open_edges > 0);
    CHECK_FALSE(r.closed);
  }
}

TEST_CASE("cutter_io: a mirroring node transform keeps the winding outward") {
  for (const json& mirror : {json{{"scale", {-1, 1, 1}}},
                             json{{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, 0, 0, 0, 0, 1}}}}) {
    INFO(mirror.dump());
    Result<CutterSet> set = from_bytes(cube_gltf(mirror).glb(), "mirror.glb");
    const SurfaceReport& r = only_report(set);
    CHECK(r.closed);
    CHECK_FALSE(r.flipped);
    CHECK(r.signed_volume > 0);
    CHECK(set->warnings.empty());
  }
  const SurfaceReport r =
      only_report(from_bytes(cube_gltf({{"scale", {-1, 1, 1}}}).glb(), "mirror.glb"));
  CHECK(r.bbox.lo.isApprox(Vec3(-1, 0, 0)));
  CHECK(r.signed_volume == Approx(1.0));
}

TEST_CASE("cutter_io: node transforms compose down the tree (translation, rotation, scale)") {
  GltfBuilder b;
  const int positions = b.add_positions(cube_corners());
  const int mesh = b.add_mesh(positions, b.add_indices(cube_triangles()));
  const int child = b.add_node({{"mesh", mesh}, {"scale", {2, 1, 1}}}, false);
  // 90 degrees about z: (x, y) -> (-y, x); then moved by (10, 0, 0).
  const double h = std::sqrt(0.5);
  b.add_node({{"translation", {10, 0, 0}}, {"rotation", {0, 0, h, h}}, {"children", {child}}});
  const SurfaceReport r = only_report(from_bytes(b.glb(), "tree.glb"));
  CHECK(r.bbox.lo.isApprox(Vec3(9, 0, 0), 1e-12));
  CHECK(r.bbox.hi.isApprox(Vec3(10, 2, 1), 1e-12));
  CHECK(r.signed_volume == Approx(2.0));
  CHECK(r.closed);
}

TEST_CASE("cutter_io: u8, u16 and u32 indices, interleaved positions with a byte stride") {
  for (int type : {5121, 5123, 5125}) {
    INFO(type);
    check_unit_cube(from_bytes(cube_gltf(json::object(), type).glb(), "cube.glb"));
  }
  // Each position followed by 4 bytes of something else: stride 16.
  GltfBuilder b;
  std::string interleaved;
  for (const Vec3& p : cube_corners()) {
    interleaved += component_bytes({p.x(), p.y(), p.z()}, 5126) + "\x7f\x7f\x7f\x7f";
  }
  const int positions = b.add_accessor(b.add_view(interleaved, 16), 5126, 8, "VEC3");
  b.add_node({{"mesh", b.add_mesh(positions, b.add_indices(cube_triangles(), 5123))}});
  check_unit_cube(from_bytes(b.glb(), "strided.glb"));
}

TEST_CASE("cutter_io: normalised integer positions and sparse accessors") {
  for (int type : {5121, 5123}) {
    INFO(type);
    const double one = type == 5121 ? 255 : 65535;
    std::vector<double> values;
    for (const Vec3& p : cube_corners())
      values.insert(values.end(), {p.x() * one, p.y() * one, p.z() * one});
    GltfBuilder b;
    const int positions =
        b.add_accessor(b.add_view(component_bytes(values, type)), type, 8, "VEC3", 0, true);
    b.add_node({{"mesh", b.add_mesh(positions, b.add_indices(cube_triangles()))}});
    check_unit_cube(from_bytes(b.glb(), "quantized.glb"));
  }
  // Corner 6 stored dented inward; the sparse substitution puts it back at (1, 1, 1).
  std::vector<Vec3> dented = cube_corners();
  dented[6] = Vec3(0.5, 0.5, 0.5);
  GltfBuilder b;
  const int positions = b.add_positions(dented);
  b.doc["accessors"][positions]["sparse"] = {
      {"count", 1},
      {"indices",
       {{"bufferView", b.add_view(component_bytes({6}, 5123))}, {"componentType", 5123}}},
      {"values", {{"bufferView", b.add_view(component_bytes({1, 1, 1}, 5126))}}}};
  b.add_node({{"mesh", b.add_mesh(positions, b.add_indices(cube_triangles()))}});
  check_unit_cube(from_bytes(b.glb(), "sparse.glb"));
}

TEST_CASE("cutter_io: triangle strips and fans follow the glTF winding rules") {
  // A cube as one strip of 14 indices (12 triangles, no degenerate ones).
  GltfBuilder strip;
  const std::vector<uint32_t> sequence = {0, 1, 4, 5, 6, 1, 2, 0, 3, 4, 7, 6, 3, 2};
  const int corners = strip.add_positions(cube_corners());
  strip.add_node({{"mesh", strip.add_mesh(corners, strip.add_indices(sequence, 5121), 5)}});
  check_unit_cube(from_bytes(strip.glb(), "strip.glb"));

  // A hexagon as a fan about its centre, not indexed: 6 triangles facing +z.
  const double pi = std::acos(-1.0);
  std::vector<Vec3> fan = {Vec3(0, 0, 0)};
  for (int k = 0; k < 6; ++k) fan.push_back(Vec3(std::cos(k * pi / 3), std::sin(k * pi / 3), 0));
  fan.push_back(fan[1]);
  GltfBuilder b;
  b.add_node({{"mesh", b.add_mesh(b.add_positions(fan), -1, 6)}});
  Result<CutterSet> set = from_bytes(b.glb(), "fan.glb");
  const SurfaceReport& r = only_report(set);
  CHECK(r.input_triangles == 6);
  CHECK(r.vertices == 7);  // the closing rim vertex welds onto the first
  CHECK(r.open_edges == 6);
  CHECK(r.inconsistent_edges == 0);
  CHECK(r.area == Approx(1.5 * std::sqrt(3.0)));
  const Vec3 f = facing(set->surfaces[0]);
  CHECK(f.z() > 0);
  CHECK(f.head<2>().norm() < 1e-12);
}

TEST_CASE("cutter_io: non-triangle primitives are skipped with a warning") {
  GltfBuilder b = cube_gltf();
  const int lines = b.add_indices(std::vector<uint32_t>{0, 1, 1, 2});
  b.doc["meshes"][0]["primitives"].push_back(
      {{"attributes", {{"POSITION", 0}}}, {"indices", lines}, {"mode", 1}});
  Result<CutterSet> set = from_bytes(b.glb(), "lines.glb");
  check_unit_cube(set);
  CHECK(any_has(set->warnings, "lines.glb: mesh 'cube' primitive 1: mode 1 is not triangles"));

  GltfBuilder only_lines;
  const int corners = only_lines.add_positions(cube_corners());
  const int line = only_lines.add_indices(std::vector<uint32_t>{0, 1});
  only_lines.add_node({{"mesh", only_lines.add_mesh(corners, line, 1)}});
  Result<CutterSet> none = from_bytes(only_lines.glb(), "only_lines.glb");
  REQUIRE_FALSE(none.ok());
  CHECK(has(none.message(), "no triangle meshes in the scene"));
}

TEST_CASE("cutter_io: .gltf with a data URI, an external .bin beside the file") {
  GltfBuilder b = cube_gltf();
  check_unit_cube(from_bytes(b.gltf(), "embedded.gltf"));

  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hexcut_cutter_io_" + std::to_string(std::random_device()()));
  std::filesystem::create_directories(dir);
  json doc = json::parse(b.gltf());
  doc["buffers"][0]["uri"] = "cube%20data.bin";
  std::string bin = b.bin;
  bin.resize(doc["buffers"][0]["byteLength"].get<size_t>(), '\0');
  REQUIRE(write_file_bytes((dir / "cube.gltf").string(), doc.dump()).ok());
  REQUIRE(write_file_bytes((dir / "cube data.bin").string(), bin).ok());
  check_unit_cube(load_cutters((dir / "cube.gltf").string()));

  // From memory the same document has no way to its buffer.
  Result<CutterSet> memory = from_bytes(doc.dump(), "cube.gltf");
  REQUIRE_FALSE(memory.ok());
  CHECK(has(memory.message(), "cube.gltf: buffer 0 'cube data.bin' not found (missing buffer"));

  std::filesystem::remove(dir / "cube data.bin");
  Result<CutterSet> missing = load_cutters((dir / "cube.gltf").string());
  REQUIRE_FALSE(missing.ok());
  CHECK(has(missing.message(), "cube.gltf: buffer 0 'cube data.bin' not found"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("cutter_io: hostile glTF sizes and structures are clean errors") {
  const auto fails_with = [](const std::string& bytes, const std::string& part) {
    check_fails(bytes, "hostile.glb", part);
  };
  SECTION("an accessor claiming 2^31 indices") {
    GltfBuilder b = cube_gltf();
    b.doc["accessors"][1]["count"] = 1ull << 31;
    fails_with(b.glb(), "accessor 1: 2147483648 elements of 4 bytes from offset 0 exceed");
  }
  SECTION("a buffer larger than the file") {
    GltfBuilder b = cube_gltf();
    json doc = json::parse(b.gltf());
    doc["buffers"][0].erase("uri");
    doc["buffers"][0]["byteLength"] = 1ull << 40;
    fails_with(glb_bytes(doc.dump(), b.bin),
               "buffer 0 declares 1099511627776 bytes, the BIN chunk holds 240");
  }
  SECTION("a buffer view past its buffer") {
    GltfBuilder b = cube_gltf();
    b.doc["bufferViews"][1]["byteOffset"] = 1ull << 33;
    fails_with(b.glb(), "buffer view 1 (144 bytes from 8589934592) exceeds buffer 0 (240 bytes)");
  }
  SECTION("a BIN chunk past the end of the file") {
    std::string glb = cube_gltf().glb();
    const size_t json_length =
        static_cast<unsigned char>(glb[12]) | static_cast<unsigned char>(glb[13]) << 8;
    glb[20 + json_length + 1] = '\x7f';  // BIN chunk length += 0x7f00
    fails_with(glb, "truncated GLB: BIN chunk declares");
  }
  SECTION("deeply nested JSON") {
    GltfBuilder b = cube_gltf();
    json deep = 1;
    for (int i = 0; i < 1000; ++i) deep = json::array({deep});
    b.doc["extras"] = deep;
    fails_with(b.glb(), "JSON nested deeper than 64 levels");
  }
  SECTION("a cycle in the node tree") {
    GltfBuilder b = cube_gltf();
    b.doc["nodes"][0]["children"] = {0};
    fails_with(b.glb(), "node 0 is reached twice in the scene graph");
  }
  SECTION("a missing node") {
    GltfBuilder b = cube_gltf();
    b.doc["scenes"][0]["nodes"].push_back(7);
    fails_with(b.glb(), "node 7 does not exist");
  }
  SECTION("float indices") {
    GltfBuilder b = cube_gltf();
    b.doc["accessors"][1]["componentType"] = 5126;
    fails_with(b.glb(), "mesh 'cube' primitive 0: indices are not unsigned");
  }
  SECTION("Draco compression") {
    GltfBuilder b = cube_gltf();
    b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
    fails_with(b.glb(), "requires KHR_draco_mesh_compression, which hexcut cannot decode");
  }
  SECTION("not JSON inside") { fails_with(glb_bytes("{\"asset\": ", ""), "invalid JSON"); }
  SECTION("glTF 1.0") {
    GltfBuilder b = cube_gltf();
    b.doc["asset"]["version"] = "1.0";
    fails_with(b.glb(), "not glTF 2.0");
  }
  SECTION("an infinite transform") {
    fails_with(cube_gltf({{"scale", {1e308, 1e308, 1e308}}, {"translation", {1e308, 0, 0}}}).glb(),
               "is non-finite after the transform");
  }
}

TEST_CASE("cutter_io: -0 welds onto 0, degenerate triangles dropped and counted, extra indices") {
  GltfBuilder b;
  Triangles triangles = cube_triangles();
  triangles.push_back({0, 0, 1});  // repeated vertex
  triangles.push_back({0, 1, 8});  // zero area: corner 8 lies on the edge 0-1
  std::vector<Vec3> corners = cube_corners();
  corners.push_back(Vec3(0.5, 0, 0));
  // Corner 0 again as -0: the same position, so it welds onto corner 0.
  corners.push_back(Vec3(-0.0, 0, -0.0));
  triangles[0][0] = 9;
  std::vector<uint32_t> flat;
  for (const auto& t : triangles) flat.insert(flat.end(), t.begin(), t.end());
  flat.push_back(3);  // one index too many
  const int positions = b.add_positions(corners);
  b.add_node({{"mesh", b.add_mesh(positions, b.add_indices(flat))}});
  Result<CutterSet> set = from_bytes(b.glb(), "degenerate.glb");
  const SurfaceReport& r = only_report(set);
  CHECK(r.input_triangles == 14);
  CHECK(r.degenerate_dropped == 2);
  CHECK(r.triangles == 12);
  CHECK(r.vertices == 8);
  CHECK(r.closed);
  CHECK(any_has(set->warnings, "2 degenerate triangles dropped"));
  CHECK(any_has(set->warnings, "1 trailing indices ignored"));
}

TEST_CASE(
    "cutter_io: a face two solids share is dropped, their union kept, and duplicate triangles") {
  // Two unit cubes side by side along x, sharing the face x = 1 (triangulated alike: the
  // second cube's triangles there are the first's, reversed), and one triangle twice.
  std::vector<Vec3> corners = cube_corners();
  Triangles triangles = cube_triangles();
  for (const Vec3& p : cube_corners()) corners.push_back(p + Vec3(1, 0, 0));
  const Triangles cube = cube_triangles();
  for (size_t i = 0; i < 10; ++i)  // all but its face x = 0, the last two triangles
    triangles.push_back({cube[i][0] + 8, cube[i][1] + 8, cube[i][2] + 8});
  for (size_t i : {6, 7}) triangles.push_back({cube[i][0], cube[i][2], cube[i][1]});
  triangles.push_back(triangles[0]);
  Result<CutterSet> set = from_bytes(binary_stl(corners, triangles), "pair.stl");
  const SurfaceReport& r = only_report(set);
  CHECK(r.input_triangles == 25);
  CHECK(r.internal_dropped == 4);  // the shared face, two triangles from each cube
  CHECK(r.duplicate_dropped == 1);
  CHECK(r.triangles == 20);
  CHECK(r.vertices == 12);
  CHECK(r.closed);
  CHECK(r.signed_volume == Approx(2.0));
  CHECK(any_has(set->warnings, "4 triangles of faces shared by touching solids dropped"));
  CHECK(any_has(set->warnings, "1 duplicate triangles dropped"));
  // A triangle and its reverse alone are a fold, not a face between solids: both stay.
  const Triangles fold{{0, 1, 2}, {0, 2, 1}};
  const Result<CutterSet> fold_set = from_bytes(binary_stl(corners, fold), "fold.stl");
  const SurfaceReport& folded = only_report(fold_set);
  CHECK(folded.internal_dropped == 0);
  CHECK(folded.triangles == 2);
}

TEST_CASE("cutter_io: ASCII STL, and a binary STL whose header starts with \"solid\"") {
  check_unit_cube(from_bytes(ascii_stl(cube_corners(), cube_triangles(), "box"), "box.stl"));
  CHECK(only_report(from_bytes(ascii_stl(cube_corners(), cube_triangles(), "box"), "b.stl")).name ==
        "box");
  const std::string binary = binary_stl(cube_corners(), cube_triangles(), "solid cube");
  Result<CutterSet> set = from_bytes(binary, "cube.stl");
  check_unit_cube(set);
  CHECK(set->surfaces[0].name == "cube");

  // Two solids in one ASCII file, one of them a shifted copy: two surfaces.
  std::vector<Vec3> shifted = cube_corners();
  for (Vec3& p : shifted) p.x() += 3;
  const std::string two =
      ascii_stl(cube_corners(), cube_triangles(), "a") + ascii_stl(shifted, cube_triangles(), "b");
  Result<CutterSet> both = from_bytes(two, "two.stl");
  REQUIRE(both.ok());
  REQUIRE(both->reports.size() == 2);
  CHECK(both->reports[1].name == "b");
  CHECK(both->reports[1].bbox.lo.x() == 3);
}

TEST_CASE("cutter_io: STL soups split into edge-connected parts, touching corners or not") {
  std::vector<Vec3> corners = cube_corners();
  Triangles triangles = cube_triangles();
  // A second cube sharing only corner 6, (1, 1, 1), with the first.
  for (const Vec3& p : cube_corners()) corners.push_back(p + Vec3(1, 1, 1));
  for (const auto& t : cube_triangles()) triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  Result<CutterSet> set = from_bytes(binary_stl(corners, triangles), "pair.stl");
  REQUIRE(set.ok());
  REQUIRE(set->reports.size() == 2);
  for (const SurfaceReport& r : set->reports) {
    CHECK(r.vertices == 8);
    CHECK(r.closed);
    CHECK(r.signed_volume == Approx(1.0));
  }
  CHECK(set->reports[0].name == "pair#1");
  CHECK(set->reports[1].bbox.lo.isApprox(Vec3(1, 1, 1)));
}

TEST_CASE("cutter_io: broken STL files are clean errors") {
  const std::string binary = binary_stl(cube_corners(), cube_triangles());
  const auto fails_with = [](const std::string& bytes, const std::string& part) {
    check_fails(bytes, "broken.stl", part);
  };
  fails_with(binary.substr(0, binary.size() - 10),
             "truncated binary STL: header declares 12 triangles (684 bytes), file has 674");
  fails_with(binary + "xx",
             "binary STL size mismatch: header declares 12 triangles (684 bytes), file has 686");
  fails_with(binary.substr(0, 50), "truncated binary STL: 50 bytes, less than its 84-byte header");
  std::string ascii = ascii_stl(cube_corners(), cube_triangles(), "box");
  fails_with(ascii.substr(0, ascii.find("endloop", ascii.size() / 2)),
             "expected 'endloop', found the end of the file");
  const size_t vertex = ascii.find("vertex 1 ");
  fails_with(ascii.substr(0, vertex) + "vertex nan" + ascii.substr(vertex + 8),
             "ASCII STL line 6: non-finite coordinate");
  fails_with(ascii.substr(0, vertex) + "vertx" + ascii.substr(vertex + 6),
             "ASCII STL line 6: expected 'vertex', found 'vertx'");
  fails_with("solid empty\nendsolid empty\n", "no triangles");
  // Named .stl, content that is no STL reads as a (much too short) binary one.
  fails_with("hello world", "truncated binary STL: 11 bytes");
  CHECK(has(from_bytes("hello world", "torus.glb").message(),
            "torus.glb: not a glTF or STL file (starts with \"hello wo\")"));
  CHECK(has(from_bytes("", "void.stl").message(), "void.stl: empty file"));
}

TEST_CASE("cutter_io: the inspect report, as JSON and as text") {
  Result<CutterSet> set = load_cutters(model_path("bad/open_sphere.glb"));
  REQUIRE(set.ok());
  const json report = to_json(set.value());
  CHECK(report["file"] == model_path("bad/open_sphere.glb"));
  REQUIRE(report["parts"].size() == 1);
  const json& part = report["parts"][0];
  CHECK(part["triangles"] == 5119);
  CHECK(part["vertices"] == 2562);
  CHECK(part["closed"] == false);
  CHECK(part["orientation"] == "open");
  CHECK(part["volume"].is_null());
  CHECK(part["open_edges"] == 3);
  CHECK(part["problems"] == json::array({"open edges: 3"}));
  CHECK(part["bbox"][1][2].get<double>() == Approx(0.35));
  CHECK(report["totals"]["parts"] == 1);
  CHECK(report["totals"]["triangles"] == 5119);
  CHECK(report["warnings"].empty());

  Result<CutterSet> two = load_cutters(model_path("two_cylinders.glb"));
  REQUIRE(two.ok());
  const json totals = to_json(two.value())["totals"];
  CHECK(totals["closed_parts"] == 2);
  CHECK(totals["closed_volume"].get<double>() == Approx(2 * 0.2009812).margin(2e-6));
  const std::string text = format_inspect_report(two.value());
  CHECK(has(text, "two_cylinders.glb: 2 parts, 16896 triangles, 8452 vertices\n"));
  CHECK(has(text, "  cyl_z: 8448 triangles, 4226 vertices, closed, outward, volume 0.2009812"));
  CHECK(has(format_inspect_report(set.value()), "problems: open edges: 3"));
}
