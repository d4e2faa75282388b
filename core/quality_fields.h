// The quality of every hex of a mesh from one evaluation each: the metrics as VTK cell arrays
// (one per entry of metric_table()), the validity that decides the check, and the report.
#pragma once

#include <vector>

#include "core/hex_mesh.h"
#include "core/mesh_check.h"
#include "core/quality.h"
#include "core/quality_metrics.h"
#include "core/vtk_io.h"

namespace hexcut {

struct MeshQuality {
  // Named by the metric keys ("scaled_jacobian", "shape", ...), in metric_table() order; NaN
  // for hexes with a node id out of range.
  std::vector<CellField> fields;
  std::vector<HexValidity> validity;  // per hex as hex_validity decides (false out of range)
  QualityReport report;               // quality_report(mesh)
};

// `threads`: see parallel.h; the result is the same for any count.
MeshQuality mesh_quality(const HexMesh& mesh, int threads = 1);

// mesh_quality(mesh).fields.
std::vector<CellField> quality_cell_fields(const HexMesh& mesh);

// The validity check of the mesh and the quality of its hexes, each hex evaluated once: the
// check takes its validity from mesh_quality, which runs after the topology checks have freed
// their scratch memory, so that its arrays reuse it.
struct CheckedQuality {
  CheckReport check;
  MeshQuality quality;
};
CheckedQuality check_with_quality(const HexMesh& mesh, int threads = 1);

}  // namespace hexcut
