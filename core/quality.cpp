#include "core/quality.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/mesh_topology.h"
#include "core/quality_fields.h"

namespace hexcut {
namespace {

bool outside(double value, const MetricInfo& info) {
  return !(value >= info.acceptable_min && value <= info.acceptable_max);
}

nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const Histogram& h) {
  return {{"lo", h.lo}, {"hi", h.hi}, {"counts", h.counts}};
}

// Four significant digits, as in the paper's tables.
std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%#.4g", v);
  return buf;
}

std::string range(double lo, double hi) {
  auto end = [](double v) {
    if (std::isinf(v)) return std::string(v > 0 ? "inf" : "-inf");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  return "[" + end(lo) + ", " + end(hi) + "]";
}

std::string pad(std::string s, size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s;
}

}  // namespace

void MetricAccumulator::add(double value) {
  ++count_;
  if (outside(value, *info_)) ++outside_;
  if (std::isnan(value)) return;
  if (finite_ == 0) min_ = max_ = value;
  min_ = std::min(min_, value);
  max_ = std::max(max_, value);
  ++finite_;
  const double delta = value - mean_;
  mean_ += delta / static_cast<double>(finite_);
  m2_ += delta * (value - mean_);
}

MetricStats MetricAccumulator::stats() const {
  MetricStats s;
  s.count = count_;
  s.outside_acceptable = outside_;
  if (finite_ == 0) return s;
  s.average = mean_;
  s.min = min_;
  s.max = max_;
  s.std_dev = finite_ > 1 ? std::sqrt(m2_ / static_cast<double>(finite_ - 1)) : 0;
  return s;
}

MetricStats metric_stats(const std::vector<double>& values, const MetricInfo& info) {
  MetricAccumulator acc(info);
  for (double v : values) acc.add(v);
  return acc.stats();
}

void Histogram::add(double value) {
  if (counts.empty() || std::isnan(value)) return;
  const auto bins = static_cast<double>(counts.size());
  const double t = hi > lo ? (value - lo) / (hi - lo) * bins : 0;
  // Clamp in double before converting: ±inf and huge values must not reach the cast.
  const size_t bin = t <= 0 ? 0 : t >= bins ? counts.size() - 1 : static_cast<size_t>(t);
  ++counts[bin];
}

Histogram make_histogram(double lo, double hi, int bins) {
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins > 0 ? bins : 0, 0);
  return h;
}

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
  Histogram h = make_histogram(lo, hi, bins);
  for (double v : values) h.add(v);
  return h;
}

std::vector<double> mesh_metric(const HexMesh& mesh, Metric metric) {
  std::vector<double> values(mesh.num_hexes(), std::numeric_limits<double>::quiet_NaN());
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    if (hex_nodes_in_range(mesh, h)) values[h] = hex_metric(metric, mesh.corners(h));
  }
  return values;
}

QualityReport quality_report(const HexMesh& mesh) { return mesh_quality(mesh).report; }

nlohmann::json to_json(const QualityReport& report) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const MetricInfo& info : metric_table()) {
    const MetricStats& s = report[info.metric];
    metrics[info.key] = {
        {"label", info.label},
        {"average", s.average},
        {"std_dev", s.std_dev},
        {"min", s.min},
        {"max", s.max},
        {"count", s.count},
        {"outside_acceptable", s.outside_acceptable},
        {"acceptable", {finite_or_null(info.acceptable_min), finite_or_null(info.acceptable_max)}},
        {"higher_is_better", info.higher_is_better}};
  }
  return {{"hexes", report.hexes},
          {"metrics", metrics},
          {"histograms",
           {{"scaled_jacobian", to_json(report.scaled_jacobian_histogram)},
            {"shape", to_json(report.shape_histogram)}}}};
}

std::string format_quality_table(const QualityReport& report) {
  constexpr size_t kName = 13, kNum = 11, kRange = 14;
  std::string out = pad("", kName) + pad("Avg.", kNum) + pad("Std. Dev.", kNum) +
                    pad("Min.", kNum) + pad("Max.", kNum) + pad("Acceptable", kRange) + "Outside\n";
  for (const MetricInfo& info : metric_table()) {
    const MetricStats& s = report[info.metric];
    out += pad(info.short_label, kName) + pad(number(s.average), kNum) +
           pad(number(s.std_dev), kNum) + pad(number(s.min), kNum) + pad(number(s.max), kNum) +
           pad(range(info.acceptable_min, info.acceptable_max), kRange) +
           std::to_string(s.outside_acceptable) + "\n";
  }
  out += std::to_string(report.hexes) + " hexes\n";
  return out;
}

}  // namespace hexcut
