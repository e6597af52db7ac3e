add_subdirectory(Cxx)

# A separate project builds against the install tree (find_package(vtkHatching)).
add_test(NAME vtkHatching-ConsumerBuild
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/ConsumerBuild"
    "-DVTK_DIR=${VTK_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/ConsumerBuild.cmake")
set_tests_properties(vtkHatching-ConsumerBuild PROPERTIES LABELS "core" TIMEOUT 600)
