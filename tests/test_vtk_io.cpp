#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "core/base64.h"
#include "core/byte_order.h"
#include "core/file_bytes.h"
#include "core/grid.h"
#include "core/vtk_io.h"

using namespace hexcut;

namespace {

// A 3x2x2 grid with every node moved a little (deterministically) and regions 0..2.
HexMesh distorted_mesh() {
  auto spec = grid_spec(Box{Vec3(-1, 0, 0), Vec3(2, 1, 0.5)}, 3, 2, 2);
  HexMesh mesh = make_grid_mesh(spec.value());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (double& x : mesh.positions) x += jitter(rng) / 3.0;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) mesh.hex_region[h] = h % 3;
  return mesh;
}

std::vector<CellField> some_fields(const HexMesh& mesh) {
  CellField a{"scaled_jacobian", {}, false}, b{"flag", {}, true};
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    a.values.push_back(h == 0 ? -0.0 : std::sqrt(2.0) / (h + 3) + 1e-300 * h);
    b.values.push_back(h % 2 ? -7 : 123456);
  }
  return {a, b};
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

Result<VtkMesh> read(const std::string& text) { return read_vtk(text, "test.vtk"); }

// The message of a read that must fail.
std::string failure(const std::string& text) {
  auto r = read(text);
  REQUIRE_FALSE(r.ok());
  CHECK(r.message().rfind("test.vtk: ", 0) == 0);
  return r.message();
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const char* kHeader = "# vtk DataFile Version 3.0\nhand made\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const char* kCubePoints = "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n";

}  // namespace

TEST_CASE("vtk: every format round-trips positions bit for bit, cells, regions and fields") {
  const HexMesh mesh = distorted_mesh();
  const auto fields = some_fields(mesh);
  REQUIRE(validate_vtk_input(mesh, fields).ok());
  for (VtkFormat format : {VtkFormat::kLegacyBinary, VtkFormat::kLegacyAscii,
                           VtkFormat::kXmlAppended, VtkFormat::kXmlBase64}) {
    CAPTURE(static_cast<int>(format));
    auto back = read(write_vtk(mesh, fields, format));
    REQUIRE(back.ok());
    CHECK(same_bits(back->mesh.positions, mesh.positions));
    CHECK(back->mesh.hex_verts == mesh.hex_verts);
    CHECK(back->mesh.hex_region == mesh.hex_region);
    CHECK(back->skipped_cells == 0);
    CHECK(back->notes.empty());
    REQUIRE(back->cell_fields.size() == 2);
    CHECK(back->cell_fields[0].name == "scaled_jacobian");
    CHECK_FALSE(back->cell_fields[0].integer);
    CHECK(same_bits(back->cell_fields[0].values, fields[0].values));
    CHECK(back->cell_fields[1].integer);
    CHECK(back->cell_fields[1].values == fields[1].values);
  }
}

TEST_CASE("vtk: the legacy binary file is big-endian with the 4.2 cell layout") {
  HexMesh mesh = make_grid_mesh(grid_spec(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 1, 1, 1).value());
  mesh.set_node(1, Vec3(1.5, 0, 0));
  const std::string bytes = write_vtk(mesh, {}, VtkFormat::kLegacyBinary);
  CHECK(bytes.rfind("# vtk DataFile Version 4.2\n", 0) == 0);
  const size_t points = bytes.find("POINTS 8 double\n");
  REQUIRE(points != std::string::npos);
  // Node 1's x = 1.5 is 3FF8000000000000 in big-endian order.
  const char* x1 = bytes.data() + points + 16 + 24;
  CHECK(load_bytes(x1, 8, /*big_endian=*/true) == double_bits(1.5));
  const size_t cells = bytes.find("CELLS 1 9\n");
  REQUIRE(cells != std::string::npos);
  CHECK(load_bytes(bytes.data() + cells + 10, 4, true) == 8);
  CHECK(contains(bytes, "CELL_TYPES 1\n"));
  CHECK(contains(bytes, "SCALARS region int 1\nLOOKUP_TABLE default\n"));
}

