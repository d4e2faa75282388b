#include "core/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/coincident_nodes.h"
#include "core/mesh_topology.h"
#include "core/parallel.h"
#include "core/quad_surface_check.h"
#include "core/quality_metrics.h"

namespace hexcut {
namespace {

// Counts offenders and keeps the first ids.
struct Offenders {
  int64_t count = 0;
  std::vector<int64_t> ids;
  void add(int64_t id) {
    ++count;
    if (ids.size() < kMaxFindingIds) ids.push_back(id);
  }
  void add_pair(int64_t a, int64_t b) {
    ++count;
    if (ids.size() + 2 <= kMaxFindingIds) ids.insert(ids.end(), {a, b});
  }
};

// `what` completes "<count> ...", e.g. "inverted hexes (...)".
void report(CheckReport& r, const char* kind, Severity severity, const std::string& what,
            Offenders&& o) {
  if (o.count == 0) return;
  std::string message = std::to_string(o.count) + " " + what;
  if (!o.ids.empty()) {
    message += "; first ids:";
    for (int64_t id : o.ids) message += " " + std::to_string(id);
  }
  r.findings.push_back({kind, severity, std::move(message), o.count, std::move(o.ids)});
}

void report_error(CheckReport& r, const char* kind, const std::string& message) {
  r.findings.push_back({kind, Severity::kError, message, 1, {}});
}

// The second hex must run around a shared face opposite to the first.
bool opposed(const HexMesh& mesh, const QuadFace& f) {
  const auto m = hex_face_nodes(mesh, f.hex[1], f.local_face[1]);
  const int j = static_cast<int>(std::find(m.begin(), m.end(), f.nodes[0]) - m.begin());
  return j < 4 && m[(j + 1) % 4] == f.nodes[3];
}

int64_t count_regions(const HexMesh& mesh, bool regions_ok) {
  if (!regions_ok) return 1;
  // Region ids are usually a few small codes: flags over their range, else a sort.
  const auto [lo, hi] = std::minmax_element(mesh.hex_region.begin(), mesh.hex_region.end());
  const int64_t span = int64_t{*hi} - *lo + 1;
  if (span <= 2 * int64_t{mesh.num_hexes()} + 64) {
    std::vector<uint8_t> seen(span, 0);
    for (int32_t id : mesh.hex_region) seen[id - *lo] = 1;
    return std::count(seen.begin(), seen.end(), 1);
  }
  std::vector<int32_t> ids = mesh.hex_region;
  std::sort(ids.begin(), ids.end());
  return std::unique(ids.begin(), ids.end()) - ids.begin();
}

void check_hexes(const HexMesh& mesh, const std::vector<HexValidity>& validity, CheckReport& r) {
  Offenders out_of_range, repeated, degenerate, inverted;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    const int32_t* v = mesh.hex(h);
    if (!hex_nodes_in_range(mesh, h)) {
      out_of_range.add(h);
      continue;
    }
    for (int c = 1; c < 8; ++c) {
      if (std::find(v, v + c, v[c]) != v + c) {
        repeated.add(h);
        break;
      }
    }
    const HexValidity& q = validity[h];
    if (q.degenerate) degenerate.add(h);
    if (q.inverted) inverted.add(h);
  }
  r.degenerate_hexes = degenerate.count;
  r.inverted_hexes = inverted.count;
  report(r, "node_id_out_of_range", Severity::kError,
         "hexes with node ids outside [0, " + std::to_string(mesh.num_nodes()) +
             ") (face and boundary checks skipped)",
         std::move(out_of_range));
  report(r, "repeated_node_in_hex", Severity::kError, "hexes using a node id twice",
         std::move(repeated));
  report(
      r, "degenerate_hex", Severity::kError,
      "degenerate hexes (a zero-length edge, a flat corner (scaled Jacobian within 1e-6 of 0) or a "
      "non-finite corner)",
      std::move(degenerate));
  report(r, "inverted_hex", Severity::kError,
         "inverted hexes (a corner or the centre Jacobian is <= 0)", std::move(inverted));
}

void check_duplicates(const HexMesh& mesh, CheckReport& r) {
  Offenders duplicates;
  for (int32_t h : duplicate_hexes(mesh)) duplicates.add(h);
  report(r, "duplicate_hex", Severity::kError,
         "hexes using the same 8 nodes as a hex of smaller id", std::move(duplicates));
}

void check_faces(const HexMesh& mesh, const CheckOptions& options, CheckReport& r) {
  const bool per_region = options.per_region && r.regions > 1;
  Offenders overused, misoriented;
  BoundaryQuads quads;  // of the whole mesh
  visit_faces(
      mesh, FaceScope::kWhole,
      [&](const QuadFace& f) {
        if (f.boundary()) {
          ++r.boundary_quads;
          quads.add(f);
        } else {
          ++r.interior_faces;
          if (!opposed(mesh, f)) misoriented.add_pair(f.hex[0], f.hex[1]);
        }
      },
      [&](OverusedFace&& f) {
        ++overused.count;
        for (int32_t h : f.hexes) {
          if (overused.ids.size() < kMaxFindingIds) overused.ids.push_back(h);
        }
      });
  report(r, "face_in_more_than_two_hexes", Severity::kError,
         "faces used by more than two hexes (ids: their hexes)", std::move(overused));
  report(r, "misoriented_interior_face", Severity::kError,
         "interior faces used with the same orientation by both hexes (ids: hex pairs)",
         std::move(misoriented));

  if (per_region) {
    // Regions that meet without sharing their faces (each with its own nodes there) can each
    // have a closed boundary; where three or more meet along a line, their unshared faces
    // leave the whole mesh's boundary non-manifold there. (Two regions apart along a whole
    // interface leave two closed surfaces, which only the coincident nodes can tell.)
    const QuadSurfaceDefects whole = quad_surface_defects(quads.nodes, {}, mesh.num_nodes());
    Offenders apart;
    for (const auto* edges : {&whole.open_edges, &whole.nonmanifold_edges})
      for (const auto& e : *edges) apart.add_pair(e[0], e[1]);
    report(r, "regions_not_conformal", Severity::kError,
           "edges where regions meet without sharing their faces (open or in more than two "
           "quads of the boundary of the whole mesh; ids: node pairs)",
           std::move(apart));
    quads = boundary_quads(mesh, FaceScope::kPerRegion);
  }
  std::vector<int32_t> patch;
  if (per_region) {
    for (int32_t h : quads.hexes) patch.push_back(mesh.hex_region[h]);
  }
  QuadSurfaceDefects d = quad_surface_defects(quads.nodes, patch, mesh.num_nodes());
  const std::string where = per_region ? " of a region's boundary" : " of the boundary";
  Offenders open, nonmanifold_edges, nonmanifold_vertices;
  for (const auto& e : d.open_edges) open.add_pair(e[0], e[1]);
  for (const auto& e : d.nonmanifold_edges) nonmanifold_edges.add_pair(e[0], e[1]);
  for (int32_t v : d.nonmanifold_vertices) nonmanifold_vertices.add(v);
  report(r, "open_boundary_edge", Severity::kError,
         "open edges" + where + " (in one boundary quad; ids: node pairs)", std::move(open));
  report(r, "nonmanifold_boundary_edge", Severity::kError,
         "non-manifold edges" + where + " (in more than two boundary quads; ids: node pairs)",
         std::move(nonmanifold_edges));
  report(r, "nonmanifold_boundary_vertex", Severity::kError,
         "non-manifold vertices" + where + " (more than one fan of boundary quads)",
         std::move(nonmanifold_vertices));
}

void check_nodes(const HexMesh& mesh, const CheckOptions& options, CheckReport& r) {
  std::vector<uint8_t> used(mesh.num_nodes(), 0);
  for (int32_t n : mesh.hex_verts) {
    if (n >= 0 && n < mesh.num_nodes()) used[n] = 1;
  }
  Offenders unused, non_finite, coincident;
  Box box = Box::empty();
  for (int32_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 p = mesh.node(i);
    if (!p.allFinite()) {
      non_finite.add(i);
    } else if (used[i]) {
      box.include(p);
    }
    if (!used[i]) unused.add(i);
  }
  const double diagonal = box.lo.x() <= box.hi.x() ? box.size().norm() : 0;
  const double tolerance = options.coincident_tolerance * diagonal;
  for (const CoincidentNode& c : coincident_nodes(mesh.positions, tolerance, used)) {
    coincident.add_pair(c.node, c.earlier);
  }
  char tol[32];
  std::snprintf(tol, sizeof tol, "%g", tolerance);
  report(r, "non_finite_node", Severity::kError, "nodes with a non-finite coordinate",
         std::move(non_finite));
  report(
      r, "coincident_nodes", Severity::kError,
      std::string("used nodes within ") + tol + " of an earlier node (ids: node and earlier node)",
      std::move(coincident));
  report(r, "unused_nodes", Severity::kWarning, "nodes used by no hex", std::move(unused));
}

}  // namespace

