// hexcut quality: the paper-style quality table and the validity check of a hex mesh.
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/mesh_check.h"
#include "core/quality.h"
#include "core/quality_fields.h"
#include "core/utf8.h"
#include "core/vtk_io.h"
#include "examples/cli/commands.h"

namespace hexcut::cli {
namespace {

std::map<int32_t, int64_t> hexes_per_region(const HexMesh& mesh) {
  std::map<int32_t, int64_t> counts;
  for (int32_t r : mesh.hex_region) ++counts[r];
  return counts;
}

int run_quality(const Args& args) {
  auto threads = parse_threads(args);
  if (!threads) return usage_error(args.command(), threads.message());
  const std::string& path = args.positionals()[0];
  auto input = read_vtk_file(path);
  if (!input) return input_error(args.command(), input.message());
  const HexMesh& mesh = input->mesh;
  const CheckedQuality checked = check_with_quality(mesh, threads.value());
  const CheckReport& check = checked.check;
  const QualityReport& quality = checked.quality.report;
  const auto regions = hexes_per_region(mesh);

  if (args.flag("--json")) {
    nlohmann::json region_json = nlohmann::json::object();
    for (auto [r, n] : regions) region_json[std::to_string(r)] = n;
    const nlohmann::json doc = {{"file", valid_utf8(path)},  // JSON refuses other bytes
                                {"valid", check.valid()},
                                {"hexes", mesh.num_hexes()},
                                {"nodes", mesh.num_nodes()},
                                {"region_hexes", region_json},
                                {"skipped_cells", input->skipped_cells},
                                {"notes", input->notes},
                                {"quality", to_json(quality)},
                                {"check", to_json(check)}};
    print(doc.dump(2));
  } else {
    for (const std::string& n : input->notes) note(args.command(), path + ": " + n);
    std::string regions_text;
    for (auto [r, n] : regions) {
      regions_text += (regions_text.empty() ? "" : ", ") + std::to_string(r) + " (" +
                      std::to_string(n) + " hexes)";
    }
    print(path + ": " + std::to_string(mesh.num_hexes()) + " hexes, " +
          std::to_string(mesh.num_nodes()) + " nodes, regions " + regions_text + "\n");
    print(format_quality_table(quality));
    print(format_check_report(check));
    if (!check.valid()) print("\n*** INVALID MESH: " + path + " fails the validity check ***");
  }
  if (!check.valid()) {
    std::cerr << "hexcut quality: " << path << ": the mesh is INVALID (see the check findings)\n";
    return kExitInvalidMesh;
  }
  return kExitOk;
}

}  // namespace

const Command kQualityCommand = {
    "quality",
    "quality table and validity check of a hex mesh",
    "quality MESH.vtk|MESH.vtu [--threads N] [--json]",
    "Reads a legacy .vtk or XML .vtu unstructured grid (hexahedra only; other cells are\n"
    "skipped with a note) and prints the quality table (average, standard deviation,\n"
    "minimum and maximum per metric, the paper's shape and scaled Jacobian first), the\n"
    "element counts and the findings of the validity check. Exit code 3 if the mesh is\n"
    "invalid.",
    1,
    1,
    {threads_option(),
     {"--json", nullptr, nullptr, "one JSON document with the same figures on stdout"}},
    run_quality,
};

}  // namespace hexcut::cli
