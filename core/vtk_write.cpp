// Writers of legacy .vtk and XML .vtu unstructured grids of hexahedra.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>

#include "core/base64.h"
#include "core/byte_order.h"
#include "core/file_bytes.h"
#include "core/vtk_internal.h"
#include "core/vtk_io.h"

namespace hexcut {
namespace {

enum class ValueType { kFloat64, kInt32, kInt64, kUInt8 };

// The bits of values [first, first + count) of an array: a double's for kFloat64, the
// two's-complement integer for the other types.
using FillBits = std::function<void(size_t first, size_t count, uint64_t* bits)>;

// FillBits from value(i), the bits of value i: one indirect call per chunk, not per value.
template <class Value>
FillBits bits_of(Value value) {
  return [value](size_t first, size_t count, uint64_t* bits) {
    for (size_t i = 0; i < count; ++i) bits[i] = value(first + i);
  };
}

uint64_t real_bits(double v) { return double_bits(v); }
uint64_t integer_bits(int64_t v) { return static_cast<uint64_t>(v); }

// An array to write, read on the fly from the mesh or a field rather than copied (a mesh of
// millions of hexes would otherwise be held twice more while its file is written).
struct OutArray {
  std::string name;
  ValueType type = ValueType::kFloat64;
  int components = 1;
  size_t size = 0;  // values, not tuples
  FillBits fill;
};

// Values are converted a chunk at a time.
constexpr size_t kChunk = 4096;

// Byte size and type names per ValueType, in enum order.
struct TypeInfo {
  int size;
  const char* xml;
  const char* legacy;
};

const TypeInfo& type_info(ValueType t) {
  static const TypeInfo kInfo[] = {{8, "Float64", "double"},
                                   {4, "Int32", "int"},
                                   {8, "Int64", "vtktypeint64"},
                                   {1, "UInt8", "unsigned_char"}};
  return kInfo[static_cast<int>(t)];
}

size_t byte_size(const OutArray& a) { return a.size * type_info(a.type).size; }

// The low kSize bytes of each value in the given byte order (a constant size and order, so
// the compiler turns the byte loop into one store).
template <int kSize, bool kBigEndian>
void store_bytes(const uint64_t* bits, size_t count, char* p) {
  for (size_t i = 0; i < count; ++i, p += kSize)
    for (int b = 0; b < kSize; ++b)
      p[b] = static_cast<char>((bits[i] >> (8 * (kBigEndian ? kSize - 1 - b : b))) & 0xFF);
}

template <bool kBigEndian>
void store_bytes(int size, const uint64_t* bits, size_t count, char* p) {
  switch (size) {
    case 1:
      return store_bytes<1, kBigEndian>(bits, count, p);
    case 4:
      return store_bytes<4, kBigEndian>(bits, count, p);
    default:
      return store_bytes<8, kBigEndian>(bits, count, p);
  }
}

// Writes the array's values, each in type_info(a.type).size bytes.
void write_binary(ByteSink& out, const OutArray& a, bool big_endian) {
  const int size = type_info(a.type).size;
  uint64_t bits[kChunk];
  char bytes[kChunk * 8];
  for (size_t first = 0; first < a.size; first += kChunk) {
    const size_t count = std::min(kChunk, a.size - first);
    a.fill(first, count, bits);
    if (big_endian) {
      store_bytes<true>(size, bits, count, bytes);
    } else {
      store_bytes<false>(size, bits, count, bytes);
    }
    out.write(bytes, count * size);
  }
}

// One tuple per line; doubles with 17 significant digits, which read back bit for bit.
void write_ascii(ByteSink& out, const OutArray& a) {
  char buf[32];
  uint64_t bits[kChunk];
  std::string text;
  for (size_t first = 0; first < a.size; first += kChunk) {
    const size_t count = std::min(kChunk, a.size - first);
    a.fill(first, count, bits);
    text.clear();
    for (size_t k = 0; k < count; ++k) {
      if (a.type == ValueType::kFloat64) {
        std::snprintf(buf, sizeof buf, "%.17g", bits_double(bits[k]));
      } else {
        std::snprintf(buf, sizeof buf, "%lld",
                      static_cast<long long>(static_cast<int64_t>(bits[k])));
      }
      text += buf;
      text += (first + k + 1) % a.components == 0 ? '\n' : ' ';
    }
    out.write(text);
  }
}

OutArray points_array(const HexMesh& mesh) {
  return {"Points", ValueType::kFloat64, 3, mesh.positions.size(),
          bits_of([&mesh](size_t i) { return real_bits(mesh.positions[i]); })};
}

OutArray cell_types_array(const HexMesh& mesh, ValueType type) {
  return {"types", type, 1, static_cast<size_t>(mesh.num_hexes()),
          bits_of([](size_t) { return integer_bits(vtk::kHexahedron); })};
}

// "region" first, then the fields.
std::vector<OutArray> cell_arrays(const HexMesh& mesh, const std::vector<CellField>& fields) {
  const auto n_hex = static_cast<size_t>(mesh.num_hexes());
  std::vector<OutArray> arrays;
  arrays.push_back({"region", ValueType::kInt32, 1, n_hex, bits_of([&mesh](size_t h) {
                      return integer_bits(h < mesh.hex_region.size() ? mesh.hex_region[h] : 0);
                    })});
  for (const CellField& f : fields) {
    const std::vector<double>& v = f.values;
    if (f.integer) {
      arrays.push_back({f.name, ValueType::kInt32, 1, v.size(),
                        bits_of([&v](size_t i) { return integer_bits(std::llround(v[i])); })});
    } else {
      arrays.push_back({f.name, ValueType::kFloat64, 1, v.size(),
                        bits_of([&v](size_t i) { return real_bits(v[i]); })});
    }
  }
  return arrays;
}

// Legacy names are single tokens: anything but [A-Za-z0-9_.+-] goes out as %XX.
std::string legacy_name(const std::string& name) {
  std::string out;
  char buf[4];
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '_' || c == '.' || c == '+' || c == '-') {
      out.push_back(static_cast<char>(c));
    } else {
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      out += buf;
    }
  }
  return out;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

void write_legacy(ByteSink& out, const HexMesh& mesh, const std::vector<CellField>& fields,
                  bool binary) {
  const std::string n_hex = std::to_string(mesh.num_hexes());
  // Each cell: its node count, then its nodes.
  const OutArray cells{
      "", ValueType::kInt32, 9, 9 * static_cast<size_t>(mesh.num_hexes()),
      bits_of([&mesh](size_t i) {
        return integer_bits(i % 9 == 0 ? 8 : mesh.hex_verts[i / 9 * 8 + i % 9 - 1]);
      })};
  // Version 4.2 announces the CELLS n size layout, which VTK 9 and ParaView still read.
  out.write("# vtk DataFile Version 4.2\nhexcut mesh\n");
  out.write(binary ? "BINARY\n" : "ASCII\n");
  out.write("DATASET UNSTRUCTURED_GRID\n");
  auto put = [&](const std::string& header, const OutArray& a) {
    out.write(header + "\n");
    if (binary) {
      write_binary(out, a, /*big_endian=*/true);
      out.write("\n");
    } else {
      write_ascii(out, a);
    }
  };
  put("POINTS " + std::to_string(mesh.num_nodes()) + " double", points_array(mesh));
  put("CELLS " + n_hex + " " + std::to_string(cells.size), cells);
  put("CELL_TYPES " + n_hex, cell_types_array(mesh, ValueType::kInt32));
  out.write("CELL_DATA " + n_hex + "\n");
  for (const OutArray& a : cell_arrays(mesh, fields)) {
    put("SCALARS " + legacy_name(a.name) + " " + type_info(a.type).legacy +
            " 1\nLOOKUP_TABLE default",
        a);
  }
}

void write_xml(ByteSink& out, const HexMesh& mesh, const std::vector<CellField>& fields,
               bool appended) {
  // Appended arrays are only described in the body; their bytes follow it, in this order.
  std::vector<OutArray> data;
  size_t data_size = 0;
  std::string body;
  auto put = [&](OutArray a, const std::string& indent) {
    body += indent + "<DataArray type=\"" + type_info(a.type).xml + "\" Name=\"" +
            xml_escape(a.name) + "\"";
    if (a.components != 1) body += " NumberOfComponents=\"" + std::to_string(a.components) + "\"";
    if (appended) {
      body += " format=\"appended\" offset=\"" + std::to_string(data_size) + "\"/>\n";
      data_size += 8 + byte_size(a);
      data.push_back(std::move(a));
    } else {
      std::string block;
      append_bytes(&block, byte_size(a), 8, /*big_endian=*/false);
      StringSink block_sink(block);
      write_binary(block_sink, a, /*big_endian=*/false);
      body += " format=\"binary\">\n" + indent + "  " + base64_encode(block) + "\n" + indent +
              "</DataArray>\n";
    }
  };
  const std::string in4 = "        ";
  const auto n_hex = static_cast<size_t>(mesh.num_hexes());
  body += "    <Piece NumberOfPoints=\"" + std::to_string(mesh.num_nodes()) +
          "\" NumberOfCells=\"" + std::to_string(mesh.num_hexes()) + "\">\n";
  body += "      <Points>\n";
  put(points_array(mesh), in4);
  body += "      </Points>\n      <Cells>\n";
  put({"connectivity", ValueType::kInt64, 1, mesh.hex_verts.size(),
       bits_of([&mesh](size_t i) { return integer_bits(mesh.hex_verts[i]); })},
      in4);
  put({"offsets", ValueType::kInt64, 1, n_hex,
       bits_of([](size_t h) { return integer_bits(static_cast<int64_t>(8 * (h + 1))); })},
      in4);
  put(cell_types_array(mesh, ValueType::kUInt8), in4);
  body += "      </Cells>\n      <CellData Scalars=\"region\">\n";
  for (OutArray& a : cell_arrays(mesh, fields)) put(std::move(a), in4);
  body += "      </CellData>\n    </Piece>\n";

  out.write(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <UnstructuredGrid>\n");
  out.write(body + "  </UnstructuredGrid>\n");
  if (appended) {
    out.write("  <AppendedData encoding=\"raw\">\n   _");
    for (const OutArray& a : data) {
      std::string size;
      append_bytes(&size, byte_size(a), 8, /*big_endian=*/false);
      out.write(size);
      write_binary(out, a, /*big_endian=*/false);
    }
    out.write("\n  </AppendedData>\n");
  }
  out.write("</VTKFile>\n");
}

}  // namespace

Status validate_vtk_input(const HexMesh& mesh, const std::vector<CellField>& fields) {
  const size_t n_hex = static_cast<size_t>(mesh.num_hexes());
  if (mesh.positions.size() % 3 != 0 || mesh.hex_verts.size() % 8 != 0) {
    return Status::error("mesh: positions or hex_verts have a partial tuple");
  }
  for (size_t i = 0; i < mesh.hex_verts.size(); ++i) {
    if (mesh.hex_verts[i] < 0 || mesh.hex_verts[i] >= mesh.num_nodes()) {
      return Status::error("mesh: hex " + std::to_string(i / 8) + " refers to node " +
                           std::to_string(mesh.hex_verts[i]) + " of " +
                           std::to_string(mesh.num_nodes()));
    }
  }
  if (!mesh.hex_region.empty() && mesh.hex_region.size() != n_hex) {
    return Status::error("mesh: " + std::to_string(mesh.hex_region.size()) + " region ids for " +
                         std::to_string(n_hex) + " hexes");
  }
  std::set<std::string> names = {"region"};
  for (const CellField& f : fields) {
    if (f.name.empty() || !names.insert(f.name).second) {
      return Status::error("cell field '" + f.name +
                           "': names must be non-empty and unique "
                           "(\"region\" is taken by the region ids)");
    }
    if (f.values.size() != n_hex) {
      return Status::error("cell field '" + f.name + "': " + std::to_string(f.values.size()) +
                           " values for " + std::to_string(n_hex) + " hexes");
    }
    constexpr double kIntMax = std::numeric_limits<int32_t>::max();
    for (double v : f.values) {
      if (f.integer && !(std::abs(v) <= kIntMax)) {
        return Status::error("cell field '" + f.name + "': value " + std::to_string(v) +
                             " does not fit a 32-bit integer");
      }
    }
  }
  return Status();
}

void write_vtk(ByteSink& out, const HexMesh& mesh, const std::vector<CellField>& fields,
               VtkFormat format) {
  switch (format) {
    case VtkFormat::kLegacyBinary:
      return write_legacy(out, mesh, fields, /*binary=*/true);
    case VtkFormat::kLegacyAscii:
      return write_legacy(out, mesh, fields, /*binary=*/false);
    case VtkFormat::kXmlAppended:
      return write_xml(out, mesh, fields, /*appended=*/true);
    case VtkFormat::kXmlBase64:
      return write_xml(out, mesh, fields, /*appended=*/false);
  }
}

size_t binary_vtk_size_bound(const HexMesh& mesh, const std::vector<CellField>& fields,
                             VtkFormat format) {
  // Per hex, the legacy file's 9 Int32 and type or the XML's 8 Int64, offset and UInt8 type,
  // then the region; per array, its header or description, names escaped (at most 6 bytes a
  // character).
  const size_t n_hex = static_cast<size_t>(mesh.num_hexes());
  size_t bytes = 24 * static_cast<size_t>(mesh.num_nodes()) +
                 (format == VtkFormat::kLegacyBinary ? 40 : 73) * n_hex + 4 * n_hex + 8 * 512;
  for (const CellField& f : fields) bytes += 8 * f.values.size() + 6 * f.name.size() + 512;
  return bytes;
}

std::string write_vtk(const HexMesh& mesh, const std::vector<CellField>& fields, VtkFormat format) {
  std::string bytes;
  if (format == VtkFormat::kLegacyBinary || format == VtkFormat::kXmlAppended)
    bytes.reserve(binary_vtk_size_bound(mesh, fields, format));
  StringSink out(bytes);
  write_vtk(out, mesh, fields, format);
  return bytes;
}

Status write_vtk_file(const std::string& path, const HexMesh& mesh,
                      const std::vector<CellField>& fields) {
  const std::string ext = file_extension(path);
  if (ext != ".vtk" && ext != ".vtu") {
    return Status::error(path + ": unknown mesh file extension '" + ext + "' (use .vtk or .vtu)");
  }
  if (Status s = validate_vtk_input(mesh, fields); !s)
    return Status::error(path + ": " + s.message());
  FileSink file;
  if (Status s = file.open(path); !s) return s;
  write_vtk(file, mesh, fields, ext == ".vtk" ? VtkFormat::kLegacyBinary : VtkFormat::kXmlAppended);
  return file.close();
}

}  // namespace hexcut
