// Native multithreading (parallel.h) leaves every result as it is: cuts (their smoothing
// sweeps), checks, quality and their files with 1, 2 and 3 threads, compared bit for bit.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/grid.h"
#include "core/mesh_check.h"
#include "core/parallel.h"
#include "core/quality_fields.h"
#include "core/vtk_io.h"

using namespace hexcut;

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void require_same_fields(const std::vector<CellField>& a, const std::vector<CellField>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    CAPTURE(a[f].name);
    CHECK(a[f].name == b[f].name);
    CHECK(same_bits(a[f].values, b[f].values));
  }
}

// Every file format of the mesh with its fields.
std::vector<std::string> files(const HexMesh& mesh, const std::vector<CellField>& fields) {
  std::vector<std::string> out;
  for (VtkFormat format : {VtkFormat::kLegacyBinary, VtkFormat::kLegacyAscii,
                           VtkFormat::kXmlAppended, VtkFormat::kXmlBase64})
    out.push_back(write_vtk(mesh, fields, format));
  return out;
}

}  // namespace

TEST_CASE("threads: parallel_ranges covers every index once") {
  for (int threads : {1, 2, 3, 7}) {
    for (int64_t count : {0, 1, 2, 5, 1000}) {
      std::vector<int> hits(count, 0);
      parallel_ranges(count, threads, [&](int64_t begin, int64_t end) {
        for (int64_t i = begin; i < end; ++i) ++hits[i];
      });
      CAPTURE(threads, count);
      CHECK(std::count(hits.begin(), hits.end(), 1) == count);
    }
  }
  // An exception in a range reaches the caller.
  CHECK_THROWS_AS(parallel_ranges(10, 2,
                                  [](int64_t begin, int64_t) {
                                    if (begin > 0) throw std::runtime_error("range");
                                  }),
                  std::runtime_error);
}

TEST_CASE("threads: parallel_levels runs every item once, a level after the other") {
  const std::vector<int64_t> offsets = {0, 0, 1, 6, 8, 25, 25, 28};
  for (int threads : {1, 2, 3}) {
    CAPTURE(threads);
    std::vector<int> hits(28, 0), thread_of(28, -1);
    std::vector<int64_t> tick(28, -1);
    std::atomic<int64_t> clock{0};
    parallel_levels(offsets, threads, [&](int thread, int64_t item) {
      ++hits[item];
      thread_of[item] = thread;
      tick[item] = clock.fetch_add(1);
    });
    CHECK(std::count(hits.begin(), hits.end(), 1) == 28);
    CHECK(*std::min_element(thread_of.begin(), thread_of.end()) == 0);
#ifdef __EMSCRIPTEN__
    const int last_thread = 0;  // no pthreads: every item on the calling thread
#else
    const int last_thread = threads - 1;
#endif
    CHECK(*std::max_element(thread_of.begin(), thread_of.end()) == last_thread);
    // Every item of a level was called after every item of the levels before.
    for (size_t l = 1; l + 1 < offsets.size(); ++l)
      for (int64_t i = offsets[l]; i < offsets[l + 1]; ++i)
        for (int64_t j = 0; j < offsets[l]; ++j) CHECK(tick[j] < tick[i]);
  }
  // An exception reaches the caller; the other threads are not left waiting for the thrower.
  CHECK_THROWS_AS(parallel_levels(offsets, 2,
                                  [](int, int64_t item) {
                                    if (item == 3) throw std::runtime_error("item");
                                  }),
                  std::runtime_error);
}

TEST_CASE("threads: a cut with 1, 2 and 3 threads gives the same mesh, reports and files") {
  auto set = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/two_cylinders.glb");
  REQUIRE(set.ok());
  CutOptions options;
  options.cells = 18;
  options.keep = Keep::kAll;  // several regions: the check goes per region
  options.smooth_iterations = 4;
  options.threads = 1;
  auto one = cut(set->surfaces, options);
  REQUIRE(one.ok());
  REQUIRE(one->mesh.num_hexes() > 2000);
  REQUIRE(one->check.regions > 1);
  const std::vector<std::string> one_files = files(one->mesh, one->cell_fields);
  for (int threads : {2, 3}) {
    CAPTURE(threads);
    options.threads = threads;
    auto many = cut(set->surfaces, options);
    REQUIRE(many.ok());
    CHECK(same_bits(one->mesh.positions, many->mesh.positions));
    CHECK(one->mesh.hex_verts == many->mesh.hex_verts);
    CHECK(one->mesh.hex_region == many->mesh.hex_region);
    CHECK(to_json(one->check).dump() == to_json(many->check).dump());
    CHECK(to_json(one->quality).dump() == to_json(many->quality).dump());
    require_same_fields(one->cell_fields, many->cell_fields);
    CHECK(files(many->mesh, many->cell_fields) == one_files);
  }
}

TEST_CASE("threads: the check lists the same findings, in the same order, with 2 threads") {
  auto spec = grid_spec(Box{Vec3(0, 0, 0), Vec3(6, 5, 4)}, 6, 5, 4);
  REQUIRE(spec.ok());
  HexMesh mesh = make_grid_mesh(spec.value());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.45, 0.45);
  for (double& x : mesh.positions) x += jitter(rng);  // inverts some hexes
  // Hex 0 again (a duplicate), a node at the place of node 3 used by hex 7 (coincident) and
  // one used by none.
  mesh.hex_verts.insert(mesh.hex_verts.end(), mesh.hex_verts.begin(), mesh.hex_verts.begin() + 8);
  mesh.hex_region.push_back(0);
  mesh.add_node(mesh.node(3));
  mesh.hex_verts[8 * 7 + 1] = mesh.num_nodes() - 1;
  mesh.add_node(Vec3(10, 10, 10));
  const CheckReport serial = check_mesh(mesh);
  std::vector<std::string> kinds;
  for (const CheckFinding& f : serial.findings) kinds.push_back(f.kind);
  INFO(format_check_report(serial));
  // Hexes first, then duplicates, faces and nodes, as a serial check orders them.
  REQUIRE(kinds.size() >= 4);
  CHECK(kinds.front() == "inverted_hex");
  CHECK(std::find(kinds.begin(), kinds.end(), "duplicate_hex") <
        std::find(kinds.begin(), kinds.end(), "face_in_more_than_two_hexes"));
  CHECK(kinds.back() == "unused_nodes");
  CHECK(serial.find("coincident_nodes") != nullptr);

  CheckOptions options;
  options.threads = 2;
  const MeshQuality quality = mesh_quality(mesh, 2);
  const CheckReport parallel = check_mesh(
      mesh, [&]() -> const std::vector<HexValidity>& { return quality.validity; }, options);
  CHECK(to_json(parallel).dump() == to_json(serial).dump());
  CHECK(to_json(quality.report).dump() == to_json(quality_report(mesh)).dump());
  require_same_fields(quality.fields, quality_cell_fields(mesh));
}
