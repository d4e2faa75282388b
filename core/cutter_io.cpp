#include "core/cutter_io.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "core/file_bytes.h"
#include "core/gltf_reader.h"
#include "core/self_intersection.h"
#include "core/stl_reader.h"
#include "core/utf8.h"

namespace hexcut {
namespace {

std::string base_name(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string stem(const std::string& file_name) {
  const size_t dot = file_name.rfind('.');
  return dot == std::string::npos || dot == 0 ? file_name : file_name.substr(0, dot);
}

// The first bytes, quoted, for "not a glTF or STL file (starts with "hello wo")".
std::string opening(std::string_view bytes) {
  std::string out = "\"";
  for (unsigned char c : bytes.substr(0, 8)) {
    if (std::isprint(c) && c != '"' && c != '\\') {
      out.push_back(static_cast<char>(c));
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out + "\"";
}

// The checked surfaces and the reader's warnings of one file, before they become a set.
struct Loaded {
  std::vector<CheckedSurface> surfaces;
  std::vector<std::string> warnings;
};

Result<Loaded> load_gltf(std::string_view bytes, const ExternalBufferReader& read_external) {
  Result<GltfTriangles> read = read_gltf(bytes, read_external);
  if (!read) return read.status();
  Loaded out{{}, std::move(read->warnings)};
  for (const RawSurface& raw : read->surfaces) out.surfaces.push_back(repair_surface(raw));
  return out;
}

Result<Loaded> load_stl(std::string_view bytes, const std::string& file_name) {
  Result<std::vector<RawSurface>> read = read_stl(bytes, stem(file_name));
  if (!read) return read.status();
  Loaded out;
  for (const RawSurface& soup : read.value()) {
    for (CheckedSurface& s : repair_surface_components(soup)) out.surfaces.push_back(std::move(s));
  }
  return out;
}

// Surfaces with no triangle left are skipped (with a warning); none at all is an error.
Result<Loaded> with_triangles(Result<Loaded> loaded) {
  if (!loaded) return loaded;
  int64_t degenerate = 0;
  for (const CheckedSurface& s : loaded->surfaces) {
    if (s.report.triangles > 0) return loaded;
    degenerate += s.report.degenerate_dropped;
  }
  return Status::error("no triangles" +
                       (degenerate > 0 ? " (all " + std::to_string(degenerate) + " are degenerate)"
                                       : std::string()));
}

// By content; an STL named .glb or .gltf is read as STL, with the name's claim noted.
Result<Loaded> load_by_format(std::string_view bytes, const std::string& file_name,
                              const ExternalBufferReader& read_external) {
  if (bytes.empty()) return Status::error("empty file");
  if (looks_like_gltf(bytes)) return with_triangles(load_gltf(bytes, read_external));
  const std::string ext = file_extension(file_name);
  const bool named_gltf = ext == ".glb" || ext == ".gltf";
  if (!looks_like_stl(bytes) && ext != ".stl") {
    return Status::error("not a glTF or STL file (starts with " + opening(bytes) + ")");
  }
  Result<Loaded> stl = with_triangles(load_stl(bytes, file_name));
  if (!named_gltf) return stl;
  const std::string not_gltf = "not a glTF file (starts with " + opening(bytes) + ")";
  if (!stl) return Status::error(not_gltf + ", and as STL: " + stl.message());
  stl->warnings.push_back(not_gltf + "; read as STL by its content");
  return stl;
}

Result<CutterSet> load(std::string_view bytes, const std::string& source,
                       const ExternalBufferReader& read_external) {
  // Paths and STL solid names are bytes; reports and messages are UTF-8 (JSON needs it).
  const std::string file_name = valid_utf8(base_name(source));
  const std::string prefix = file_name + ": ";
  Result<Loaded> loaded = load_by_format(bytes, file_name, read_external);
  if (!loaded) return Status::error(prefix + loaded.message());

  orient_closed_surfaces(loaded->surfaces);
  CutterSet set;
  set.source = valid_utf8(source);
  for (const std::string& w : loaded->warnings) set.warnings.push_back(prefix + w);
  for (CheckedSurface& s : loaded->surfaces) {
    SurfaceReport& r = s.report;
    r.name = s.surface.name = valid_utf8(r.name);
    r.cavity_of = valid_utf8(r.cavity_of);
    const std::string part = prefix + "part '" + r.name + "': ";
    if (r.degenerate_dropped > 0) {
      set.warnings.push_back(part + std::to_string(r.degenerate_dropped) +
                             " degenerate triangles dropped");
    }
    if (r.internal_dropped > 0) {
      set.warnings.push_back(part + std::to_string(r.internal_dropped) +
                             " triangles of faces shared by touching solids dropped (in pairs "
                             "wound opposite ways: the solids' union is kept)");
    }
    if (r.duplicate_dropped > 0) {
      set.warnings.push_back(part + std::to_string(r.duplicate_dropped) +
                             " duplicate triangles dropped");
    }
    if (r.rewound > 0) {
      set.warnings.push_back(part + std::to_string(r.rewound) +
                             " triangles wound against their neighbours reversed");
    }
    if (r.triangles == 0) {
      set.warnings.push_back(part + "no triangles; skipped");
      continue;
    }
    const SelfIntersections crossing = find_self_intersections(s.surface);
    r.self_intersecting_pairs = crossing.pairs;
    r.self_intersection_complete = crossing.complete;
    if (crossing.pairs > 0) {
      set.warnings.push_back(part + "self-intersecting: " + (crossing.complete ? "" : "at least ") +
                             std::to_string(crossing.pairs) + " triangle pairs cross or touch" +
                             (r.closed ? "; its inside is ambiguous" : ""));
    } else if (!crossing.complete) {
      set.warnings.push_back(part +
                             "too many overlapping triangles to check for self-intersection");
    }
    if (r.flipped) {
      char volume[32];
      std::snprintf(volume, sizeof volume, "%.7g", -r.signed_volume);
      set.warnings.push_back(part + "closed surface wound inward (signed volume " + volume +
                             "); flipped to outward");
    }
    if (!r.cavity_of.empty()) {
      set.warnings.push_back(part + "closed surface wound inward inside part '" + r.cavity_of +
                             "': a cavity of it");
    }
    set.surfaces.push_back(std::move(s.surface));
    set.reports.push_back(r);
  }
  return set;
}

}  // namespace

Result<CutterSet> load_cutters(const std::string& path) {
  Result<std::string> bytes = read_file_bytes(path);
  if (!bytes) return bytes.status();
  const size_t slash = path.find_last_of("/\\");
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  const ExternalBufferReader beside = [&dir](const std::string& uri) -> Result<std::string> {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(dir + uri, ec)) return Status::error("not found");
    return read_file_bytes(dir + uri);
  };
  return load(bytes.value(), path, beside);
}

Result<CutterSet> load_cutters_from_memory(const uint8_t* data, size_t size,
                                           const std::string& name) {
  return load(std::string_view(reinterpret_cast<const char*>(data), size), name, nullptr);
}

}  // namespace hexcut
