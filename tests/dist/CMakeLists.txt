shm_add_test(test_dist SOURCES test_communicator.cpp test_training_group.cpp DEPS shm::dist shm::rl)

# Multi-process cases under the MPI launcher (as root OpenMPI needs --allow-run-as-root, and
# --oversubscribe lets 2 ranks share a busy 2-core machine).
if(SHM_WITH_MPI)
  add_executable(mpi_train_sync mpi_train_sync.cpp)
  target_link_libraries(mpi_train_sync PRIVATE shm::dist shm::rl)
  shm_set_warnings(mpi_train_sync)
  foreach(n 1 2)
    add_test(NAME dist:mpi_train_sync_np${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} --allow-run-as-root --oversubscribe
                     $<TARGET_FILE:mpi_train_sync> ${CMAKE_CURRENT_BINARY_DIR}/train_sync_np${n})
  endforeach()
  set_tests_properties(dist:mpi_train_sync_np1 dist:mpi_train_sync_np2 PROPERTIES TIMEOUT 600 LABELS mpi)
  if(SHM_WITH_SUMO)  # the sweep runs shm_cosim
    add_test(NAME dist:mpi_sweep_np2
             COMMAND ${CMAKE_COMMAND} -DCOSIM=$<TARGET_FILE:shm_cosim> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_np2 -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.cmake)
    set_tests_properties(dist:mpi_sweep_np2 PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 600 LABELS mpi)
  endif()
endif()
