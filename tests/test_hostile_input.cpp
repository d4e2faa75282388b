// Hostile bytes for every reader: random, truncated, damaged, and absurd declared sizes. Every
// outcome goes through the fuzz targets' soundness checks (tests/fuzz), so a loaded file must
// also be a sound one; the named cases must be refused with a message naming the file.
#include <catch2/catch.hpp>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "core/cutter_io.h"
#include "core/grid.h"
#include "core/utf8.h"
#include "core/vtk_io.h"
#include "tests/cutter_bytes.h"
#include "tests/fuzz/fuzz_bodies.h"

using namespace hexcut;
using namespace hexcut::test;
using nlohmann::json;

namespace {

fuzz::Outcome run(fuzz::FuzzBody body, const std::string& bytes) {
  return body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
}

std::string refusal(const std::string& bytes, const std::string& name) {
  Result<CutterSet> set =
      load_cutters_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name);
  REQUIRE_FALSE(set.ok());
  CHECK(set.message().rfind(name + ": ", 0) == 0);
  return set.message();
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string random_bytes(std::mt19937& rng, size_t n) {
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng());
  return s;
}

// Accessor 0: the 8 positions, accessor 1: the 36 indices (in this order: sequenced calls,
// not arguments, whose order of evaluation C++ leaves open).
GltfBuilder cube() {
  GltfBuilder b;
  const int positions = b.add_positions(cube_corners());
  const int indices = b.add_indices(cube_triangles());
  b.add_node({{"mesh", b.add_mesh(positions, indices, 4, "cube")}});
  return b;
}

std::string grid_vtk(VtkFormat format) {
  return write_vtk(make_grid_mesh(grid_spec(Box{Vec3::Zero(), Vec3(2, 1, 1)}, 2, 1, 1).value()), {},
                   format);
}

}  // namespace

TEST_CASE("hostile: random bytes, bare or behind a real file's magic, are refused soundly") {
  std::mt19937 rng(2024);
  const std::vector<std::pair<std::string, fuzz::FuzzBody>> readers = {
      {"", fuzz::fuzz_gltf},
      {"glTF\x02\0\0\0", fuzz::fuzz_gltf},
      {"{\"asset\":", fuzz::fuzz_gltf},
      {"", fuzz::fuzz_stl},
      {"solid x\n", fuzz::fuzz_stl},
      {"", fuzz::fuzz_vtk},
      {"# vtk DataFile Version 3.0\nx\nBINARY\nDATASET UNSTRUCTURED_GRID\n", fuzz::fuzz_vtk},
      {"<VTKFile type=\"UnstructuredGrid\">", fuzz::fuzz_vtk}};
  for (const auto& [magic, body] : readers) {
    for (size_t n : {0, 1, 7, 83, 84, 134, 1000, 5000}) {
      const fuzz::Outcome outcome = run(body, magic + random_bytes(rng, n));
      INFO(magic << " + " << n << " random bytes");
      CHECK(outcome.problem == "");
      CHECK_FALSE(outcome.accepted);
    }
  }
}

TEST_CASE("hostile: every truncation of a cutter file is refused or loads soundly") {
  const std::string ascii = ascii_stl(cube_corners(), cube_triangles(), "box");
  const std::vector<std::pair<std::string, fuzz::FuzzBody>> files = {
      {cube().glb(), fuzz::fuzz_gltf},
      {cube().gltf(), fuzz::fuzz_gltf},
      {binary_stl(cube_corners(), cube_triangles()), fuzz::fuzz_stl},
      {ascii, fuzz::fuzz_stl}};
  // The ASCII reader takes a file without "endsolid" (common, and harmless when whole), so a
  // cut right after a facet loads the facets before it; every other cut is refused.
  const auto loads = [&](const std::string& bytes, size_t n) {
    if (bytes != ascii) return false;
    const std::string head = bytes.substr(0, n);
    const size_t end = head.find_last_not_of(" \n");
    const bool after_facet =
        end != std::string::npos && end >= 7 && head.compare(end - 7, 8, "endfacet") == 0;
    return after_facet || n >= ascii.rfind("endsolid") + 8;
  };
  for (const auto& [bytes, body] : files) {
    REQUIRE(run(body, bytes).accepted);
    for (size_t n = 0; n < bytes.size(); ++n) {
      const fuzz::Outcome outcome = run(body, bytes.substr(0, n));
      INFO("the first " << n << " of " << bytes.size() << " bytes");
      CHECK(outcome.problem == "");
      CHECK(outcome.accepted == loads(bytes, n));
    }
  }
}

