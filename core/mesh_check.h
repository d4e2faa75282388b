// Validity check of a hex mesh (DESIGN.md §5): structure, element validity, conformity and
// boundary manifoldness, reported as findings.
//
// Errors (the mesh is invalid): malformed arrays, node ids out of range, non-finite
// coordinates, repeated node ids in a hex, degenerate or inverted hexes, duplicate hexes,
// faces in more than two hexes, interior faces used with the same orientation by both hexes,
// open or non-manifold boundary edges, non-manifold boundary vertices, coincident nodes, no hexes.
// Warnings (reported, the mesh stays valid): unused nodes, a hex_region array of the wrong size
// (then everything counts as region 0).
//
// With per_region, the boundary of each region is checked on its own (a face between two
// regions is boundary of both), so a multi-material mesh is valid when each region is. Face
// conformity and coincident nodes are always checked over the whole mesh: regions must share
// their interface nodes; and the whole mesh's boundary must have no open or non-manifold edge
// (regions_not_conformal: regions meeting along a line without sharing their faces there).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "core/quality_metrics.h"

namespace hexcut {

enum class Severity { kError, kWarning };

struct CheckFinding {
  std::string kind;  // e.g. "inverted_hex"
  Severity severity = Severity::kError;
  std::string message;
  int64_t count = 0;
  // The first offending ids (at most kMaxFindingIds): hex ids for hex and face findings, node
  // ids for node and vertex findings, node id pairs (a, b) for edges and coincident nodes.
  std::vector<int64_t> ids;
};

inline constexpr size_t kMaxFindingIds = 20;

struct CheckReport {
  std::vector<CheckFinding> findings;
  int64_t hexes = 0, nodes = 0, regions = 0;
  int64_t inverted_hexes = 0, degenerate_hexes = 0;
  int64_t boundary_quads = 0;  // of the whole mesh
  int64_t interior_faces = 0;
  bool valid() const;
  // The finding of that kind, or nullptr.
  const CheckFinding* find(const std::string& kind) const;
};

struct CheckOptions {
  bool per_region = true;
  double coincident_tolerance = 1e-9;  // relative to the bounding-box diagonal of the nodes
  int threads = 1;  // the face, duplicate and node checks side by side (parallel.h)
};

CheckReport check_mesh(const HexMesh& mesh, const CheckOptions& options = {});
// The same with each hex's hex_validity given by `validity`, which is called once, after the
// topology checks have freed their scratch memory: a caller that evaluates every hex anyway
// (mesh_quality) does it there, and its arrays reuse that memory instead of adding to it.
using HexValidityFn = std::function<const std::vector<HexValidity>&()>;
CheckReport check_mesh(const HexMesh& mesh, const HexValidityFn& validity,
                       const CheckOptions& options = {});

nlohmann::json to_json(const CheckReport& report);
// A few lines: the verdict and counts, then one line per finding.
std::string format_check_report(const CheckReport& report);

}  // namespace hexcut
