# vtkHatchingBenchmark: frame time of the hatching mapper against stock VTK.
# Not a test: run it with Examples/Benchmark/run_benchmark.sh.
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
