# Run by CTest: one tiny shm_cosim sweep in one process and on two MPI ranks; the two must write
# the same summary.json, episodes.csv and tables.md, and a crack map for every cell.
# Inputs: -DCOSIM=path -DMPIEXEC=path -DOUT=scratch dir.
file(REMOVE_RECURSE ${OUT})
# 4 cells on 2 ranks, each rank with its own embedded SUMO (low density, 0 or 2 cars kept on the
# deck); 3 cracks and 2 episodes a cell keep it to seconds.
set(SWEEP --quiet --density low --cars 0,2 --false-cracks 0,1 --cracks 3 --episodes 2 --seed 4)
execute_process(COMMAND ${COSIM} ${SWEEP} --out ${OUT}/single RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "single-process sweep failed (${rc})")
endif()
execute_process(COMMAND ${MPIEXEC} -np 2 --allow-run-as-root --oversubscribe ${COSIM} ${SWEEP} --out ${OUT}/ranks
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "2-rank sweep failed (${rc})")
endif()
foreach(f summary.json episodes.csv tables.md)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/single/${f} ${OUT}/ranks/${f} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${f} of the 2-rank sweep differs from the single-process one (${OUT})")
  endif()
endforeach()
file(GLOB single_maps ${OUT}/single/*/crack_map/crack_map.png)
file(GLOB rank_maps ${OUT}/ranks/*/crack_map/crack_map.png)
list(LENGTH single_maps n_single)
list(LENGTH rank_maps n_ranks)
if(NOT n_single EQUAL 4 OR NOT n_ranks EQUAL 4)
  message(FATAL_ERROR "crack maps: ${n_single} single-process, ${n_ranks} on 2 ranks (4 cells)")
endif()
file(REMOVE_RECURSE ${OUT})
