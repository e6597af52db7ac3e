# The benchmark's checks (label core): in a group of their own, as the
# allocation test replaces operator new for its whole executable.

vtkhatching_add_tests(core
  TestBenchmarkAllocations.cxx,NO_VALID
  )