TEST_CASE("hostile: random damage of every reader's files gives sound outcomes") {
  std::mt19937 rng(99);
  const std::vector<std::pair<std::string, fuzz::FuzzBody>> files = {
      {cube().glb(), fuzz::fuzz_gltf},
      {cube().gltf(), fuzz::fuzz_gltf},
      {binary_stl(cube_corners(), cube_triangles()), fuzz::fuzz_stl},
      {ascii_stl(cube_corners(), cube_triangles(), "box"), fuzz::fuzz_stl},
      {grid_vtk(VtkFormat::kLegacyBinary), fuzz::fuzz_vtk},
      {grid_vtk(VtkFormat::kLegacyAscii), fuzz::fuzz_vtk},
      {grid_vtk(VtkFormat::kXmlAppended), fuzz::fuzz_vtk},
      {grid_vtk(VtkFormat::kXmlBase64), fuzz::fuzz_vtk}};
  for (const auto& [bytes, body] : files) {
    std::uniform_int_distribution<size_t> where(0, bytes.size() - 1);
    for (int trial = 0; trial < 200; ++trial) {
      std::string damaged = bytes;
      for (int k = 0; k < 1 + trial % 4; ++k) damaged[where(rng)] = static_cast<char>(rng());
      const fuzz::Outcome outcome = run(body, damaged);
      INFO("trial " << trial);
      CHECK(outcome.problem == "");
    }
  }
}

TEST_CASE("hostile: declared sizes that overflow or outgrow the file are refused") {
  // tinygltf keeps sizes in size_t, 32 bits in WebAssembly, where 2^32 + 3 would be 3: the
  // loader checks the sizes the JSON declares, so both builds refuse alike, in the same words.
  SECTION("an index count that wraps 32-bit arithmetic (2^32 + 3)") {
    GltfBuilder b = cube();
    b.doc["accessors"][1]["count"] = (1ull << 32) + 3;
    CHECK(refusal(b.glb(), "wrap.glb") ==
          "wrap.glb: mesh 'cube' primitive 0: accessor 1: 4294967299 elements of 4 bytes from "
          "offset 0 exceed buffer view 1 (144 bytes)");
  }
  SECTION("a buffer view 2^32 bytes longer than its buffer") {
    GltfBuilder b = cube();
    b.doc["bufferViews"][0]["byteLength"] = (1ull << 32) + 96;
    CHECK(has(refusal(b.glb(), "long.glb"),
              "primitive 0: buffer view 0 (4294967392 bytes from 0) exceeds buffer 0 (240 bytes)"));
  }
  SECTION("2^32 + 8 positions with no buffer view") {
    GltfBuilder b = cube();
    b.doc["accessors"][0].erase("bufferView");
    b.doc["accessors"][0]["count"] = (1ull << 32) + 8;
    CHECK(has(refusal(b.glb(), "zeros.glb"),
              "accessor 0: 4294967304 elements with no buffer view, more than the file's 240"));
  }
  SECTION("a byte stride of 2^32 + 12, and a component type of 2^32 + 5126") {
    GltfBuilder b = cube();
    b.doc["bufferViews"][0]["byteStride"] = (1ull << 32) + 12;
    CHECK(refusal(b.glb(), "stride.glb") ==
          "stride.glb: buffer view 0: byteStride 4294967308 is not a multiple of 4 up to 252");
    GltfBuilder c = cube();
    c.doc["accessors"][0]["componentType"] = (1ull << 32) + 5126;
    CHECK(refusal(c.glb(), "type.glb") ==
          "type.glb: accessor 0: componentType 4294972422 is not a glTF component type");
  }
  SECTION("an offset near 2^64 whose sum with the size wraps") {
    GltfBuilder b = cube();
    b.doc["accessors"][1]["byteOffset"] = 18446744073709551600ull;
    refusal(b.glb(), "offset.glb");
  }
  SECTION("2^31 positions with no buffer view (zeros backed by nothing)") {
    GltfBuilder b = cube();
    b.doc["accessors"][0].erase("bufferView");
    b.doc["accessors"][0]["count"] = 1ull << 31;
    CHECK(has(refusal(b.glb(), "zeros.glb"), "with no buffer view"));
  }
  SECTION("a sparse accessor claiming 2^31 substitutions") {
    GltfBuilder b = cube();
    b.doc["accessors"][0]["sparse"] = {{"count", 1ull << 31},
                                       {"indices", {{"bufferView", 1}, {"componentType", 5125}}},
                                       {"values", {{"bufferView", 0}}}};
    // tinygltf reads the count into an int, so the message shows it wrapped.
    CHECK(has(refusal(b.glb(), "sparse.glb"), "sparse count -2147483648 outside 1..8"));
  }
  SECTION("a byte stride of 2^31") {
    GltfBuilder b = cube();
    b.doc["bufferViews"][0]["byteStride"] = 1ull << 31;
    refusal(b.glb(), "stride.glb");
  }
  SECTION("a GLB header declaring 4 GiB") {
    std::string glb = cube().glb();
    std::memset(&glb[8], 0xFF, 4);
    CHECK(has(refusal(glb, "huge.glb"), "truncated GLB"));
  }
  SECTION("a binary STL declaring 2^32 - 1 triangles") {
    std::string stl = binary_stl(cube_corners(), cube_triangles());
    std::memset(&stl[80], 0xFF, 4);
    CHECK(has(refusal(stl, "many.stl"), "4294967295 triangles"));
  }
  SECTION("a binary STL whose size rule wraps 32-bit arithmetic") {
    // 84 + 50 n = 2^32 + 84 for n = 85899346: a wrapped size rule would call 84 bytes binary.
    std::string stl = binary_stl(cube_corners(), {});
    const uint32_t n = 85899346;
    std::memcpy(&stl[80], &n, 4);
    CHECK(has(refusal(stl, "wrap.stl"), "85899346 triangles"));
  }
  SECTION("VTK counts past 2^31 and 2^63") {
    const std::string head = "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\n";
    for (const std::string& body :
         {std::string("POINTS 2147483648 double\n0 0 0\n"),
          std::string("POINTS 99999999999999999999 double\n0 0 0\n"),
          std::string("POINTS 1 double\n0 0 0\nCELLS 4294967297 9\n8 0 0 0 0 0 0 0 0\n")}) {
      Result<VtkMesh> r = read_vtk(head + body, "count.vtk");
      INFO(body);
      REQUIRE_FALSE(r.ok());
      CHECK(r.message().rfind("count.vtk", 0) == 0);
    }
  }
}

