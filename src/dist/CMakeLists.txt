# The MPI wrapper; MPI stays private to this module (SHM_WITH_MPI off: a single-process group).
shm_add_module(dist
  SOURCES communicator.cpp
  PUBLIC_DEPS shm::rl
  PRIVATE_DEPS shm::core)
if(SHM_WITH_MPI)
  target_link_libraries(shm_dist PRIVATE MPI::MPI_CXX)
  # Only the C API is used; skipping the deprecated C++ bindings keeps their warnings out.
  target_compile_definitions(shm_dist PRIVATE SHM_WITH_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
