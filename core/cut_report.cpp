#include "core/cut_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/mesh_volume.h"
#include "core/quality.h"
#include "core/quality_fields.h"
#include "core/quality_metrics.h"

namespace hexcut {

const char* keep_name(Keep keep) {
  switch (keep) {
    case Keep::kOutside:
      return "outside";
    case Keep::kInside:
      return "inside";
    case Keep::kAll:
      break;
  }
  return "all";
}

Result<Keep> parse_keep(const std::string& text) {
  if (text == "outside") return Keep::kOutside;
  if (text == "inside") return Keep::kInside;
  if (text == "all") return Keep::kAll;
  return Status::error("--keep: expected outside, inside or all (got '" + text + "')");
}

nlohmann::json to_json(const CutResult& result, const CutOptions& options) {
  const CutStats& s = result.stats;
  nlohmann::json timings = nlohmann::json::array();
  double total = 0;
  for (const StageTiming& t : result.timings) {
    timings.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
    total += t.seconds;
  }
  nlohmann::json volumes = nlohmann::json::object();
  for (const auto& [region, volume] : region_volumes(result.mesh))
    volumes[std::to_string(region)] = volume;
  return {
      {"valid", result.check.valid()},
      {"region_volumes", volumes},
      {"options",
       {{"cells", options.cells},
        {"keep", keep_name(options.keep)},
        {"buffer", options.buffer},
        {"smooth", options.smooth_iterations}}},
      {"grid",
       {{"box",
         {{s.box.lo.x(), s.box.lo.y(), s.box.lo.z()}, {s.box.hi.x(), s.box.hi.y(), s.box.hi.z()}}},
        {"cells", {s.nx, s.ny, s.nz}},
        {"cell_size", s.cell_size}}},
      {"counts",
       {{"grid_hexes", s.grid_hexes},
        {"removed_hexes", s.removed_hexes},
        {"buffer_hexes", s.buffer_hexes},
        {"moved_nodes", s.moved_nodes},
        {"relabelled_cells", s.relabelled_cells},
        {"nonmanifold_vertices", s.nonmanifold_vertices},
        {"smoothed_nodes", s.smoothed_nodes},
        {"smoothing_passes", s.smoothing_passes},
        {"meshings", s.meshings},
        {"released_nodes", s.released_nodes},
        {"released_departure_cells", s.released_departure_cells},
        {"hexes", s.final_hexes},
        {"nodes", s.final_nodes}}},
      {"timings", timings},
      {"total_seconds", total},
      {"warnings", result.warnings},
      {"quality", to_json(result.quality)},
      {"check", to_json(result.check)},
  };
}

std::string format_cut_report(const CutResult& result, const CutOptions& options) {
  const CutStats& s = result.stats;
  char line[512];
  std::string text;
  std::snprintf(line, sizeof line,
                "grid %d x %d x %d (cell %.4g), keep %s: %lld grid hexes, %lld removed, %lld "
                "buffer hexes added, %lld nodes moved onto the surfaces\n"
                "result: %lld hexes, %lld nodes\n",
                s.nx, s.ny, s.nz, s.cell_size, keep_name(options.keep),
                static_cast<long long>(s.grid_hexes), static_cast<long long>(s.removed_hexes),
                static_cast<long long>(s.buffer_hexes), static_cast<long long>(s.moved_nodes),
                static_cast<long long>(s.final_hexes), static_cast<long long>(s.final_nodes));
  text += line;
  text += "time:";
  for (const StageTiming& t : result.timings) {
    std::snprintf(line, sizeof line, " %s %.3f s", t.stage.c_str(), t.seconds);
    text += line;
  }
  text += "\n";
  for (const std::string& w : result.warnings) text += "warning: " + w + "\n";
  text += "\n" + format_quality_table(result.quality) + "\n" + format_check_report(result.check);
  return text;
}

std::vector<CellField> cut_cell_fields(MeshQuality&& quality) {
  std::vector<CellField> fields = {{"invalid", {}, true}};
  fields[0].values.reserve(quality.validity.size());
  for (const HexValidity& v : quality.validity)
    fields[0].values.push_back(v.degenerate || v.inverted ? 1 : 0);
  for (CellField& f : quality.fields) fields.push_back(std::move(f));
  return fields;
}

}  // namespace hexcut
