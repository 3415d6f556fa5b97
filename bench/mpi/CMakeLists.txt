hardpoint_add_benchmark(mpi_bench mpi_bench.cpp)
target_link_libraries(mpi_bench PRIVATE hp_io hp_study MPI::MPI_CXX)
hardpoint_add_benchmark(islands_bench islands_bench.cpp)
target_link_libraries(islands_bench PRIVATE hp_io hp_study MPI::MPI_CXX)