bool CheckReport::valid() const {
  return std::none_of(findings.begin(), findings.end(),
                      [](const CheckFinding& f) { return f.severity == Severity::kError; });
}

const CheckFinding* CheckReport::find(const std::string& kind) const {
  for (const CheckFinding& f : findings) {
    if (f.kind == kind) return &f;
  }
  return nullptr;
}

CheckReport check_mesh(const HexMesh& mesh, const CheckOptions& options) {
  std::vector<HexValidity> validity;
  return check_mesh(
      mesh,
      [&]() -> const std::vector<HexValidity>& {
        validity.resize(mesh.num_hexes());
        for (int32_t h = 0; h < mesh.num_hexes(); ++h)
          if (hex_nodes_in_range(mesh, h)) validity[h] = hex_validity(mesh.corners(h));
        return validity;
      },
      options);
}

CheckReport check_mesh(const HexMesh& mesh, const HexValidityFn& validity,
                       const CheckOptions& options) {
  CheckReport r;
  r.hexes = mesh.num_hexes();
  r.nodes = mesh.num_nodes();
  if (mesh.positions.size() % 3 != 0 || mesh.hex_verts.size() % 8 != 0) {
    report_error(r, "malformed_arrays",
                 "positions hold " + std::to_string(mesh.positions.size()) +
                     " values (not 3 per node) or hex_verts " +
                     std::to_string(mesh.hex_verts.size()) + " (not 8 per hex)");
    return r;
  }
  if (mesh.num_hexes() == 0) {
    report_error(r, "no_hexes", "the mesh has no hexes");
    return r;
  }
  const bool regions_ok = mesh.hex_region.size() == size_t(mesh.num_hexes());
  if (!regions_ok) {
    r.findings.push_back({"region_count_mismatch",
                          Severity::kWarning,
                          "hex_region holds " + std::to_string(mesh.hex_region.size()) +
                              " ids for " + std::to_string(mesh.num_hexes()) +
                              " hexes; all hexes are taken as region 0",
                          1,
                          {}});
  }
  r.regions = count_regions(mesh, regions_ok);

  // The topology first, its findings listed after those of the hexes: duplicates, faces,
  // nodes, each task into a report of its own.
  bool ids_in_range = true;
  for (int32_t h = 0; h < mesh.num_hexes() && ids_in_range; ++h)
    ids_in_range = hex_nodes_in_range(mesh, h);
  CheckReport no_findings = r;
  no_findings.findings.clear();
  std::vector<CheckReport> parts(3, no_findings);
  parallel_tasks(options.threads, {[&] { check_duplicates(mesh, parts[0]); },
                                   [&] {
                                     if (ids_in_range) check_faces(mesh, options, parts[1]);
                                   },
                                   [&] { check_nodes(mesh, options, parts[2]); }});

  check_hexes(mesh, validity(), r);
  r.boundary_quads = parts[1].boundary_quads;
  r.interior_faces = parts[1].interior_faces;
  for (CheckReport& part : parts)
    for (CheckFinding& f : part.findings) r.findings.push_back(std::move(f));
  return r;
}