TEST_CASE("vtk: the .vtu file is little-endian XML with UInt64 headers and Int64 cells") {
  const HexMesh mesh = distorted_mesh();
  const std::string bytes = write_vtk(mesh, {}, VtkFormat::kXmlAppended);
  CHECK(contains(bytes, "byte_order=\"LittleEndian\" header_type=\"UInt64\""));
  CHECK(contains(bytes, "<DataArray type=\"Int64\" Name=\"connectivity\""));
  CHECK(contains(bytes, "<DataArray type=\"Int64\" Name=\"offsets\""));
  CHECK(contains(bytes, "<DataArray type=\"UInt8\" Name=\"types\""));
  CHECK(contains(bytes, "<DataArray type=\"Int32\" Name=\"region\""));
  // The first block is the points: an 8-byte count, then the doubles.
  const size_t data = bytes.find('_', bytes.find("<AppendedData")) + 1;
  CHECK(load_bytes(bytes.data() + data, 8, false) == mesh.positions.size() * 8);
  CHECK(load_bytes(bytes.data() + data + 8, 8, false) == double_bits(mesh.positions[0]));
}

TEST_CASE("vtk: legacy ASCII, old layout, mixed cells, point data and metadata") {
  const std::string text = std::string(kHeader) + "FIELD FieldData 1\nTIME 1 1 double\n0.5\n" +
                           "POINTS 9 double\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 1 1 1 0 1 1\n"
                           "2 2 2\n"
                           "METADATA\nINFORMATION 0\n\n"
                           "CELLS 3 18\n8 0 1 2 3 4 5 6 7\n4 0 1 2 3\n3 0 1 8\n"
                           "CELL_TYPES 3\n12 9 5\n"
                           "POINT_DATA 9\nSCALARS t float\nLOOKUP_TABLE default\n"
                           "0 1 2 3 4 5 6 7 8\nVECTORS v double\n"
                           "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
                           "CELL_DATA 3\nSCALARS quality%20x double 1\nLOOKUP_TABLE default\n"
                           "0.25 0.5 0.75\nFIELD FieldData 2\nregion 1 3 int\n4 5 6\n"
                           "vec 3 3 float\n1 2 3 4 5 6 7 8 9\n";
  auto r = read(text);
  REQUIRE(r.ok());
  CHECK(r->mesh.num_nodes() == 9);
  CHECK(r->mesh.num_hexes() == 1);
  CHECK(r->mesh.hex_region == std::vector<int32_t>{4});
  CHECK(r->skipped_cells == 2);
  REQUIRE(r->notes.size() == 3);
  CHECK(contains(r->notes[0], "1 cells of type triangle (VTK type 5)"));
  CHECK(contains(r->notes[1], "quad (VTK type 9)"));
  CHECK(contains(r->notes[2], "'vec' (3 components)"));
  REQUIRE(r->cell_fields.size() == 1);
  CHECK(r->cell_fields[0].name == "quality x");
  CHECK(r->cell_fields[0].values == std::vector<double>{0.25});
}

TEST_CASE("vtk: VTK 9's own legacy ASCII output (OFFSETS/CONNECTIVITY) is read") {
  // Written by vtkUnstructuredGridWriter of VTK 9.1.
  const std::string text =
      "# vtk DataFile Version 5.1\nvtk output\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 8 double\n0 0 0 1 0 0 0 1 0 \n1 1 0 0 0 1 1 0 1 \n0 1 1 1 1 1 \n"
      "CELLS 2 8\nOFFSETS vtktypeint64\n0 8 \nCONNECTIVITY vtktypeint64\n0 1 3 2 4 5 7 6 \n"
      "CELL_TYPES 1\n12\n\nCELL_DATA 1\nFIELD FieldData 2\nregion 1 1 int\n3 \n"
      "lng 1 1 long\n3 \n";
  auto r = read(text);
  REQUIRE(r.ok());
  CHECK(r->mesh.hex_verts == std::vector<int32_t>{0, 1, 3, 2, 4, 5, 7, 6});
  CHECK(r->mesh.node(3) == Vec3(1, 1, 0));
  CHECK(r->mesh.hex_region == std::vector<int32_t>{3});
  REQUIRE(r->cell_fields.size() == 1);
  CHECK(r->cell_fields[0].integer);
}

