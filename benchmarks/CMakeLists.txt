# Benchmarks: built with the project, run by the scripts beside them.
add_executable(fluid_benchmark fluid_benchmark.cc)
target_link_libraries(fluid_benchmark capsuleft)
deal_ii_setup_target(fluid_benchmark)
add_executable(pressure_multigrid pressure_multigrid.cc)
target_link_libraries(pressure_multigrid capsuleft)
deal_ii_setup_target(pressure_multigrid)