TEST_CASE("hostile: names that are not UTF-8 reach the reports as UTF-8") {
  CHECK(valid_utf8("plain") == "plain");
  CHECK(valid_utf8("gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\x99\x82") ==
        "gr\xC3\xBC\xC3\x9F \xE2\x82\xAC \xF0\x9F\x99\x82");
  const std::string bad = "\xEF\xBF\xBD";
  CHECK(valid_utf8("caf\xE9") == "caf" + bad);                     // Latin-1
  CHECK(valid_utf8("\xC0\xAF") == bad + bad);                      // overlong '/'
  CHECK(valid_utf8("\xED\xA0\x80") == bad + bad + bad);            // a surrogate
  CHECK(valid_utf8("\xF4\x90\x80\x80") == bad + bad + bad + bad);  // past U+10FFFF
  CHECK(valid_utf8("\xE2\x82") == bad + bad);                      // cut short
  // An ASCII STL solid named in Latin-1, from a file whose name is not UTF-8 either.
  const std::string stl = ascii_stl(cube_corners(), cube_triangles(), "W\xFCrfel");
  Result<CutterSet> set = load_cutters_from_memory(reinterpret_cast<const uint8_t*>(stl.data()),
                                                   stl.size(), "/tmp/\xE9.stl");
  REQUIRE(set.ok());
  CHECK(set->surfaces[0].name == "W" + bad + "rfel");
  CHECK(set->source == "/tmp/" + bad + ".stl");
  const std::string text = to_json(set.value()).dump();  // throws on invalid UTF-8
  CHECK(text.find("W" + bad + "rfel") != std::string::npos);
}

TEST_CASE("hostile: ASCII values that an integer array type cannot hold are refused") {
  // Read as integers they would be rounded on the way out again: the file would not round-trip.
  const std::string legacy =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 8 double\n"
      "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\nCELLS 1 9\n8 0 1 2 3 4 5 6 7\n"
      "CELL_TYPES 1\n12\nCELL_DATA 1\n";
  const auto field = [&](const std::string& type, const std::string& value) {
    return read_vtk(legacy + "SCALARS q " + type + " 1\nLOOKUP_TABLE default\n" + value + "\n",
                    "int.vtk");
  };
  REQUIRE(field("int", "-7").ok());
  CHECK(field("int", "-7")->cell_fields.at(0).values == std::vector<double>{-7});
  CHECK(field("float", "0.5").ok());
  for (const auto& [type, value] :
       std::vector<std::pair<std::string, std::string>>{{"int", "0.5"},
                                                        {"int", "nan"},
                                                        {"unsigned_char", "-1"},
                                                        {"unsigned_char", "256"},
                                                        {"short", "40000"}}) {
    Result<VtkMesh> r = field(type, value);
    INFO(type << " " << value);
    REQUIRE_FALSE(r.ok());
    CHECK(has(r.message(), "'" + value + "' is not a number of type " + type));
  }
  std::string vtu = grid_vtk(VtkFormat::kXmlBase64);
  const size_t cells = vtu.find("<CellData");
  REQUIRE(cells != std::string::npos);
  vtu.insert(vtu.find('>', cells) + 1,
             "<DataArray type=\"Int32\" Name=\"q\" format=\"ascii\">1 2.5</DataArray>");
  Result<VtkMesh> r = read_vtk(vtu, "int.vtu");
  REQUIRE_FALSE(r.ok());
  CHECK(has(r.message(), "'2.5' is not a number of type Int32"));
}