TEST_CASE("vtk: VTK 9's own .vtu outputs (ascii, inline base64) are read") {
  const std::string ascii =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
      "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n<PointData>\n</PointData>\n"
      "<CellData>\n<DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">\n 3\n"
      "</DataArray>\n</CellData>\n<Points>\n<DataArray type=\"Float64\" Name=\"Points\" "
      "NumberOfComponents=\"3\" format=\"ascii\" RangeMin=\"0\">\n 0 0 0 1 0 0\n 0 1 0 1 1 0\n"
      " 0 0 1 1 0 1\n 0 1 1 1 1 1\n<InformationKey name=\"L2_NORM_RANGE\" location=\"vtkDataArray\""
      " length=\"2\">\n<Value index=\"0\">\n 0\n</Value>\n</InformationKey>\n</DataArray>\n"
      "</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n"
      " 0 1 3 2 4 5 7 6\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
      "format=\"ascii\">\n 8\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
      "format=\"ascii\">\n 12\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n"
      "</VTKFile>\n";
  auto r = read(ascii);
  REQUIRE(r.ok());
  CHECK(r->mesh.node(7) == Vec3(1, 1, 1));
  CHECK(r->mesh.hex_region == std::vector<int32_t>{3});

  // Binary (base64, UInt64 header and data in one stream), as VTK writes it uncompressed.
  std::string b64 = ascii;
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = b64.find(from);
    REQUIRE(at != std::string::npos);
    b64.replace(at, from.size(), to);
  };
  replace("header_type=\"UInt32\"", "header_type=\"UInt64\"");
  replace("format=\"ascii\">\n 3\n", "format=\"binary\">\nBAAAAAAAAAADAAAA\n");
  replace("format=\"ascii\">\n 0 1 3 2 4 5 7 6\n",
          "format=\"binary\">\nQAAAAAAAAAAAAAAAAAAAAAEAAAAAAAAAAwAAAAAAAAACAAAAAAAAAAQAAAAAAAAABQAA"
          "AAAAAAAHAAAAAAAAAAYAAAAAAAAA\n");
  replace("format=\"ascii\">\n 8\n", "format=\"binary\">\nCAAAAAAAAAAIAAAAAAAAAA==\n");
  replace("format=\"ascii\">\n 12\n", "format=\"binary\">\nAQAAAAAAAAAM\n");
  auto rb = read(b64);
  REQUIRE(rb.ok());
  CHECK(rb->mesh.hex_verts == std::vector<int32_t>{0, 1, 3, 2, 4, 5, 7, 6});
  CHECK(rb->mesh.hex_region == std::vector<int32_t>{3});
}

TEST_CASE("vtk: UInt32 headers, big-endian data and base64 in two streams") {
  // One hex, its arrays appended raw, big-endian, with 4-byte headers.
  std::string data;
  auto block = [&](const std::vector<double>& v, int size, bool real) {
    const size_t offset = data.size();
    append_bytes(&data, v.size() * size, 4, true);
    for (double x : v) {
      append_bytes(&data, real ? double_bits(x) : static_cast<uint64_t>(int64_t(x)), size, true);
    }
    return std::to_string(offset);
  };
  const std::string pts =
      block({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1}, 8, true);
  const std::string conn = block({0, 1, 2, 3, 4, 5, 6, 7}, 4, false);
  const std::string off = block({8}, 4, false);
  const std::string typ = block({12}, 1, false);
  const std::string reg = block({-2}, 2, false);
  auto array = [](const std::string& type, const std::string& name, const std::string& offset,
                  const std::string& extra = "") {
    return "<DataArray type=\"" + type + "\" Name=\"" + name + "\" " + extra +
           "format=\"appended\" offset=\"" + offset + "\"/>\n";
  };
  const std::string vtu =
      "<VTKFile type=\"UnstructuredGrid\" byte_order=\"BigEndian\" header_type=\"UInt32\">\n"
      "<!-- a comment -->\n<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">"
      "<Points>" +
      array("Float64", "Points", pts, "NumberOfComponents=\"3\" ") + "</Points><Cells>" +
      array("Int32", "connectivity", conn) + array("Int32", "offsets", off) +
      array("UInt8", "types", typ) + "</Cells><CellData>" + array("Int16", "region", reg) +
      "</CellData></Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_" + data +
      "\n</AppendedData>\n</VTKFile>\n";
  auto r = read(vtu);
  REQUIRE(r.ok());
  CHECK(r->mesh.node(6) == Vec3(1, 1, 1));
  CHECK(r->mesh.hex_verts == std::vector<int32_t>{0, 1, 2, 3, 4, 5, 6, 7});
  CHECK(r->mesh.hex_region == std::vector<int32_t>{-2});

  // Inline base64 with the header in its own stream (padding in the middle).
  std::string header, payload;
  append_bytes(&header, 4, 8, false);
  append_bytes(&payload, 5, 4, false);
  auto two = base64_decode(base64_encode(header) + base64_encode(payload));
  REQUIRE(two.ok());
  CHECK(two.value() == header + payload);
}