nlohmann::json to_json(const CheckReport& report) {
  nlohmann::json findings = nlohmann::json::array();
  for (const CheckFinding& f : report.findings) {
    findings.push_back({{"kind", f.kind},
                        {"severity", f.severity == Severity::kError ? "error" : "warning"},
                        {"message", f.message},
                        {"count", f.count},
                        {"ids", f.ids}});
  }
  return {{"valid", report.valid()},
          {"hexes", report.hexes},
          {"nodes", report.nodes},
          {"regions", report.regions},
          {"inverted_hexes", report.inverted_hexes},
          {"degenerate_hexes", report.degenerate_hexes},
          {"boundary_quads", report.boundary_quads},
          {"interior_faces", report.interior_faces},
          {"findings", findings}};
}

std::string format_check_report(const CheckReport& report) {
  std::string out = std::string("Mesh check: ") + (report.valid() ? "valid" : "INVALID") + " (" +
                    std::to_string(report.hexes) + " hexes, " + std::to_string(report.nodes) +
                    " nodes, " + std::to_string(report.regions) + " region(s), " +
                    std::to_string(report.boundary_quads) + " boundary quads, " +
                    std::to_string(report.interior_faces) + " interior faces)\n";
  for (const CheckFinding& f : report.findings) {
    out += std::string(f.severity == Severity::kError ? "  error   " : "  warning ") + f.kind +
           ": " + f.message + "\n";
  }
  return out;
}

}  // namespace hexcut
