# The hexcut core library: meshing, quality and file formats. No stdout, no exit().
add_library(hexcut_core
  cutter_io.cpp
  cutter_report.cpp
  gltf_accessor.cpp
  gltf_document.cpp
  gltf_reader.cpp
  stl_reader.cpp
  surface_repair.cpp
  cavities.cpp
  touching_solids.cpp
  self_intersection.cpp
  utf8.cpp
  tinygltf_impl.cpp
  grid.cpp
  coincident_nodes.cpp
  mesh_check.cpp
  mesh_topology.cpp
  quad_surface_check.cpp
  quality.cpp
  quality_metrics.cpp
  base64.cpp
  file_bytes.cpp
  vtk_legacy_read.cpp
  vtk_read.cpp
  vtk_scalar.cpp
  vtk_to_hex_mesh.cpp
  vtk_write.cpp
  vtk_xml_read.cpp
  xml_lite.cpp
  quality_fields.cpp
  parallel.cpp
  # The cutting pipeline.
  cut.cpp
  kept_part_meshing.cpp
  cut_guards.cpp
  narrow_parts.cpp
  cut_report.cpp
  cell_labels.cpp
  fit_mesh.cpp
  buffer_layers.cpp
  union_boundary.cpp
  grid_field.cpp
  mesh_smooth.cpp
  smoother.cpp
  smoother_patch.cpp
  smoother_search.cpp
  node_energy.cpp
  mesh_volume.cpp
  node_constraint.cpp
  portable_math.cpp
  projection_surfaces.cpp
  constraint_release.cpp
  surface_query.cpp
  tri_surface_components.cpp
  triangle_box.cpp
  triangle_geometry.cpp
)
target_include_directories(hexcut_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(hexcut_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# Eigen's SSE2 paths sum in another order than its scalar code in wasm: without them the
# native and WebAssembly builds compute the same bits.
target_compile_definitions(hexcut_core PUBLIC EIGEN_DONT_VECTORIZE)
# Native builds run the smoothing sweeps, the check and the quality on several threads when asked
# (parallel.h); the WebAssembly build (Emscripten without pthreads) stays single-threaded.
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  target_link_libraries(hexcut_core PUBLIC Threads::Threads)
  target_compile_definitions(hexcut_core PRIVATE HEXCUT_THREADS)
endif()
target_include_directories(hexcut_core PRIVATE ${TINYGLTF_INCLUDE_DIR})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hexcut_core PRIVATE -Wall -Wextra -Wpedantic)
endif()
