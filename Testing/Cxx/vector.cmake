# Vector export (vtkHatchingVectorExporter): SVG and PDF files of the strokes, compared
# with the GPU picture after rasterizing them with rsvg-convert (librsvg2-bin) and
# pdftoppm (poppler-utils); tests report skipped (125) without those tools or without
# the data packages they read.

find_program(VTKHATCHING_RSVG_CONVERT rsvg-convert)
find_program(VTKHATCHING_PDFTOPPM pdftoppm)

get_property(vtkhatching_vector_before DIRECTORY PROPERTY TESTS)
vtkhatching_add_tests(vector
  TestHatchingVectorExporter.cxx,NO_VALID
  TestHatchingVectorExporterBadInput.cxx,NO_VALID
  TestHatchingVectorExporterBrain.cxx,NO_VALID
  TestHatchingVectorExporterFails.cxx,NO_VALID
  TestHatchingVectorExporterRegions.cxx,NO_VALID
  )
get_property(vtkhatching_vector_tests DIRECTORY PROPERTY TESTS)
list(REMOVE_ITEM vtkhatching_vector_tests ${vtkhatching_vector_before})
set_tests_properties(${vtkhatching_vector_tests} PROPERTIES SKIP_RETURN_CODE 125)
target_sources(vtkHatchingTests-vector PRIVATE vtkHatchingVectorTestUtilities.cxx)
target_compile_definitions(vtkHatchingTests-vector PRIVATE
  "VTKHATCHING_RSVG_CONVERT=\"${VTKHATCHING_RSVG_CONVERT}\""
  "VTKHATCHING_PDFTOPPM=\"${VTKHATCHING_PDFTOPPM}\"")
# the bunny (vtkOBJReader)
target_link_libraries(vtkHatchingTests-vector PRIVATE VTK::IOGeometry)
# the bunny's write time is checked: not beside another test
set_tests_properties(vtkHatching::HatchingCxx-TestHatchingVectorExporter PROPERTIES RUN_SERIAL ON)
