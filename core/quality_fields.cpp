#include "core/quality_fields.h"

#include <limits>

#include "core/mesh_topology.h"

namespace hexcut {
namespace {

// The statistics of the values in hex order, as quality_report streams them.
QualityReport report_of(const HexMesh& mesh, const std::vector<CellField>& fields) {
  const std::vector<MetricInfo>& table = metric_table();
  std::vector<MetricAccumulator> acc;
  for (const MetricInfo& info : table) acc.emplace_back(info);
  const MetricInfo& sj = metric_info(Metric::kScaledJacobian);
  const MetricInfo& shape = metric_info(Metric::kShape);
  QualityReport report;
  report.scaled_jacobian_histogram = make_histogram(sj.full_min, sj.full_max, kReportHistogramBins);
  report.shape_histogram = make_histogram(shape.full_min, shape.full_max, kReportHistogramBins);
  size_t sj_field = 0, shape_field = 0;
  for (size_t m = 0; m < table.size(); ++m) {
    if (table[m].metric == Metric::kScaledJacobian) sj_field = m;
    if (table[m].metric == Metric::kShape) shape_field = m;
  }
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    if (!hex_nodes_in_range(mesh, h)) continue;
    for (size_t m = 0; m < table.size(); ++m) acc[m].add(fields[m].values[h]);
    report.scaled_jacobian_histogram.add(fields[sj_field].values[h]);
    report.shape_histogram.add(fields[shape_field].values[h]);
    ++report.hexes;
  }
  for (size_t m = 0; m < table.size(); ++m)
    report.stats[static_cast<size_t>(table[m].metric)] = acc[m].stats();
  return report;
}

}  // namespace

MeshQuality mesh_quality(const HexMesh& mesh) {
  const std::vector<MetricInfo>& table = metric_table();
  MeshQuality out;
  for (const MetricInfo& info : table) {
    out.fields.push_back(
        {info.key, std::vector<double>(mesh.num_hexes(), std::numeric_limits<double>::quiet_NaN()),
         false});
  }
  out.validity.assign(mesh.num_hexes(), HexValidity{});
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    if (!hex_nodes_in_range(mesh, h)) continue;
    const HexQuality q = hex_quality(mesh.corners(h));
    for (size_t m = 0; m < table.size(); ++m) out.fields[m].values[h] = q.value(table[m].metric);
    out.validity[h] = {q.degenerate, q.inverted()};
  }
  out.report = report_of(mesh, out.fields);
  return out;
}

std::vector<CellField> quality_cell_fields(const HexMesh& mesh) {
  return std::move(mesh_quality(mesh).fields);
}

}  // namespace hexcut
