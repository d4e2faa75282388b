// The embind layer over hexcut_core: nothing algorithmic. Meshes cross as typed arrays copied
// into JS-owned memory (no handles, no .delete()); every failure, a core Status or any C++
// exception, comes back as {error: message}, which hexcut.js throws as a HexcutError.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/byte_sink.h"
#include "core/cut.h"
#include "core/cut_report.h"
#include "core/cutter_io.h"
#include "core/grid.h"
#include "core/hex_mesh.h"
#include "core/mesh_check.h"
#include "core/mesh_topology.h"
#include "core/quality.h"
#include "core/quality_fields.h"
#include "core/status.h"
#include "core/vtk_io.h"

namespace hexcut {
namespace {

using emscripten::val;

val error_value(const std::string& message) {
  val result = val::object();
  result.set("error", message);
  return result;
}

// Runs `body`, turning every exception into an error value: an exception crossing into JS
// would arrive as a bare pointer without its message.
template <class Body>
val guarded(Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    // length_error: a vector longer than 32-bit sizes allow, which is the same limit.
    if (dynamic_cast<const std::bad_alloc*>(&e) || dynamic_cast<const std::length_error*>(&e)) {
      return error_value(
          "out of memory: the request needs more than the 4 GB a WebAssembly module can "
          "address (use fewer cells, or the native hexcut CLI)");
    }
    return error_value(std::string("internal error: ") + e.what());
  } catch (...) {
    return error_value("internal error: unknown C++ exception");
  }
}

// A copy in a JS-owned typed array: a view into wasm memory dies when the memory grows.
template <class T>
val to_js_array(const T* data, size_t size) {
  return val(emscripten::typed_memory_view(size, data)).call<val>("slice");
}
template <class T>
val to_js_array(const std::vector<T>& values) {
  return to_js_array(values.data(), values.size());
}

val mesh_to_js(const HexMesh& mesh) {
  val result = val::object();
  result.set("positions", to_js_array(mesh.positions));
  result.set("hexVerts", to_js_array(mesh.hex_verts));
  result.set("hexRegion", to_js_array(mesh.hex_region));
  return result;
}

// {positions, hexVerts, hexRegion}: any array-likes of numbers (the wrapper fills in hexRegion).
HexMesh mesh_from_js(const val& mesh) {
  HexMesh m;
  m.positions = emscripten::convertJSArrayToNumberVector<double>(mesh["positions"]);
  m.hex_verts = emscripten::convertJSArrayToNumberVector<int32_t>(mesh["hexVerts"]);
  m.hex_region = emscripten::convertJSArrayToNumberVector<int32_t>(mesh["hexRegion"]);
  return m;
}

// JSON crosses as text (JSON.parse in the wrapper): exact for doubles, one call for a tree.
val json_to_js(const nlohmann::json& json) { return val(json.dump()); }

// {metric key: Float64Array per hex} for every metric of the table, from the fields of that
// name among `fields` (others, such as the cut's 'invalid', are left out).
val per_hex_quality(const std::vector<CellField>& fields) {
  val per_hex = val::object();
  for (const MetricInfo& info : metric_table()) {
    for (const CellField& field : fields)
      if (field.name == info.key) per_hex.set(field.name, to_js_array(field.values));
  }
  return per_hex;
}

// The bytes of a JS Uint8Array (or any array-like of bytes).
std::vector<uint8_t> bytes_from_js(const val& bytes) {
  return emscripten::convertJSArrayToNumberVector<uint8_t>(bytes);
}

Result<CutterSet> load_cutters_js(const val& bytes, const std::string& name) {
  const std::vector<uint8_t> data = bytes_from_js(bytes);
  return load_cutters_from_memory(data.data(), data.size(), name);
}

Box box_from_js(const val& box6) {
  const std::vector<double> b = emscripten::convertJSArrayToNumberVector<double>(box6);
  Box box;
  if (b.size() == 6) {
    box.lo = Vec3(b[0], b[1], b[2]);
    box.hi = Vec3(b[3], b[4], b[5]);
  }
  return box;
}

// grid(box [x0,y0,z0,x1,y1,z1], cells [n] along the longest side or [nx,ny,nz]).
val grid(val box6, val cells) {
  return guarded([&] {
    const Box box = box_from_js(box6);
    const std::vector<double> n = emscripten::convertJSArrayToNumberVector<double>(cells);
    Result<GridSpec> spec = n.size() == 3 ? grid_spec(box, n[0], n[1], n[2])
                                          : grid_spec_from_cells(box, n.empty() ? 0 : n[0]);
    if (!spec) return error_value(spec.message());
    return mesh_to_js(make_grid_mesh(spec.value()));
  });
}

// The `hexcut inspect --json` report of a cutter file.
val inspect_cutter(val bytes, std::string name) {
  return guarded([&] {
    Result<CutterSet> set = load_cutters_js(bytes, name);
    if (!set) return error_value(set.message());
    val result = val::object();
    result.set("report", json_to_js(to_json(set.value())));
    return result;
  });
}

// [{name, positions (xyz per vertex), indices (3 per triangle)}]: the welded surfaces.
val cutter_triangles(val bytes, std::string name) {
  return guarded([&] {
    Result<CutterSet> set = load_cutters_js(bytes, name);
    if (!set) return error_value(set.message());
    val parts = val::array();
    for (const TriSurface& surface : set->surfaces) {
      std::vector<double> positions;
      positions.reserve(3 * surface.vertices.size());
      for (const Vec3& v : surface.vertices)
        positions.insert(positions.end(), {v.x(), v.y(), v.z()});
      std::vector<int32_t> indices;
      indices.reserve(3 * surface.triangles.size());
      for (const auto& t : surface.triangles) indices.insert(indices.end(), t.begin(), t.end());
      val part = val::object();
      part.set("name", surface.name);
      part.set("positions", to_js_array(positions));
      part.set("indices", to_js_array(indices));
      parts.call<void>("push", part);
    }
    val result = val::object();
    result.set("parts", parts);
    return result;
  });
}

// What the module can address (-sMAXIMUM_MEMORY=4GB): larger cuts are refused up front.
constexpr double kWasmMemoryBytes = 4294967296.0;

// The wrapper passes only the options the caller gave, so the defaults are the core's.
Result<CutOptions> cut_options_from_js(const val& js) {
  CutOptions options;
  auto given = [&](const char* key) { return !js[key].isUndefined() && !js[key].isNull(); };
  if (given("box")) options.box = box_from_js(js["box"]);
  if (given("margin")) options.margin_cells = js["margin"].as<double>();
  if (given("cells")) options.cells = static_cast<int64_t>(js["cells"].as<double>());
  if (given("keep")) {
    Result<Keep> keep = parse_keep(js["keep"].as<std::string>());
    if (!keep) return keep.status();
    options.keep = keep.value();
  }
  if (given("buffer")) options.buffer = js["buffer"].as<bool>();
  if (given("smooth")) options.smooth_iterations = js["smooth"].as<int>();
  options.memory_limit_bytes = kWasmMemoryBytes;
  return options;
}

val string_array(const std::vector<std::string>& strings) {
  val array = val::array();
  for (const std::string& s : strings) array.call<void>("push", s);
  return array;
}

// cutters: [{name, bytes}]; progress(stage, fraction) -> bool (false cancels) or undefined.
val cut_js(val cutters_js, val options_js, val progress_js) {
  return guarded([&] {
    Result<CutOptions> options = cut_options_from_js(options_js);
    if (!options) return error_value(options.message());
    std::vector<TriSurface> cutters;
    std::vector<std::string> load_warnings;
    const auto n = cutters_js["length"].as<size_t>();
    for (size_t i = 0; i < n; ++i) {
      Result<CutterSet> set =
          load_cutters_js(cutters_js[i]["bytes"], cutters_js[i]["name"].as<std::string>());
      if (!set) return error_value(set.message());
      for (TriSurface& s : set->surfaces) cutters.push_back(std::move(s));
      load_warnings.insert(load_warnings.end(), set->warnings.begin(), set->warnings.end());
    }
    ProgressFn progress;
    if (!progress_js.isUndefined()) {
      progress = [&](const std::string& stage, double fraction) {
        return progress_js(stage, fraction).as<bool>();
      };
    }
    Result<CutResult> cut_result = cut(cutters, options.value(), progress);
    if (!cut_result) return error_value(cut_result.message());
    const CutResult& r = cut_result.value();
    val result = mesh_to_js(r.mesh);
    result.set("quality", per_hex_quality(r.cell_fields));
    result.set("report", json_to_js(to_json(r, options.value())));
    result.set("loadWarnings", string_array(load_warnings));
    return result;
  });
}

val quality(val mesh_js) {
  return guarded([&] {
    const HexMesh mesh = mesh_from_js(mesh_js);
    val result = val::object();
    MeshQuality q = mesh_quality(mesh);
    result.set("perHex", per_hex_quality(q.fields));
    result.set("stats", json_to_js(to_json(q.report)));
    return result;
  });
}

val check(val mesh_js) {
  return guarded([&] {
    val result = val::object();
    result.set("report", json_to_js(to_json(check_mesh(mesh_from_js(mesh_js)))));
    return result;
  });
}

val boundary_quads_js(val mesh_js, bool per_region) {
  return guarded([&] {
    const BoundaryQuads quads = boundary_quads(
        mesh_from_js(mesh_js), per_region ? FaceScope::kPerRegion : FaceScope::kWhole);
    val result = val::object();
    result.set("quads", to_js_array(quads.nodes));
    result.set("hexOfQuad", to_js_array(quads.hexes));
    return result;
  });
}

// Hands the bytes written to it on to a JS function in chunks of kChunkBytes (the last one
// shorter), so that the file is never whole in the wasm heap, which never shrinks. The
// function gets a view into the heap, copies it and returns true, or false to stop the
// writing (a JS exception must not unwind through C++, which would leak the heap's copies).
class JsChunkSink : public ByteSink {
 public:
  struct Stopped {};
  explicit JsChunkSink(val& receive) : receive_(receive) { buffer_.reserve(kChunkBytes); }
  void write(const char* data, size_t size) override {
    while (size > 0) {
      const size_t n = std::min(size, kChunkBytes - buffer_.size());
      buffer_.append(data, n);
      data += n;
      size -= n;
      if (buffer_.size() == kChunkBytes) flush();
    }
  }
  using ByteSink::write;
  void flush() {
    if (buffer_.empty()) return;
    const val view(emscripten::typed_memory_view(buffer_.size(),
                                                 reinterpret_cast<const uint8_t*>(buffer_.data())));
    if (!receive_(view).as<bool>()) throw Stopped();
    buffer_.clear();
  }

