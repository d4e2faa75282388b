find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(fuzz)

# The Catch2 main has its own translation unit: it is slow to compile and never changes.
add_library(hexcut_catch_main OBJECT catch_main.cpp)
target_link_libraries(hexcut_catch_main PUBLIC Catch2::Catch2)

add_executable(hexcut_tests
  cutter_bytes.cpp
  test_cutter_io.cpp
  test_grid.cpp
  test_mesh_check.cpp
  test_quality.cpp
  test_topology.cpp
  test_vtk_io.cpp
  test_quality_fast_paths.cpp
  test_frame_energy.cpp
  test_portable_math.cpp
  surface_builders.cpp
  test_cut_steps.cpp
  test_cut_models.cpp
  test_cut_real_models.cpp
  test_regressions.cpp
  test_self_intersection.cpp
  test_hostile_input.cpp
  test_cut_hostile.cpp
  test_kept_part_meshing.cpp
  test_triangle_box.cpp
  test_node_constraint.cpp
  test_union_boundary.cpp
  test_crease_capture.cpp
  test_cavities.cpp
  test_touching_solids.cpp
  test_crossing_cutters.cpp
  test_narrow_parts.cpp
  test_buffer_layers.cpp
  test_smoother_searches.cpp
  test_threads.cpp
)
target_link_libraries(hexcut_tests PRIVATE hexcut_core hexcut_fuzz_bodies hexcut_catch_main
                      Catch2::Catch2)
# Tests read the shared models beside the project's root and the real models of examples/.
target_compile_definitions(hexcut_tests PRIVATE
  HEXCUT_MODELS_DIR="${CMAKE_SOURCE_DIR}/../shared/models"
  HEXCUT_REGRESSIONS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/regressions"
  HEXCUT_REAL_MODELS_DIR="${CMAKE_SOURCE_DIR}/examples/models/real")
catch_discover_tests(hexcut_tests)
# catch_discover_tests reads the names as a CMake list: a ';' or a bracket in one merges it
# with the names after it into one ctest entry that matches no test case and runs nothing.
add_test(NAME test_case_names_are_cmake_safe
  COMMAND sh -c "! '$<TARGET_FILE:hexcut_tests>' --list-test-names-only | grep '[][;]'")

# The command line and VTK interoperability: they run the native hexcut tool.
if(TARGET hexcut)
  set(HEXCUT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with python3-vtk9 and numpy")
  set(HEXCUT_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models")
  add_subdirectory(cli)
  add_subdirectory(interop)
endif()
