find_package(Catch2 2 REQUIRED)

add_library(catch_mpi_main OBJECT catch_mpi_main.cpp)
target_link_libraries(catch_mpi_main PUBLIC Catch2::Catch2 MPI::MPI_CXX wetdem_flags)

file(GLOB test_sources CONFIGURE_DEPENDS */*.cpp)
add_executable(unit_tests ${test_sources})
target_link_libraries(unit_tests PRIVATE catch_mpi_main wetdem_drivers)
target_compile_definitions(unit_tests PRIVATE WETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WETDEM_EXECUTABLE="$<TARGET_FILE:wetdem>")
add_dependencies(unit_tests wetdem)

# Tests without the [mpi] tag run once, on one rank; [mpi] tests run on 1, 2, 3 and 4 ranks.
set(_mpirun ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
add_test(NAME serial COMMAND ${_mpirun} 1 $<TARGET_FILE:unit_tests> "~[mpi]~[.]")
foreach(np 1 2 3 4)
  add_test(NAME mpi_np${np} COMMAND ${_mpirun} ${np} --oversubscribe $<TARGET_FILE:unit_tests> "[mpi]~[.]")
endforeach()
# Self-test of the runner: a CHECK failing on rank 1 only must fail the whole run.
add_test(NAME runner_detects_failure_on_one_rank
         COMMAND ${_mpirun} 2 --oversubscribe $<TARGET_FILE:unit_tests> "[fail_rank1]")
set_tests_properties(runner_detects_failure_on_one_rank PROPERTIES
                     PASS_REGULAR_EXPRESSION "\\[catch-mpi\\] FAILED on 1 of 2 ranks")

set(_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
             OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1)
get_property(_all_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_all_tests} PROPERTIES ENVIRONMENT "${_mpi_env}" TIMEOUT 300)