 private:
  static constexpr size_t kChunkBytes = size_t{4} << 20;
  val& receive_;
  std::string buffer_;
};

// format "vtk" (legacy binary) or "vtu" (XML, raw appended data); fields: [{name, values,
// integer}], one value per hex each. The file's bytes go to receive(view) in order (see
// JsChunkSink).
val to_vtk(val mesh_js, std::string format, val fields_js, val receive) {
  return guarded([&] {
    if (format != "vtk" && format != "vtu") {
      return error_value("format '" + format + "': expected \"vtk\" or \"vtu\"");
    }
    const HexMesh mesh = mesh_from_js(mesh_js);
    std::vector<CellField> fields;
    const auto n = fields_js["length"].as<size_t>();
    for (size_t i = 0; i < n; ++i) {
      const val f = fields_js[i];
      fields.push_back({f["name"].as<std::string>(),
                        emscripten::convertJSArrayToNumberVector<double>(f["values"]),
                        f["integer"].as<bool>()});
    }
    if (Status s = validate_vtk_input(mesh, fields); !s) return error_value(s.message());
    JsChunkSink sink(receive);
    try {
      write_vtk(sink, mesh, fields,
                format == "vtk" ? VtkFormat::kLegacyBinary : VtkFormat::kXmlAppended);
      sink.flush();
    } catch (const JsChunkSink::Stopped&) {
      return error_value("export: stopped by the receiver of its chunks");
    }
    return val::object();
  });
}

val range_js(double lo, double hi) {
  val range = val::array();
  range.set(0, lo);
  range.set(1, hi);
  return range;
}

// [{key, label, acceptable: [min, max], full: [min, max], higherIsBetter}] in report order.
val metric_table_js() {
  val table = val::array();
  for (const MetricInfo& info : metric_table()) {
    val entry = val::object();
    entry.set("key", info.key);
    entry.set("label", info.label);
    entry.set("acceptable", range_js(info.acceptable_min, info.acceptable_max));
    entry.set("full", range_js(info.full_min, info.full_max));
    entry.set("higherIsBetter", info.higher_is_better);
    table.call<void>("push", entry);
  }
  return table;
}

}  // namespace
}  // namespace hexcut

EMSCRIPTEN_BINDINGS(hexcut) {
  emscripten::function("inspectCutter", &hexcut::inspect_cutter);
  emscripten::function("cutterTriangles", &hexcut::cutter_triangles);
  emscripten::function("cut", &hexcut::cut_js);
  emscripten::function("grid", &hexcut::grid);
  emscripten::function("quality", &hexcut::quality);
  emscripten::function("check", &hexcut::check);
  emscripten::function("boundaryQuads", &hexcut::boundary_quads_js);
  emscripten::function("toVTK", &hexcut::to_vtk);
  emscripten::function("metricTable", &hexcut::metric_table_js);
  emscripten::constant("version", std::string(HEXCUT_VERSION));
}
