// VTK unstructured-grid files: legacy .vtk and XML .vtu, written and read.
//
// Written: legacy BINARY (big-endian, version 4.2 CELLS/CELL_TYPES layout) or ASCII, and XML
// (little-endian, UInt64 headers, Int64 connectivity/offsets, UInt8 types) with raw appended or
// base64 inline data. The mesh's hex_region goes out as the Int32 cell array "region"; each
// CellField as one more cell array (Int32 when `integer`, else Float64).
//
// Read: legacy ASCII and BINARY UNSTRUCTURED_GRID in both the old (CELLS n size) and the VTK 5
// (OFFSETS/CONNECTIVITY) layout; .vtu with ascii, base64 binary or raw appended arrays and
// UInt32/UInt64 headers. Compressed .vtu is refused with a message. Only hexahedra (VTK type
// 12) are meshed: other cells are skipped and reported (VtkMesh::notes); a file without any
// hexahedron is an error. Node ids stay those of the file (nodes of skipped cells are kept).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/byte_sink.h"
#include "core/hex_mesh.h"
#include "core/status.h"

namespace hexcut {

// One value per hex.
struct CellField {
  std::string name;
  std::vector<double> values;
  bool integer = false;  // written as Int32 (values are rounded)
};

enum class VtkFormat { kLegacyBinary, kLegacyAscii, kXmlAppended, kXmlBase64 };

struct VtkMesh {
  HexMesh mesh;                        // hex_region from the cell array "region" (else 0)
  std::vector<CellField> cell_fields;  // the other one-component cell arrays, per hex
  int64_t skipped_cells = 0;           // cells that are not hexahedra
  std::vector<std::string> notes;      // what was skipped and why
};

// What write_vtk needs: node ids in range, hex_region empty (all 0) or one per hex, fields
// with one value per hex, non-empty unique names other than "region", integer fields finite
// and within int32.
Status validate_vtk_input(const HexMesh& mesh, const std::vector<CellField>& fields);

// The file's bytes, written to `out` as they are made; requires
// validate_vtk_input(mesh, fields).ok().
void write_vtk(ByteSink& out, const HexMesh& mesh, const std::vector<CellField>& fields,
               VtkFormat format);
std::string write_vtk(const HexMesh& mesh, const std::vector<CellField>& fields, VtkFormat format);
// At least the size of the kLegacyBinary or kXmlAppended file: write_vtk allocates its string
// once (a reallocation would hold the file twice, in the browser's heap too, which never shrinks).
size_t binary_vtk_size_bound(const HexMesh& mesh, const std::vector<CellField>& fields,
                             VtkFormat format);
// ".vtk": legacy binary; ".vtu": XML with raw appended data; written as they are made, the
// file is never held whole in memory.
Status write_vtk_file(const std::string& path, const HexMesh& mesh,
                      const std::vector<CellField>& fields);

// `name` is only used in messages (usually the path). Legacy or XML is told by the content.
Result<VtkMesh> read_vtk(const std::string& bytes, const std::string& name);
Result<VtkMesh> read_vtk_file(const std::string& path);

}  // namespace hexcut
