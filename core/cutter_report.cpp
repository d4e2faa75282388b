// The inspect report of a loaded cutter set, as JSON and as text (declared in cutter_io.h).
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/cutter_io.h"

namespace hexcut {
namespace {

using nlohmann::json;

json point(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", v);
  return text;
}

std::string vector_text(const Vec3& p) {
  return "[" + number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) + "]";
}

struct Totals {
  int64_t triangles = 0, vertices = 0, closed = 0;
  double closed_volume = 0, area = 0;
};

Totals totals(const CutterSet& set) {
  Totals t;
  for (const SurfaceReport& r : set.reports) {
    t.triangles += r.triangles;
    t.vertices += r.vertices;
    t.area += r.area;
    if (r.closed) {
      ++t.closed;
      t.closed_volume += r.signed_volume;
    }
  }
  return t;
}

}  // namespace

json to_json(const CutterSet& set) {
  json parts = json::array();
  for (const SurfaceReport& r : set.reports) {
    parts.push_back({
        {"name", r.name},
        {"triangles", r.triangles},
        {"vertices", r.vertices},
        {"input_triangles", r.input_triangles},
        {"degenerate_dropped", r.degenerate_dropped},
        {"internal_dropped", r.internal_dropped},
        {"duplicate_dropped", r.duplicate_dropped},
        {"open_edges", r.open_edges},
        {"nonmanifold_edges", r.nonmanifold_edges},
        {"rewound_triangles", r.rewound},
        {"inconsistent_edges", r.inconsistent_edges},
        {"self_intersecting_pairs", r.self_intersecting_pairs},
        {"closed", r.closed},
        {"orientation", surface_orientation(r)},
        // A tet sum encloses a volume only when the surface is closed.
        {"volume", r.closed ? json(r.signed_volume) : json()},
        {"signed_volume", r.signed_volume},
        {"area", r.area},
        {"bbox", json::array({point(r.bbox.lo), point(r.bbox.hi)})},
        {"problems", surface_problems(r)},
    });
  }
  const Totals t = totals(set);
  return {
      {"file", set.source},
      {"parts", parts},
      {"totals",
       {{"parts", set.reports.size()},
        {"triangles", t.triangles},
        {"vertices", t.vertices},
        {"closed_parts", t.closed},
        {"closed_volume", t.closed_volume},
        {"area", t.area}}},
      {"warnings", set.warnings},
  };
}

std::string format_inspect_report(const CutterSet& set) {
  const Totals t = totals(set);
  std::string out = set.source + ": " + std::to_string(set.reports.size()) + " part" +
                    (set.reports.size() == 1 ? "" : "s") + ", " + std::to_string(t.triangles) +
                    " triangles, " + std::to_string(t.vertices) + " vertices\n";
  for (const SurfaceReport& r : set.reports) {
    out += "  " + r.name + ": " + std::to_string(r.triangles) + " triangles, " +
           std::to_string(r.vertices) + " vertices, " + (r.closed ? "closed" : "not closed") +
           ", " + surface_orientation(r);
    if (r.closed) out += ", volume " + number(r.signed_volume);
    out += ", area " + number(r.area) + "\n";
    out += "    bbox " + vector_text(r.bbox.lo) + " .. " + vector_text(r.bbox.hi) + "\n";
    const std::vector<std::string> problems = surface_problems(r);
    if (!problems.empty()) {
      out += "    problems:";
      for (size_t i = 0; i < problems.size(); ++i) out += (i ? "; " : " ") + problems[i];
      out += "\n";
    }
  }
  for (const std::string& w : set.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace hexcut
