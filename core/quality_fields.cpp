#include "core/quality_fields.h"

#include <limits>

#include "core/mesh_topology.h"
#include "core/parallel.h"

namespace hexcut {
namespace {

// The statistics of the values of the hexes in range, in hex order as quality_report streams
// them. The 7 accumulators and 2 histograms are split into one group per thread; a group
// updates its members hex by hex, so their dependency chains (a division per value) overlap.
QualityReport report_of(const std::vector<CellField>& fields, const std::vector<uint8_t>& in_range,
                        int threads) {
  const std::vector<MetricInfo>& table = metric_table();
  const MetricInfo& sj = metric_info(Metric::kScaledJacobian);
  const MetricInfo& shape = metric_info(Metric::kShape);
  QualityReport report;
  report.scaled_jacobian_histogram = make_histogram(sj.full_min, sj.full_max, kReportHistogramBins);
  report.shape_histogram = make_histogram(shape.full_min, shape.full_max, kReportHistogramBins);
  std::vector<MetricAccumulator> acc;
  std::vector<const double*> values;  // per accumulator, then per histogram
  for (size_t m = 0; m < table.size(); ++m) {
    acc.emplace_back(table[m]);
    values.push_back(fields[m].values.data());
  }
  Histogram* histograms[2] = {&report.scaled_jacobian_histogram, &report.shape_histogram};
  for (Metric metric : {Metric::kScaledJacobian, Metric::kShape}) {
    for (size_t m = 0; m < table.size(); ++m)
      if (table[m].metric == metric) values.push_back(fields[m].values.data());
  }
  const auto n_acc = static_cast<int64_t>(acc.size());
  parallel_ranges(static_cast<int64_t>(values.size()), threads, [&](int64_t first, int64_t last) {
    for (size_t h = 0; h < in_range.size(); ++h) {
      if (!in_range[h]) continue;
      for (int64_t k = first; k < last; ++k) {
        if (k < n_acc) {
          acc[k].add(values[k][h]);
        } else {
          histograms[k - n_acc]->add(values[k][h]);
        }
      }
    }
  });
  for (size_t m = 0; m < table.size(); ++m)
    report.stats[static_cast<size_t>(table[m].metric)] = acc[m].stats();
  for (uint8_t counted : in_range) report.hexes += counted;
  return report;
}

}  // namespace

MeshQuality mesh_quality(const HexMesh& mesh, int threads) {
  const std::vector<MetricInfo>& table = metric_table();
  MeshQuality out;
  for (const MetricInfo& info : table) {
    out.fields.push_back(
        {info.key, std::vector<double>(mesh.num_hexes(), std::numeric_limits<double>::quiet_NaN()),
         false});
  }
  out.validity.assign(mesh.num_hexes(), HexValidity{});
  std::vector<uint8_t> in_range(mesh.num_hexes(), 0);
  parallel_ranges(mesh.num_hexes(), threads, [&](int64_t begin, int64_t end) {
    for (auto h = static_cast<int32_t>(begin); h < end; ++h) {
      if (!hex_nodes_in_range(mesh, h)) continue;
      const HexQuality q = hex_quality(mesh.corners(h));
      for (size_t m = 0; m < table.size(); ++m) out.fields[m].values[h] = q.value(table[m].metric);
      out.validity[h] = {q.degenerate, q.inverted()};
      in_range[h] = 1;
    }
  });
  out.report = report_of(out.fields, in_range, threads);
  return out;
}

std::vector<CellField> quality_cell_fields(const HexMesh& mesh) {
  return std::move(mesh_quality(mesh).fields);
}

CheckedQuality check_with_quality(const HexMesh& mesh, int threads) {
  CheckedQuality out;
  CheckOptions options;
  options.threads = threads;
  bool evaluated = false;
  out.check = check_mesh(
      mesh,
      [&]() -> const std::vector<HexValidity>& {
        out.quality = mesh_quality(mesh, threads);
        evaluated = true;
        return out.quality.validity;
      },
      options);
  // The check asks for the validity unless the arrays are malformed or hold no hex.
  if (!evaluated) out.quality = mesh_quality(mesh, threads);
  return out;
}

}  // namespace hexcut
