// hexcut cut: the mesh-cutting pipeline on the base grid of a box, written as .vtk/.vtu.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/cut.h"
#include "core/cut_report.h"
#include "core/cutter_io.h"
#include "core/file_bytes.h"
#include "core/utf8.h"
#include "core/vtk_io.h"
#include "examples/cli/commands.h"

namespace hexcut::cli {
namespace {

Result<CutOptions> options_from_args(const Args& args) {
  CutOptions options;
  if (const std::string* box = args.value("--box")) {
    if (args.value("--margin")) return Status::error("--box and --margin exclude each other");
    auto b = parse_numbers("--box", *box, {6});
    if (!b) return b.status();
    const std::vector<double>& v = b.value();
    options.box = Box{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
  }
  if (const std::string* margin = args.value("--margin")) {
    auto m = parse_numbers("--margin", *margin, {1});
    if (!m) return m.status();
    if (m.value()[0] < 0) return Status::error("--margin: must not be negative");
    options.margin_cells = m.value()[0];
  }
  if (const std::string* cells = args.value("--cells")) {
    auto c = parse_positive_ints("--cells", *cells, {1});
    if (!c) return c.status();
    options.cells = c.value()[0];
  }
  if (const std::string* keep = args.value("--keep")) {
    auto k = parse_keep(*keep);
    if (!k) return k.status();
    options.keep = k.value();
  }
  if (const std::string* smooth = args.value("--smooth")) {
    auto s = parse_numbers("--smooth", *smooth, {1});
    if (!s) return s.status();
    const double n = s.value()[0];
    if (n < 0 || n > 1000 || n != std::floor(n))
      return Status::error("--smooth: expected a whole number of iterations from 0 to 1000");
    options.smooth_iterations = static_cast<int32_t>(n);
  }
  if (const std::string* crease = args.value("--crease-angle")) {
    auto a = parse_numbers("--crease-angle", *crease, {1});
    if (!a) return a.status();
    if (a.value()[0] <= 0 || a.value()[0] > 180)
      return Status::error("--crease-angle: expected degrees in (0, 180]");
    options.crease_degrees = a.value()[0];
  }
  options.buffer = !args.flag("--no-buffer");
  auto threads = parse_threads(args);
  if (!threads) return threads.status();
  options.threads = threads.value();
  return options;
}

int run_cut(const Args& args) {
  auto options = options_from_args(args);
  if (!options) return usage_error(args.command(), options.message());
  const std::string* out = args.value("--output");
  if (!out) return usage_error(args.command(), "-o OUT.vtk|OUT.vtu is required");
  const std::string ext = file_extension(*out);
  if (ext != ".vtk" && ext != ".vtu")
    return usage_error(args.command(), *out + ": the output must end in .vtk or .vtu");
  // Before the cut, which may take minutes, not after it.
  if (Status s = check_output_path(*out); !s) return input_error(args.command(), s.message());

  std::vector<TriSurface> cutters;
  for (const std::string& path : args.positionals()) {
    auto set = load_cutters(path);
    if (!set) return input_error(args.command(), set.message());
    for (const std::string& w : set->warnings) note(args.command(), w);
    for (TriSurface& s : set->surfaces) cutters.push_back(std::move(s));
  }
  auto result = cut(cutters, options.value());
  if (!result) return input_error(args.command(), result.message());
  if (Status s = write_vtk_file(*out, result->mesh, result->cell_fields); !s)
    return input_error(args.command(), s.message());

  if (args.flag("--json")) {
    nlohmann::json doc = to_json(result.value(), options.value());
    doc["output"] = valid_utf8(*out);  // JSON refuses other bytes
    print(doc.dump(2));
  } else {
    print(format_cut_report(result.value(), options.value()));
    print("wrote " + *out);
  }
  if (!result->check.valid()) {
    std::cerr << "hexcut cut: the mesh is INVALID (see the check findings); " << *out
              << " flags the bad hexes in the cell array 'invalid'\n";
    return kExitInvalidMesh;
  }
  return kExitOk;
}

}  // namespace

const Command kCutCommand = {
    "cut",
    "cut a structured hex grid with cutting surfaces (the mesh-cutting pipeline)",
    "cut CUTTER.glb|.gltf|.stl... [--box X0,Y0,Z0,X1,Y1,Z1 | --margin CELLS] [--cells N]\n"
    "      [--keep outside|inside|all] [--no-buffer] [--smooth ITERATIONS] [--threads N]\n"
    "      -o OUT.vtk|OUT.vtu [--json]",
    "Meshes the box (default: the cutters' bounding box plus --margin cells, 2 by default)\n"
    "with --cells cells (40 by default) along its longest side, fits the grid to every\n"
    "surface of every cutter file (closed surfaces form a union, less the cavities: closed\n"
    "surfaces wound inward inside them; open ones split the block),\n"
    "inserts a buffer layer of hexes on both sides of the surfaces, removes the side not\n"
    "kept (outside: the block minus the cutters; inside: the solid inside them; all: every\n"
    "region, with its id in the cell array 'region') and smooths. The result is checked:\n"
    "exit code 3 if it is invalid, with the bad hexes flagged in the cell array 'invalid'.",
    1,
    1000,
    {{"--box", nullptr, "X0,Y0,Z0,X1,Y1,Z1", "the block to mesh"},
     {"--margin", nullptr, "CELLS", "margin around the cutters' bounding box, in cells"},
     {"--cells", nullptr, "N", "cells along the longest side of the box"},
     {"--keep", nullptr, "outside|inside|all", "which side of the cutters to mesh"},
     {"--no-buffer", nullptr, nullptr, "skip the buffer layer (the paper's doublets remain)"},
     {"--smooth", nullptr, "ITERATIONS", "Laplacian sweeps before optimisation (0: none)"},
     {"--crease-angle", nullptr, "DEGREES",
      "cutter edges sharper than this become feature curves (default 180: none)"},
     threads_option(),
     {"--output", "-o", "FILE", "the .vtk (legacy binary) or .vtu (XML) to write"},
     {"--json", nullptr, nullptr, "the report as one JSON document on stdout"}},
    run_cut,
};

}  // namespace hexcut::cli