TEST_CASE("vtk: a file with no hexahedra, or a bad hexahedron, is refused") {
  const std::string tets = std::string(kHeader) + kCubePoints +
                           "CELLS 2 10\n4 0 1 2 4\n4 1 2 3 5\nCELL_TYPES 2\n10 10\n";
  CHECK(contains(failure(tets), "no hexahedra (VTK type 12) to mesh; found 2 tetra"));
  const std::string seven =
      std::string(kHeader) + kCubePoints + "CELLS 1 8\n7 0 1 2 3 4 5 6\nCELL_TYPES 1\n12\n";
  CHECK(contains(failure(seven), "cell 0 is a hexahedron with 7 nodes"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + "CELLS 0 0\nCELL_TYPES 0\n"),
                 "no cells"));
}

TEST_CASE("vtk: malformed legacy files give errors that say what is wrong") {
  const std::string cells = "CELLS 1 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
  CHECK(contains(failure(""), "empty"));
  CHECK(contains(failure("hello"), "not a VTK file"));
  CHECK(contains(failure("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"),
                 "POLYDATA is not supported"));
  CHECK(contains(failure(std::string(kHeader) + "POINTS 1000000000000 double\n0 0 0\n"),
                 "truncated"));
  CHECK(contains(failure(std::string(kHeader) + "POINTS 8 double\n0 0 0 1 0 0\n"), "truncated"));
  CHECK(contains(failure(std::string(kHeader) + "POINTS -8 double\n"), "not a valid count"));
  CHECK(contains(failure(std::string(kHeader) + "POINTS 8 quaternion\n" +
                         "0 0 0 1 0 0 1 1 0 0 "
                         "1 0 0 0 1 1 0 1 1 1 1 0 1 1\n"),
                 "unsupported data type 'quaternion'"));
  CHECK(contains(
      failure(std::string(kHeader) +
              "POINTS 8 float\n0 0 0 1 0 0 1 1 0 0 1 0\n0 0 1 1 0 1 nan 1 1 0 1 1\n" + cells),
      "point 6 has the coordinate nan"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints +
                         "CELLS 1 9\n8 0 1 2 3 4 5 6 8\nCELL_TYPES 1\n12\n"),
                 "refers to point 8 but there are 8 points"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints +
                         "CELLS 1 9\n9 0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n"),
                 "does not fit"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints +
                         "CELLS 2 9\n8 0 1 2 3 4 5 6 7\nCELL_TYPES 2\n12 12\n"),
                 "cell 1 does not fit"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + cells + "CELL_DATA 1\n" +
                         "SCALARS region float\nLOOKUP_TABLE default\n1.5\n"),
                 "region id 1.5"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + cells + "CELL_DATA 2\n" +
                         "SCALARS q float\nLOOKUP_TABLE default\n1 2\n"),
                 "cell array 'q' has 2 values for 1 cells"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + cells + "CELL_DATA 1\n" +
                         "SCALARS q float 1\n0.5\n"),
                 "expected LOOKUP_TABLE"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + "CELL_TYPES 1\n12\n"),
                 "no CELLS section"));
  CHECK(contains(failure(std::string(kHeader) + kCubePoints + cells + "BANANAS 3\n"),
                 "unexpected keyword 'bananas'"));
  const std::string conn = "CONNECTIVITY int\n0 1 2 3 4 5 6 7\nCELL_TYPES 1\n12\n";
  CHECK(
      contains(failure(std::string(kHeader) + kCubePoints + "CELLS 2 8\nOFFSETS int\n0 9\n" + conn),
               "cell 0 ends at offset 9, outside the 8 connectivity entries"));
  CHECK(contains(
      failure(std::string(kHeader) + kCubePoints + "CELLS 3 8\nOFFSETS int\n0 8 8\n" + conn),
      "3 cell offsets for 1 cell types"));
}

