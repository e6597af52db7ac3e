# Reliability (issue 9): bad input, GPU resource lifecycle, soak, determinism.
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
  )
# the tests read GL errors themselves (glGetError; VTK's own check is compiled out in
# Debian's release build), so they link the GL library
target_link_libraries(vtkHatchingTests-reliability PRIVATE VTK::opengl)
set_tests_properties(vtkHatching::HatchingCxx-TestReliabilitySoak PROPERTIES TIMEOUT 300)
