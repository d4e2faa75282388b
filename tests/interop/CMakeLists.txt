# VTK's own readers and vtkMeshQuality against our files and figures (python3-vtk9).
add_test(NAME vtk_interop
         COMMAND ${HEXCUT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_interop.py $<TARGET_FILE:hexcut>
                 ${HEXCUT_MODELS_DIR})