TEST_CASE("vtk: malformed .vtu files give errors that say what is wrong") {
  const HexMesh mesh = distorted_mesh();
  const std::string good = write_vtk(mesh, {}, VtkFormat::kXmlAppended);
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    REQUIRE(at != std::string::npos);
    return s.replace(at, from.size(), to);
  };
  CHECK(contains(failure(edited("header_type=\"UInt64\"",
                                "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"")),
                 "compressed data (vtkZLibDataCompressor) is not supported"));
  CHECK(contains(failure(edited("type=\"UnstructuredGrid\"", "type=\"PolyData\"")),
                 "PolyData' is not supported"));
  CHECK(contains(failure(edited("offset=\"0\"", "offset=\"99999999\"")), "past the end"));
  CHECK(contains(failure(edited("NumberOfPoints=\"36\"", "NumberOfPoints=\"37\"")),
                 "Points: 108 values, expected 111"));
  CHECK(contains(failure(edited("NumberOfCells=\"12\"", "NumberOfCells=\"99999999999999\"")),
                 "offsets: 12 values"));
  CHECK(contains(failure(edited("encoding=\"raw\"", "encoding=\"base64\"")), "only raw"));
  CHECK(contains(failure(edited("</AppendedData>", "")), "truncated"));
  std::string no_cells = edited("<Cells>", "<Cellz>");
  no_cells.replace(no_cells.find("</Cells>"), 8, "</Cellz>");
  CHECK(contains(failure(no_cells), "no <Cells> element"));
  CHECK(
      contains(failure(edited("type=\"UInt8\"", "type=\"String\"")), "unsupported type 'String'"));
  // A header that claims more bytes than remain.
  std::string big = good;
  const size_t data = big.find('_', big.find("<AppendedData")) + 1;
  big[data + 6] = '\x7f';
  CHECK(contains(failure(big), "bytes but only"));
  CHECK(contains(failure("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>"), "never closed"));
}

TEST_CASE("vtk: every truncation and random byte damage is an error or a faithful mesh") {
  const HexMesh mesh = distorted_mesh();
  const auto fields = some_fields(mesh);
  std::mt19937 rng(11);
  for (VtkFormat format : {VtkFormat::kLegacyBinary, VtkFormat::kLegacyAscii,
                           VtkFormat::kXmlAppended, VtkFormat::kXmlBase64}) {
    const std::string bytes = write_vtk(mesh, fields, format);
    int failures = 0;
    for (size_t n = 0; n < bytes.size(); n += 7) {
      auto r = read(bytes.substr(0, n));
      // A cut inside the cell data can leave a valid file with fewer arrays.
      if (r.ok()) {
        CHECK(same_bits(r->mesh.positions, mesh.positions));
      } else {
        ++failures;
        CHECK_FALSE(r.message().empty());
      }
    }
    CHECK(failures > static_cast<int>(bytes.size() / 7) / 2);
    std::uniform_int_distribution<size_t> where(0, bytes.size() - 1);
    for (int trial = 0; trial < 300; ++trial) {
      std::string damaged = bytes;
      for (int k = 0; k < 3; ++k) damaged[where(rng)] = static_cast<char>(rng());
      auto r = read(damaged);
      CHECK((r.ok() || !r.message().empty()));
    }
  }
}

TEST_CASE("vtk: writing checks its input and names the file it cannot write") {
  const HexMesh mesh = distorted_mesh();
  auto s = write_vtk_file("/nonexistent-dir/out.vtk", mesh, {});
  REQUIRE_FALSE(s.ok());
  CHECK(contains(s.message(), "/nonexistent-dir/out.vtk: cannot open for writing"));
  CHECK(contains(write_vtk_file("out.obj", mesh, {}).message(), "unknown mesh file extension"));
  CellField short_field{"q", {1, 2}, false};
  CHECK(contains(validate_vtk_input(mesh, {short_field}).message(), "2 values for 12 hexes"));
  CellField region{"region", std::vector<double>(12, 0.0), true};
  CHECK_FALSE(validate_vtk_input(mesh, {region}).ok());
  CellField huge{"big", std::vector<double>(12, 3e9), true};
  CHECK(contains(validate_vtk_input(mesh, {huge}).message(), "32-bit"));
  HexMesh broken = mesh;
  broken.hex_verts[5] = 1000;
  CHECK(contains(validate_vtk_input(broken, {}).message(), "hex 0 refers to node 1000"));
}

TEST_CASE("vtk: files on disk round-trip by extension") {
  const HexMesh mesh = distorted_mesh();
  for (const char* path : {"test_vtk_io_roundtrip.vtk", "test_vtk_io_roundtrip.vtu"}) {
    REQUIRE(write_vtk_file(path, mesh, some_fields(mesh)).ok());
    auto r = read_vtk_file(path);
    REQUIRE(r.ok());
    CHECK(same_bits(r->mesh.positions, mesh.positions));
    CHECK(r->mesh.hex_region == mesh.hex_region);
    std::remove(path);
  }
  auto missing = read_vtk_file("no-such-file.vtu");
  REQUIRE_FALSE(missing.ok());
  CHECK(contains(missing.message(), "no-such-file.vtu: cannot open for reading"));
}

TEST_CASE("vtk: a file is streamed with the bytes write_vtk makes in memory") {
  // 8000 hexes: the connectivity's 64000 values span many of the writer's chunks.
  const HexMesh mesh =
      make_grid_mesh(grid_spec(Box{Vec3::Zero(), Vec3(2, 1, 1)}, 40, 20, 10).value());
  REQUIRE(mesh.num_hexes() == 8000);
  const std::vector<CellField> fields{{"index", std::vector<double>(8000, 7.0), true},
                                      {"value", std::vector<double>(8000, 0.1), false}};
  for (auto [path, format] : {std::pair{"test_vtk_io_stream.vtk", VtkFormat::kLegacyBinary},
                              std::pair{"test_vtk_io_stream.vtu", VtkFormat::kXmlAppended}}) {
    REQUIRE(write_vtk_file(path, mesh, fields).ok());
    auto bytes = read_file_bytes(path);
    REQUIRE(bytes.ok());
    CHECK(bytes.value() == write_vtk(mesh, fields, format));
    std::remove(path);
  }
}

TEST_CASE("vtk: the binary files fit the size write_vtk reserves for them") {
  const HexMesh mesh =
      make_grid_mesh(grid_spec(Box{Vec3::Zero(), Vec3(2, 1, 1)}, 40, 20, 10).value());
  const std::string quoted(40, '"');  // each character escaped to 6 in the XML
  const std::vector<std::vector<CellField>> field_sets{
      {},
      {{"shape", std::vector<double>(8000, 0.5), false},
       {"scaled_jacobian", std::vector<double>(8000, 0.5), false}},
      {{"invalid", std::vector<double>(8000, 1.0), true},
       {quoted, std::vector<double>(8000, 2.0), false}}};
  for (const auto& fields : field_sets)
    for (VtkFormat format : {VtkFormat::kLegacyBinary, VtkFormat::kXmlAppended}) {
      const std::string bytes = write_vtk(mesh, fields, format);
      CHECK(bytes.size() <= binary_vtk_size_bound(mesh, fields, format));
      CHECK(bytes.size() > binary_vtk_size_bound(mesh, fields, format) * 9 / 10);
    }
}

TEST_CASE("vtk: a write that fails part way is reported with its reason") {
  // /dev/full takes the open and refuses the bytes (ENOSPC); it must stay where it is.
  if (!std::ifstream("/dev/full")) {
    WARN("no /dev/full on this machine: the failing write is not tested");
    return;
  }
  FileSink file;
  REQUIRE(file.open("/dev/full").ok());
  file.write(std::string(1 << 20, 'x'));
  const Status s = file.close();
  REQUIRE_FALSE(s.ok());
  CHECK(contains(s.message(), "/dev/full: write failed (No space left on device)"));
  CHECK(std::ifstream("/dev/full").good());
}
