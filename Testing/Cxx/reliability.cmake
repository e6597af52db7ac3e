# Reliability: bad input, GPU resource lifecycle, soak, determinism.
# Every test measures (messages, ink amounts, counts, bytes); none needs a baseline.
# Sanitizer and valgrind runs are scripts, not tests: Scripts/sanitize.sh,
# Scripts/valgrind-core.sh.

vtkhatching_add_tests(reliability
  TestReliabilityBadInput.cxx,NO_VALID
  TestReliabilityPrimitives.cxx,NO_VALID
  TestReliabilityLifecycle.cxx,NO_VALID
  TestReliabilitySharedUpload.cxx,NO_VALID
  TestReliabilitySoak.cxx,NO_VALID
  TestReliabilityDeterminism.cxx,NO_VALID
  TestReliabilityFuzzedImages.cxx,NO_VALID
  TestReliabilityStrokeMapLifetime.cxx,NO_VALID
  )
# the tests read GL errors themselves (glGetError; VTK's own check is compiled out in
# Debian's release build), so they link the GL library (VTK::opengl before 9.4;
# 9.4 loads OpenGL at run time through glad and no longer provides VTK::opengl (upstream
# "support runtime OpenGL window selection"): glGetError then comes from VTK::glad, which
# VTK::RenderingOpenGL2 links for its users)
if (TARGET VTK::opengl)
  target_link_libraries(vtkHatchingTests-reliability PRIVATE VTK::opengl)
endif ()
set_tests_properties(vtkHatching::HatchingCxx-TestReliabilitySoak PROPERTIES TIMEOUT 300)

# Negative control of the soak: 256 bytes kept every frame must fail its heap bound
# (the test then passes only if that check fails and every other one holds). 1,500
# frames: the bound is per frame, and the heap in use has no allocator steps to wait out.
add_test(NAME vtkHatching::HatchingCxx-TestReliabilitySoakLeak
  COMMAND vtkHatchingTests-reliability TestReliabilitySoak -frames 1500 -inject-leak 256)
# determinism across processes: the test run twice, its printed hashes compared with
# each other and with the stored ones
add_test(NAME vtkHatching::HatchingCxx-TestReliabilityDeterminismProcesses
  COMMAND "${CMAKE_COMMAND}" "-DDRIVER=$<TARGET_FILE:vtkHatchingTests-reliability>"
    -DTEST=TestReliabilityDeterminism
    "-DSTORED=${CMAKE_CURRENT_SOURCE_DIR}/../Data/Hashes/TestReliabilityDeterminism.txt"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/../SameInTwoProcesses.cmake")
foreach (test IN ITEMS TestReliabilitySoakLeak TestReliabilityDeterminismProcesses)
  set_tests_properties(vtkHatching::HatchingCxx-${test} PROPERTIES
    LABELS reliability
    FAIL_REGULAR_EXPRESSION "(\n|^)ERROR: ;ERR\\|;instance(s)? still around")
  if (_vtk_testing_ld_preload)
    set_property(TEST vtkHatching::HatchingCxx-${test} APPEND PROPERTY
      ENVIRONMENT "LD_PRELOAD=${_vtk_testing_ld_preload}")
  endif ()
endforeach ()
set_tests_properties(vtkHatching::HatchingCxx-TestReliabilitySoakLeak PROPERTIES TIMEOUT 300)
