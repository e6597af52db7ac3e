# Examples: small programs a user can copy. They build in this tree against the
# module target, and the same sources build against an installed vtkHatching (see
# Examples/Cxx/Consumer, which the ConsumerBuild test compiles that way).
add_subdirectory(Cxx)
add_subdirectory(Benchmark)
