# Work distribution across MPI ranks (dynamic load balancing) and TBB threads; the process-wide
# MPI session. MPI is initialised only under an MPI launcher (mpirun, srun).
add_library(dynlift_distribute STATIC work_distribution.cc mpi_session.cc)
target_include_directories(dynlift_distribute PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_distribute PRIVATE MPI::MPI_C TBB::tbb)
# The C API only: Open MPI's mpi.h otherwise pulls in its deprecated C++ bindings (libmpi_cxx).
target_compile_definitions(dynlift_distribute PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
