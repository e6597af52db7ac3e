# vtkHatchingBenchmark: frame time of the hatching mapper against stock VTK.
# Not a test itself: run it with Examples/Benchmark/run_benchmark.sh (one test checks
# that a --shader-dir replacement that does not compile ends it with an error).
set(vtkhatching_benchmark_components
  CommonTransforms FiltersCore FiltersGeneral FiltersSources FiltersTexture IOGeometry IOImage)
foreach (component IN LISTS vtkhatching_benchmark_components)
  if (NOT TARGET VTK::${component})
    message(STATUS "vtkHatching: benchmark skipped, VTK::${component} is missing")
    return ()
  endif ()
endforeach ()

add_executable(vtkHatchingBenchmark Benchmark.cxx)
target_link_libraries(vtkHatchingBenchmark PRIVATE vtkHatching::Hatching
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonSystem
  VTK::CommonTransforms VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources
  VTK::FiltersTexture VTK::IOGeometry VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS vtkHatchingBenchmark MODULES vtkHatching::Hatching VTK::RenderingOpenGL2)

if (BUILD_TESTING)
  add_test(NAME TestBenchmarkShaderReplacement
    COMMAND "${CMAKE_COMMAND}" "-DBENCHMARK=$<TARGET_FILE:vtkHatchingBenchmark>"
      "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/TestBenchmarkShaderReplacement"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/TestBenchmarkShaderReplacement.cmake")
  set_tests_properties(TestBenchmarkShaderReplacement PROPERTIES LABELS "core" TIMEOUT 120)
  # under Xvfb, the X-connection retry the other tests preload (Testing/CMakeLists.txt)
  if (TARGET vtkHatchingXOpenDisplayRetry)
    set_property(TEST TestBenchmarkShaderReplacement APPEND PROPERTY
      ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:vtkHatchingXOpenDisplayRetry>")
  endif ()
endif ()
