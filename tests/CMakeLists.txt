find_package(Catch2 2 REQUIRED)

add_library(catch_mpi_main OBJECT catch_mpi_main.cpp)
target_link_libraries(catch_mpi_main PUBLIC Catch2::Catch2 MPI::MPI_CXX wetdem_flags)

file(GLOB test_sources CONFIGURE_DEPENDS */*.cpp)
add_executable(unit_tests ${test_sources})
target_link_libraries(unit_tests PRIVATE catch_mpi_main wetdem_drivers)
target_compile_definitions(unit_tests PRIVATE WETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           WETDEM_EXECUTABLE="$<TARGET_FILE:wetdem>")
add_dependencies(unit_tests wetdem)
if(WETDEM_PCH)  # about 1 s of every test file's compile time (see WETDEM_PCH at the top)
  target_precompile_headers(unit_tests PRIVATE <catch2/catch.hpp>)
endif()

# Tests without the [mpi] tag run once, on one rank; [mpi] tests run on 1, 2, 3 and 4 ranks.
set(_mpirun ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG})
add_test(NAME serial COMMAND ${_mpirun} 1 $<TARGET_FILE:unit_tests> "~[mpi]~[.]")
foreach(np 1 2 3 4)
  add_test(NAME mpi_np${np} COMMAND ${_mpirun} ${np} --oversubscribe $<TARGET_FILE:unit_tests> "[mpi]~[.]")
  set_tests_properties(mpi_np${np} PROPERTIES PROCESSORS ${np})
endforeach()
# Self-test of the runner: a CHECK failing on rank 1 only must fail the whole run.
add_test(NAME runner_detects_failure_on_one_rank
         COMMAND ${_mpirun} 2 --oversubscribe $<TARGET_FILE:unit_tests> "[fail_rank1]")
set_tests_properties(runner_detects_failure_on_one_rank PROPERTIES PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "\\[catch-mpi\\] FAILED on 1 of 2 ranks")

# OMPI_MCA_hwloc_base_binding_policy=none in every entry's environment: Open MPI binds a 1-rank
# run to core 0, so two 1-rank entries side by side (ctest --parallel) would share that core
# while the other idles (measured: two sanitized 1-rank sets took 145 and 168 s side by side
# with 68 and 88 s of CPU).
set(_mpi_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
             OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
             OMPI_MCA_hwloc_base_binding_policy=none)
get_property(_all_tests DIRECTORY PROPERTY TESTS)
# 600 s: the oversubscribed 3- and 4-rank entries took 260-280 s on a 2-core machine at load 10
# (about a minute when idle); a deadlock still fails instead of hanging.
set_tests_properties(${_all_tests} PROPERTIES ENVIRONMENT "${_mpi_env}" TIMEOUT 600)

# ==============================================================================================
# BEGIN tests/cli: the real executable under mpiexec (decomposition invariance, error messages)
# ==============================================================================================
# Invariance (issue #7): the drum cases of tests/cli/ start from a spun-up bed
# (tests/data/drum_spun.csv). A fixture runs each case on 1 rank; every other entry runs it on
# N ranks and requires final.csv to be byte for byte the 1-rank one (tests/cli/compare_runs.sh).
#   ctest -R invariance --output-on-failure --timing
set(WETDEM_INVARIANCE_STEPS 10000 CACHE STRING
    "time steps (dt = 2.5e-6 s) of the invariance runs of tests/cli/; must be even")
math(EXPR _cli_end_us "${WETDEM_INVARIANCE_STEPS} * 5 / 2")        # steps x 2.5 us
math(EXPR _cli_rebalance_step "${WETDEM_INVARIANCE_STEPS} / 2")    # forced re-balance half way
set(_cli_dir ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(_cli_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
             OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
             OMPI_MCA_hwloc_base_binding_policy=none)
set(_cli_tests)

foreach(_case drum_spun drum_spun_wet)
  set(_out ${CMAKE_BINARY_DIR}/invariance/${_case})
  set(_run ${_cli_dir}/compare_runs.sh --mpiexec ${MPIEXEC_EXECUTABLE} --wetdem $<TARGET_FILE:wetdem>
           --case ${_cli_dir}/${_case}.toml)
  if(_case MATCHES "_wet$")
    list(APPEND _run --max-liquid-drift 1e-12)
  endif()
  set(_time -- --end-time ${_cli_end_us}e-6)

  add_test(NAME invariance_${_case}_np1 COMMAND ${_run} --np 1 --out ${_out}/np1 ${_time})
  set_tests_properties(invariance_${_case}_np1 PROPERTIES FIXTURES_SETUP invariance_${_case} PROCESSORS 1)
  list(APPEND _cli_tests invariance_${_case}_np1)

  foreach(_np 2 3 4)
    add_test(NAME invariance_${_case}_np${_np}
             COMMAND ${_run} --np ${_np} --out ${_out}/np${_np} --ref ${_out}/np1 ${_time})
    set_tests_properties(invariance_${_case}_np${_np} PROPERTIES
                         FIXTURES_REQUIRED invariance_${_case} PROCESSORS ${_np})
    list(APPEND _cli_tests invariance_${_case}_np${_np})
  endforeach()

  add_test(NAME invariance_${_case}_np3_rebalance
           COMMAND ${_run} --np 3 --out ${_out}/np3_rebalance --ref ${_out}/np1 ${_time}
                   --set parallel.force_rebalance_step=${_cli_rebalance_step})
  set_tests_properties(invariance_${_case}_np3_rebalance PROPERTIES
                       FIXTURES_REQUIRED invariance_${_case} PROCESSORS 3)
  list(APPEND _cli_tests invariance_${_case}_np3_rebalance)
endforeach()
# A polydisperse wet drum from its lattice (issue #16, tests/cli/drum_poly_wet.toml): the radii
# are keyed by (seed, id) like the jitter, so every rank count inserts the same beads. It runs to
# the case's own end time (settling, bridges at every contact, rotation), on 1, 2 and 3 ranks.
# invariance_<name>_np1 (the fixture) and _np<N> for every N of RANKS: tests/cli/<CASE>.toml
# (default: <name>) to its own end time with the SET overrides (key=value), final.csv of N ranks
# byte for byte that of one, liquid drift below 1e-12; with REBALANCE <step>, also
# invariance_<name>_np3_rebalance, on 3 ranks with a forced re-balance at that step. MIN_SUMMARY
# key=value: each run's summary.json has at least that value (compare_runs.sh --min-summary).
function(_invariance_wet_case name)
  cmake_parse_arguments(_arg "" "CASE;REBALANCE" "RANKS;SET;MIN_SUMMARY" ${ARGN})
  if(NOT _arg_CASE)
    set(_arg_CASE ${name})
  endif()
  set(_sets)
  if(_arg_SET)
    set(_sets --)
    foreach(_s ${_arg_SET})
      list(APPEND _sets --set ${_s})
    endforeach()
  endif()
  set(_out ${CMAKE_BINARY_DIR}/invariance/${name})
  set(_run ${_cli_dir}/compare_runs.sh --mpiexec ${MPIEXEC_EXECUTABLE} --wetdem $<TARGET_FILE:wetdem>
           --case ${_cli_dir}/${_arg_CASE}.toml --max-liquid-drift 1e-12)
  foreach(_m ${_arg_MIN_SUMMARY})
    list(APPEND _run --min-summary ${_m})
  endforeach()
  add_test(NAME invariance_${name}_np1 COMMAND ${_run} --np 1 --out ${_out}/np1 ${_sets})
  set_tests_properties(invariance_${name}_np1 PROPERTIES FIXTURES_SETUP invariance_${name} PROCESSORS 1)
  set(_added invariance_${name}_np1)
  foreach(_np ${_arg_RANKS})
    add_test(NAME invariance_${name}_np${_np} COMMAND ${_run} --np ${_np} --out ${_out}/np${_np} --ref ${_out}/np1 ${_sets})
    set_tests_properties(invariance_${name}_np${_np} PROPERTIES FIXTURES_REQUIRED invariance_${name} PROCESSORS ${_np})
    list(APPEND _added invariance_${name}_np${_np})
  endforeach()
  if(_arg_REBALANCE)
    if(NOT _sets)
      set(_sets --)
    endif()
    add_test(NAME invariance_${name}_np3_rebalance
             COMMAND ${_run} --np 3 --out ${_out}/np3_rebalance --ref ${_out}/np1 ${_sets}
                     --set parallel.force_rebalance_step=${_arg_REBALANCE})
    set_tests_properties(invariance_${name}_np3_rebalance PROPERTIES FIXTURES_REQUIRED invariance_${name} PROCESSORS 3)
    list(APPEND _added invariance_${name}_np3_rebalance)
  endif()
  set(_cli_tests ${_cli_tests} ${_added} PARENT_SCOPE)
endfunction()
_invariance_wet_case(drum_poly_wet RANKS 2 3)
# The same drum with the viscous bridge force on (issue #16 item 3, physics/viscous_bridge.hpp:
# eta = 0.01 Pa s, ten times water, cut-off 1 um), on 1, 2 and 3 ranks: the force reads the ghosts'
# velocities, so it must give the same bits on every decomposition.
_invariance_wet_case(drum_poly_wet_viscous CASE drum_poly_wet RANKS 2 3
                     SET liquid.viscosity=0.01 liquid.viscous_min_separation=1e-6)
# A two-species polydisperse wet drum (issue #16 item 2, tests/cli/drum_species_wet.toml): wet
# log-normal glass and dry steel beads of another size, species and radii keyed by (seed, id);
# 10 000 steps (falling, bridges forming between glass beads, the drum starting to turn) on 1, 2,
# 3 and 4 ranks, and on 3 with a forced re-balance half way; liquid drift below 1e-12.
_invariance_wet_case(drum_species_wet RANKS 2 3 4 REBALANCE 5000)
# Mesh walls (issue #17, tests/cli/drum_spun_mesh_wet.toml): the wet spun-up drum inside the STL
# drum (drivers/cases/drum.stl) instead of the analytic walls, 2000 steps turning at 25 RPM, on
# 1, 2, 3 and 4 ranks and on 3 with a forced re-balance half way (mesh contact histories
# migrate with their particles); final.csv the same bytes, liquid drift below 1e-12.
_invariance_wet_case(drum_spun_mesh_wet RANKS 2 3 4 REBALANCE 1000)
# The same with wall bridges on the mesh (mesh[0].bridges = true, physics/mesh_wall_bridges.hpp):
# beads touching the shell or the plates with film to spare form bridges with them, which hold
# while they slide and part; the bridges' liquid migrates with the mesh slots. At least 20 of
# them at the end (50 in this run: at the start most beads give all their film to the bridges
# of their touching neighbours, so their wall contacts stay dry), the same bits on 1 and 4 ranks
# and on 3 with a forced re-balance half way.
_invariance_wet_case(drum_spun_mesh_bridges CASE drum_spun_mesh_wet RANKS 4 REBALANCE 1000
                     SET mesh.0.bridges=true MIN_SUMMARY wall_bridges=20)
# The example of issue #17 item 5 (drivers/cases/drum_lifters.toml: the wet drum with 6 lifters,
# one STL file) from its lattice, turning from the start: 400 steps on 1 and 4 ranks.
_invariance_wet_case(drum_lifters CASE ../../drivers/cases/drum_lifters RANKS 4
                     SET time.end_time=0.001 drum.settle_time=0 mesh.0.start_time=0 output.snapshot_interval=0)
# The committed STL files are what scripts/make_drum_stl writes.
add_test(NAME drum_stl_files_generated
         COMMAND sh -c "${PROJECT_SOURCE_DIR}/scripts/make_drum_stl ${CMAKE_BINARY_DIR}/drum.stl && cmp ${CMAKE_BINARY_DIR}/drum.stl ${PROJECT_SOURCE_DIR}/drivers/cases/drum.stl && ${PROJECT_SOURCE_DIR}/scripts/make_drum_stl ${CMAKE_BINARY_DIR}/drum_lifters.stl --lifters 6 && cmp ${CMAKE_BINARY_DIR}/drum_lifters.stl ${PROJECT_SOURCE_DIR}/drivers/cases/drum_lifters.stl")
# The axially periodic wet drum of MercuryDPM's RotatingDrumWet demo (issue #16 item 4,
# drivers/cases/drum_periodic_wet.toml: 319 beads, no end plates, particles and bridges wrap
# across y = +-width/2): 1 s (14 000 steps; settling, bridges at every contact, the first half
# second of rotation) on 1, 2 and 3 ranks and on 3 with a forced re-balance half way.
set(_out ${CMAKE_BINARY_DIR}/invariance/drum_periodic_wet)
set(_run ${_cli_dir}/compare_runs.sh --mpiexec ${MPIEXEC_EXECUTABLE} --wetdem $<TARGET_FILE:wetdem>
         --case ${PROJECT_SOURCE_DIR}/drivers/cases/drum_periodic_wet.toml --max-liquid-drift 1e-12)
set(_time -- --end-time 1.0 --set output.snapshot_interval=0)
add_test(NAME invariance_drum_periodic_wet_np1 COMMAND ${_run} --np 1 --out ${_out}/np1 ${_time})
set_tests_properties(invariance_drum_periodic_wet_np1 PROPERTIES FIXTURES_SETUP invariance_drum_periodic_wet PROCESSORS 1)
list(APPEND _cli_tests invariance_drum_periodic_wet_np1)
foreach(_np 2 3)
  add_test(NAME invariance_drum_periodic_wet_np${_np} COMMAND ${_run} --np ${_np} --out ${_out}/np${_np} --ref ${_out}/np1 ${_time})
  set_tests_properties(invariance_drum_periodic_wet_np${_np} PROPERTIES
                       FIXTURES_REQUIRED invariance_drum_periodic_wet PROCESSORS ${_np})
  list(APPEND _cli_tests invariance_drum_periodic_wet_np${_np})
endforeach()
add_test(NAME invariance_drum_periodic_wet_np3_rebalance
         COMMAND ${_run} --np 3 --out ${_out}/np3_rebalance --ref ${_out}/np1 ${_time} --set parallel.force_rebalance_step=7000)
set_tests_properties(invariance_drum_periodic_wet_np3_rebalance PROPERTIES
                     FIXTURES_REQUIRED invariance_drum_periodic_wet PROCESSORS 3)
list(APPEND _cli_tests invariance_drum_periodic_wet_np3_rebalance)
set_tests_properties(${_cli_tests} PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 600)

# Command-line errors: a non-zero exit code and exactly one "wetdem: error: ..." line on stderr
# (printed by one rank only) that names the culprit (tests/cli/expect_error.sh). Each takes seconds.
set(_cli_wetdem2 ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:wetdem>)
set(_cli_case ${_cli_dir}/drum_spun.toml)
set(_cli_error_out ${CMAKE_BINARY_DIR}/cli_errors)
function(_cli_error_test name expected)
  add_test(NAME cli_error_${name} COMMAND ${_cli_dir}/expect_error.sh "${expected}" -- ${ARGN})
  set_tests_properties(cli_error_${name} PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 60 PROCESSORS 2
                       PASS_REGULAR_EXPRESSION "expect_error.sh: OK: wetdem: error: ")
endfunction()
_cli_error_test(unknown_key "drum.rmp"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/unknown_key --set drum.rmp=3)
_cli_error_test(wrong_type "drum.rpm"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/wrong_type --set drum.rpm=fast)
# [[species]] and [[pair]] tables (issue #16 item 6): the key named as species[k].key / pair[k].key
set(_cli_species_case ${_cli_dir}/drum_species_wet.toml)
_cli_error_test(species_unknown_key "species[1].densty"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_unknown_key --set species.steel.densty=3)
_cli_error_test(species_negative_density "species[1].density"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_negative_density --set species.1.density=-1)
_cli_error_test(species_wrong_type "species[0].contact_angle"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_wrong_type --set species.glass.contact_angle=wet)
_cli_error_test(species_fractions "species[k].fraction"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_fractions --set species.glass.fraction=0.7)
_cli_error_test(species_dry_film "species[1].initial_film_fraction"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_dry_film
                --set species.steel.initial_film_fraction=0.01)
_cli_error_test(species_radius_law "species[0].radius_max"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_radius_law --set species.0.radius_max=0.9e-3)
_cli_error_test(species_no_such "no [[species]] table 'brass'"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/species_no_such --set species.brass.density=8000)
_cli_error_test(pair_unknown_species "pair[0].species"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_unknown_species
                "--set=pair.0.species=[\"glass\", \"brass\"]")
_cli_error_test(pair_wrong_law "pair[0].stiffness"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_wrong_law --set pair.0.stiffness=1e4)
_cli_error_test(pair_restitution "pair[0].restitution"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_restitution --set pair.0.restitution=1.5)
# a [[pair]] stiffness too high for the time step (drivers/species_model.cpp), named like the keys
_cli_error_test(pair_youngs_modulus_dt "'pair[0].effective_youngs_modulus' = 1e+09 Pa makes the contact time"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_youngs_modulus_dt
                --set pair.0.effective_youngs_modulus=1e9)
_cli_error_test(pair_shear_modulus_dt "'pair[0].effective_shear_modulus' = 1e+09 Pa makes the contact time"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_shear_modulus_dt
                --set pair.0.effective_shear_modulus=1e9)
_cli_error_test(pair_stiffness_dt "'pair[0].stiffness' = 1e+09 N/m makes the contact time"
                ${_cli_wetdem2} ${_cli_species_case} --out ${_cli_error_out}/pair_stiffness_dt
                --set contact.model=linear --set particle.stiffness=1e4 --set pair.0.stiffness=1e9)
# summary.json records the species (name, particles, material, wettability) and the viscous
# force's eta and s_min (issue #16), on a two-species viscous run of 100 steps and a one-species one
add_test(NAME summary_species
         COMMAND /usr/bin/python3 ${_cli_dir}/summary_species.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --wetdem $<TARGET_FILE:wetdem> --source ${PROJECT_SOURCE_DIR} --out ${CMAKE_BINARY_DIR}/summary_species)
set_tests_properties(summary_species PROPERTIES ENVIRONMENT "${_cli_env}" TIMEOUT 120 PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "summary_species.py: OK")
_cli_error_test(negative_radius "particle.radius"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/negative_radius --set particle.radius=-1)
_cli_error_test(bad_rolling_model "wall.rolling_model"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/bad_rolling_model --set wall.rolling_model=cdt)
_cli_error_test(dt_too_large "Rayleigh"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/dt_too_large --set time.dt=1e-4)
_cli_error_test(particle_outside "particle 7 "
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/particle_outside
                --set init.csv_file=outside_particle.csv)
_cli_error_test(missing_case_file "no_such_case.toml"
                ${_cli_wetdem2} ${_cli_dir}/no_such_case.toml --out ${_cli_error_out}/missing_case_file)
_cli_error_test(output_dir "/proc/forbidden/x"
                ${_cli_wetdem2} ${_cli_case} --out /proc/forbidden/x)
# the radius distribution keys (issue #16), on the lattice drums of tests/cli/
set(_cli_lattice_case ${_cli_dir}/drum_tiny.toml)
_cli_error_test(radius_min_missing "'init.radius_min'"
                ${_cli_wetdem2} ${_cli_lattice_case} --out ${_cli_error_out}/radius_min_missing
                --set init.radius_distribution=normal --set init.radius_std=1e-4 --set init.radius_max=1.5e-3)
_cli_error_test(radius_fractions_length "'init.radius_fractions'"
                ${_cli_wetdem2} ${_cli_lattice_case} --out ${_cli_error_out}/radius_fractions_length
                --set init.radius_distribution=discrete --set "init.radii=[1e-3, 1.25e-3]" --set "init.radius_fractions=[1]")
_cli_error_test(radius_key_of_other_law "'init.radius_std' is given"
                ${_cli_wetdem2} ${_cli_dir}/drum_poly_wet.toml --out ${_cli_error_out}/radius_key_of_other_law
                --set init.radius_std=1e-4)
_cli_error_test(radius_distribution_with_csv "'init.radius_distribution'"
                ${_cli_wetdem2} ${_cli_case} --out ${_cli_error_out}/radius_distribution_with_csv
                --set init.radius_distribution=uniform)
# the axially periodic drum (issue #16 item 4), on its case
set(_cli_periodic_case ${PROJECT_SOURCE_DIR}/drivers/cases/drum_periodic_wet.toml)
_cli_error_test(periodic_axis_type "'drum.periodic_axis' must be true or false"
                ${_cli_wetdem2} ${_cli_periodic_case} --out ${_cli_error_out}/periodic_axis_type --set drum.periodic_axis=1)
_cli_error_test(periodic_axis_too_narrow "drum.width = 0.0099 m, the period of drum.periodic_axis = true, is too short"
                ${_cli_wetdem2} ${_cli_periodic_case} --out ${_cli_error_out}/periodic_axis_too_narrow
                --set drum.width=0.0099 --set init.count=100)
# the viscous bridge force (issue #16 item 3), on the polydisperse wet drum
set(_cli_poly_case ${_cli_dir}/drum_poly_wet.toml)
_cli_error_test(viscosity_negative "'liquid.viscosity' must be >= 0 (got -0.01)"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscosity_negative --set liquid.viscosity=-0.01)
_cli_error_test(viscosity_type "'liquid.viscosity' must be a number"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscosity_type --set liquid.viscosity=thick)
_cli_error_test(viscosity_without_cut_off "needs 'liquid.viscous_min_separation' > 0"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscosity_without_cut_off --set liquid.viscosity=0.01)
_cli_error_test(viscous_cut_off_zero "'liquid.viscous_min_separation' must be > 0 (got 0)"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscous_cut_off_zero
                --set liquid.viscosity=0.01 --set liquid.viscous_min_separation=0)
_cli_error_test(viscous_cut_off_type "'liquid.viscous_min_separation' must be a number"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscous_cut_off_type
                --set liquid.viscosity=0.01 --set "liquid.viscous_min_separation=[1e-6]")
_cli_error_test(viscous_dt_too_large "x the viscous time"
                ${_cli_wetdem2} ${_cli_poly_case} --out ${_cli_error_out}/viscous_dt_too_large
                --set liquid.viscosity=10 --set liquid.viscous_min_separation=1e-7)
# Mesh walls (issue #17): bad [[mesh]] tables and files, and particles inserted into a mesh.
set(_cli_mesh_case ${_cli_dir}/drum_spun_mesh_wet.toml)
set(_cli_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
_cli_error_test(mesh_missing_file "'mesh[0].file'"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_missing_file --set mesh.0.file=no_such.stl)
_cli_error_test(mesh_unreadable_file "cannot read it: it is a directory"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_unreadable_file --set mesh.0.file=${_cli_data})
_cli_error_test(mesh_binary_size "a binary STL of 3 triangles has 234 bytes, this file 184"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_binary_size --set mesh.0.file=${_cli_data}/mesh_bad_size.stl)
_cli_error_test(mesh_nan "mesh_nan.stl"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_nan --set mesh.0.file=${_cli_data}/mesh_nan.stl)
_cli_error_test(mesh_degenerate "2 of 102 triangles (1.96 %) are degenerate"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_degenerate --set mesh.0.file=${_cli_data}/mesh_degenerate.stl)
_cli_error_test(mesh_unknown_motion "'mesh[0].motion' must be one of \"fixed\", \"rotate\", \"translate\""
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_unknown_motion --set mesh.0.motion=wobble)
_cli_error_test(mesh_unknown_key "mesh[0].frictoin"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_unknown_key --set mesh.0.frictoin=0.3)
_cli_error_test(mesh_wrong_type "'mesh[0].rpm' must be a number"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_wrong_type --set mesh.0.rpm=fast)
_cli_error_test(mesh_bridges "'mesh[0].bridges' = true needs liquid.enabled = true"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_bridges --set mesh.0.bridges=true
                --set liquid.enabled=false)
_cli_error_test(mesh_overlap "starts overlapping the mesh wall mesh[0]"
                ${_cli_wetdem2} ${_cli_mesh_case} --out ${_cli_error_out}/mesh_overlap --set mesh.0.offset=[0.0,0.0,0.01])
# ==============================================================================================
# END tests/cli
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #4: snapshots, XDMF and checkpoint/restart of the real executable (tests/cli/restart_*.sh)
# ==============================================================================================
#   ctest -R "^io4_" --output-on-failure
set(_io4_dir ${CMAKE_CURRENT_SOURCE_DIR}/cli)
set(_io4_out ${CMAKE_BINARY_DIR}/io4)
set(_io4_env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
             OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
             OMPI_MCA_hwloc_base_binding_policy=none)
set(_io4_tools --mpiexec ${MPIEXEC_EXECUTABLE} --wetdem $<TARGET_FILE:wetdem>)
set(_io4_wet_case ${_io4_dir}/drum_spun_wet.toml)
set(_io4_tests)

# Exact restart: 200 + 200 steps of the wet spun-up drum, straight vs. checkpoint + --restart;
# final.csv and the final checkpoints' data must be identical (same and different rank counts).
foreach(_pair "1;1" "2;2" "2;3")
  list(GET _pair 0 _np)
  list(GET _pair 1 _np2)
  add_test(NAME io4_restart_exact_np${_np}_to_np${_np2}
           COMMAND ${_io4_dir}/restart_exact.sh ${_io4_tools} --case ${_io4_wet_case} --steps 400 --dt 2.5e-6
                   --np ${_np} --np-restart ${_np2} --max-liquid-drift 1e-12 --out ${_io4_out}/exact_${_np}_${_np2}
                   -- --set observables.map_interval=1e-4 --set time.output_interval=1e-4)
  set_tests_properties(io4_restart_exact_np${_np}_to_np${_np2} PROPERTIES PROCESSORS ${_np2}
                       PASS_REGULAR_EXPRESSION "restart_exact.sh: OK")
  list(APPEND _io4_tests io4_restart_exact_np${_np}_to_np${_np2})
endforeach()

# The same for the polydisperse wet drum from its lattice (issue #16): the restart rebuilds the
# grid of the largest radius; 15 000 + 15 000 steps (bridges are forming), 2 -> 3 ranks.
add_test(NAME io4_restart_exact_poly_np2_to_np3
         COMMAND ${_io4_dir}/restart_exact.sh ${_io4_tools} --case ${_io4_dir}/drum_poly_wet.toml --steps 30000 --dt 2.5e-6
                 --np 2 --np-restart 3 --max-liquid-drift 1e-12 --out ${_io4_out}/exact_poly_2_3)
set_tests_properties(io4_restart_exact_poly_np2_to_np3 PROPERTIES PROCESSORS 3 PASS_REGULAR_EXPRESSION "restart_exact.sh: OK")
list(APPEND _io4_tests io4_restart_exact_poly_np2_to_np3)

# The same across the seam of the axially periodic wet drum (issue #16 item 4): 4000 + 4000
# steps of drivers/cases/drum_periodic_wet.toml (beads falling and crossing y = +-width/2,
# bridges forming across it), 2 -> 3 ranks.
add_test(NAME io4_restart_exact_periodic_np2_to_np3
         COMMAND ${_io4_dir}/restart_exact.sh ${_io4_tools} --case ${PROJECT_SOURCE_DIR}/drivers/cases/drum_periodic_wet.toml
                 --steps 8000 --dt 7.142857142857143e-5 --np 2 --np-restart 3 --max-liquid-drift 1e-12
                 --out ${_io4_out}/exact_periodic_2_3 -- --set output.snapshot_interval=0.1)
set_tests_properties(io4_restart_exact_periodic_np2_to_np3 PROPERTIES PROCESSORS 3 PASS_REGULAR_EXPRESSION "restart_exact.sh: OK")
list(APPEND _io4_tests io4_restart_exact_periodic_np2_to_np3)

# The same with two species (issue #16 item 2): the species column travels through the
# checkpoint; 5000 + 5000 steps of tests/cli/drum_species_wet.toml, 2 -> 3 ranks.
add_test(NAME io4_restart_exact_species_np2_to_np3
         COMMAND ${_io4_dir}/restart_exact.sh ${_io4_tools} --case ${_io4_dir}/drum_species_wet.toml --steps 10000 --dt 2.5e-6
                 --np 2 --np-restart 3 --max-liquid-drift 1e-12 --out ${_io4_out}/exact_species_2_3)
set_tests_properties(io4_restart_exact_species_np2_to_np3 PROPERTIES PROCESSORS 3 PASS_REGULAR_EXPRESSION "restart_exact.sh: OK")
list(APPEND _io4_tests io4_restart_exact_species_np2_to_np3)

# The same with mesh walls (issue #17): the mesh contact histories travel in the checkpoint
# (/mesh_contacts) and are compared too; 200 + 200 steps of tests/cli/drum_spun_mesh_wet.toml,
# 2 -> 3 ranks with wall bridges on the mesh (their liquid is in the slots) and 3 -> 1 without.
foreach(_pair "2;3;true" "3;1;false")
  list(GET _pair 0 _np)
  list(GET _pair 1 _np2)
  list(GET _pair 2 _bridges)
  add_test(NAME io4_restart_exact_mesh_np${_np}_to_np${_np2}
           COMMAND ${_io4_dir}/restart_exact.sh ${_io4_tools} --case ${_io4_dir}/drum_spun_mesh_wet.toml --steps 400 --dt 2.5e-6
                   --np ${_np} --np-restart ${_np2} --max-liquid-drift 1e-12 --out ${_io4_out}/exact_mesh_${_np}_${_np2}
                   -- --set mesh.0.bridges=${_bridges})
  set_tests_properties(io4_restart_exact_mesh_np${_np}_to_np${_np2} PROPERTIES PROCESSORS 3
                       PASS_REGULAR_EXPRESSION "restart_exact.sh: OK")
  list(APPEND _io4_tests io4_restart_exact_mesh_np${_np}_to_np${_np2})
endforeach()

# A signal to mpiexec mid-run leaves a checkpoint from which the run finishes.
foreach(_sig TERM USR1)
  add_test(NAME io4_restart_after_sig${_sig}
           COMMAND ${_io4_dir}/restart_sigterm.sh ${_io4_tools} --case ${_io4_wet_case} --dt 2.5e-6 --np 2
                   --signal ${_sig} --out ${_io4_out}/sig${_sig})
  set_tests_properties(io4_restart_after_sig${_sig} PROPERTIES PROCESSORS 2 PASS_REGULAR_EXPRESSION "restart_sigterm.sh: OK")
  list(APPEND _io4_tests io4_restart_after_sig${_sig})
endforeach()

# The XDMF series, written on 3 ranks and continued on 2 after a restart, read by meshio.
add_test(NAME io4_snapshots_meshio
         COMMAND ${_io4_dir}/restart_snapshots_meshio.sh ${_io4_tools} --case ${_io4_wet_case} --dt 2.5e-6
                 --np 3 --np-restart 2 --out ${_io4_out}/meshio)
set_tests_properties(io4_snapshots_meshio PROPERTIES PROCESSORS 3 PASS_REGULAR_EXPRESSION "restart_snapshots_meshio.sh: OK")
list(APPEND _io4_tests io4_snapshots_meshio)

# Bad input to --restart: one "wetdem: error: ..." line, a non-zero exit, on every rank count.
add_test(NAME io4_restart_bad_files
         COMMAND ${_io4_dir}/restart_make_bad_files.sh ${_io4_tools} --case ${_io4_dir}/drum_spun.toml
                 --out ${_io4_out}/bad)
set_tests_properties(io4_restart_bad_files PROPERTIES FIXTURES_SETUP io4_bad_files PROCESSORS 2)
list(APPEND _io4_tests io4_restart_bad_files)
# _lock_output_dir(TEST ARGS...): refused runs that share an --out directory (they are refused
# before writing, but a run takes that directory's lock first) never run at the same time under
# ctest --parallel: the directory is the test's RESOURCE_LOCK.
function(_lock_output_dir test)
  list(FIND ARGN --out _at)
  if(_at GREATER_EQUAL 0)
    math(EXPR _at "${_at} + 1")
    list(GET ARGN ${_at} _dir)
    set_tests_properties(${test} PROPERTIES RESOURCE_LOCK "${_dir}")
  endif()
endfunction()
function(_io4_error_test name np expected)
  add_test(NAME io4_restart_error_${name}_np${np}
           COMMAND ${_io4_dir}/expect_error.sh "${expected}" -- ${MPIEXEC_EXECUTABLE} -n ${np} --oversubscribe
                   $<TARGET_FILE:wetdem> ${ARGN})
  set_tests_properties(io4_restart_error_${name}_np${np} PROPERTIES FIXTURES_REQUIRED io4_bad_files PROCESSORS ${np}
                       PASS_REGULAR_EXPRESSION "expect_error.sh: OK: wetdem: error: ")
  _lock_output_dir(io4_restart_error_${name}_np${np} ${ARGN})
  set(_io4_tests ${_io4_tests} io4_restart_error_${name}_np${np} PARENT_SCOPE)
endfunction()
foreach(_np 1 2 3)
  _io4_error_test(truncated ${_np} "truncated or damaged" --restart ${_io4_out}/bad/truncated.h5 --out ${_io4_out}/bad/o)
  _io4_error_test(foreign ${_np} "not one written by wetdem" --restart ${_io4_out}/bad/foreign.h5 --out ${_io4_out}/bad/o)
endforeach()
_io4_error_test(version 2 "format version 99" --restart ${_io4_out}/bad/version.h5 --out ${_io4_out}/bad/o)
_io4_error_test(not_hdf5 2 "not an HDF5 file" --restart ${_io4_out}/bad/notes.h5 --out ${_io4_out}/bad/o)
_io4_error_test(snapshot 2 "not a checkpoint" --restart ${_io4_out}/bad/snapshot.h5 --out ${_io4_out}/bad/o)
_io4_error_test(output_dir 3 "/proc/forbidden/x" --restart ${_io4_out}/bad/good.h5 --out /proc/forbidden/x)
_io4_error_test(case_too 2 "give no case file" ${_io4_dir}/drum_spun.toml --restart ${_io4_out}/bad/good.h5
                --out ${_io4_out}/bad/o)
_io4_error_test(end_before 2 "lies before the checkpoint" --restart ${_io4_out}/bad/good.h5 --end-time 1e-5
                --out ${_io4_out}/bad/o)
# --profile on 2 ranks also gives the least and the most time a rank spent per phase (issue #15).
add_test(NAME io4_profile_spread
         COMMAND ${_io4_dir}/profile_spread.sh ${_io4_tools} --case ${_io4_dir}/drum_spun_wet.toml
                 --out ${_io4_out}/profile_spread)
set_tests_properties(io4_profile_spread PROPERTIES PROCESSORS 2 PASS_REGULAR_EXPRESSION "profile_spread.sh: OK")
list(APPEND _io4_tests io4_profile_spread)
# Provenance (issue #12): --version, and the commit in summary.json, snapshots and checkpoints.
add_test(NAME io4_provenance
         COMMAND ${_io4_dir}/provenance.sh ${_io4_tools} --case ${_io4_dir}/drum_spun.toml
                 --source ${PROJECT_SOURCE_DIR} --out ${_io4_out}/provenance)
set_tests_properties(io4_provenance PROPERTIES PROCESSORS 2 PASS_REGULAR_EXPRESSION "provenance.sh: OK")
list(APPEND _io4_tests io4_provenance)
set_tests_properties(${_io4_tests} PROPERTIES ENVIRONMENT "${_io4_env}" TIMEOUT 300)
# ==============================================================================================
# END issue #4
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #13: nothing lost at the edges (continuation, restart overrides, bad input)
# ==============================================================================================
#   ctest -R "^edges_" --output-on-failure
set(_edges_out ${CMAKE_BINARY_DIR}/edges)
set(_edges_tests)
# A wet run continued from its final.csv starts with the liquid it ended with (bridges included).
foreach(_np 1 3)
  add_test(NAME edges_csv_continuation_np${_np}
           COMMAND ${_io4_dir}/csv_continuation.sh ${_io4_tools} --case ${_io4_wet_case} --np ${_np} --steps 400
                   --dt 2.5e-6 --out ${_edges_out}/continuation_np${_np})
  set_tests_properties(edges_csv_continuation_np${_np} PROPERTIES PROCESSORS ${_np}
                       PASS_REGULAR_EXPRESSION "csv_continuation.sh: OK")
  list(APPEND _edges_tests edges_csv_continuation_np${_np})
endforeach()
# A plain --restart heads for the interrupted run's end time (case file, --set or --end-time).
add_test(NAME edges_restart_end_time
         COMMAND ${_io4_dir}/restart_end_time.sh ${_io4_tools} --case ${_io4_dir}/drum_spun.toml --steps 40 --dt 2.5e-6
                 --np 1 --np-restart 2 --out ${_edges_out}/end_time)
set_tests_properties(edges_restart_end_time PROPERTIES PROCESSORS 2 PASS_REGULAR_EXPRESSION "restart_end_time.sh: OK")
list(APPEND _edges_tests edges_restart_end_time)
# --set at a restart of a key outside io::restart_safe_keys(): one line naming the key.
function(_edges_error_test name np expected)
  add_test(NAME edges_error_${name}_np${np}
           COMMAND ${_io4_dir}/expect_error.sh "${expected}" -- ${MPIEXEC_EXECUTABLE} -n ${np} --oversubscribe
                   $<TARGET_FILE:wetdem> ${ARGN})
  set_tests_properties(edges_error_${name}_np${np} PROPERTIES PROCESSORS ${np}
                       PASS_REGULAR_EXPRESSION "expect_error.sh: OK: wetdem: error: ")
  _lock_output_dir(edges_error_${name}_np${np} ${ARGN})
  set(_edges_tests ${_edges_tests} edges_error_${name}_np${np} PARENT_SCOPE)
endfunction()
foreach(_np 1 3)
  foreach(_set liquid.beta=0.3 particle.radius=1e-3 time.dt=2e-6 drum.radius=0.05 wall.friction=0.5 drum.periodic_axis=true)
    string(REGEX REPLACE "=.*" "" _key ${_set})
    _edges_error_test(restart_${_key} ${_np} "--set ${_key} cannot change at a restart"
                      --restart ${_io4_out}/bad/good.h5 --out ${_edges_out}/refused --set ${_set})
    set_tests_properties(edges_error_restart_${_key}_np${_np} PROPERTIES FIXTURES_REQUIRED io4_bad_files)
  endforeach()
endforeach()
# Bad input, refused at load on 1 and 2 ranks with one line that names the problem.
foreach(_np 1 2)
  _edges_error_test(empty_case ${_np} "holds no keys" ${_io4_dir}/empty_case.toml --out ${_edges_out}/bad_input)
  _edges_error_test(no_particles ${_np} "no particles" ${_io4_dir}/drum_spun.toml --out ${_edges_out}/bad_input
                    --set init.csv_file=no_particles.csv)
  _edges_error_test(overlapping_beads ${_np} "particles 4 and 9 overlap by 0.0025 m = 200 % of the smaller radius"
                    ${_io4_dir}/drum_spun.toml --out ${_edges_out}/bad_input --set init.csv_file=overlapping_beads.csv)
  _edges_error_test(unknown_option ${_np} "The following argument was not expected: --frobnicate"
                    ${_io4_dir}/drum_spun.toml --frobnicate)
  _edges_error_test(no_case ${_np} "is required" --out ${_edges_out}/bad_input)
endforeach()
# Faults (tests/cli/faults.sh): kill -9 of one rank mid-run, and a disk or a file-size limit with
# no room for the next checkpoint or snapshot (the tmpfs entries need root to mount).
add_test(NAME edges_fault_kill_rank
         COMMAND ${_io4_dir}/faults.sh kill-rank ${_io4_tools} --case ${_io4_wet_case} --dt 2.5e-6 --np 2 --np-restart 3
                 --out ${_edges_out}/kill_rank)
set_tests_properties(edges_fault_kill_rank PROPERTIES PROCESSORS 3 PASS_REGULAR_EXPRESSION "faults.sh kill-rank: OK")
list(APPEND _edges_tests edges_fault_kill_rank)
foreach(_limit tmpfs ulimit)
  foreach(_file checkpoint snapshot)
    add_test(NAME edges_fault_full_disk_${_limit}_${_file}
             COMMAND ${_io4_dir}/faults.sh full-disk --limit ${_limit} --file ${_file} ${_io4_tools} --case ${_io4_wet_case}
                     --dt 2.5e-6 --out ${_edges_out}/full_disk_${_limit}_${_file})
    set_tests_properties(edges_fault_full_disk_${_limit}_${_file} PROPERTIES PROCESSORS 3
                         PASS_REGULAR_EXPRESSION "faults.sh full-disk: OK")
    list(APPEND _edges_tests edges_fault_full_disk_${_limit}_${_file})
  endforeach()
endforeach()
set_tests_properties(${_edges_tests} PROPERTIES ENVIRONMENT "${_io4_env}" TIMEOUT 300)
# ==============================================================================================
# END issue #13
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #5: scripts/sweep and scripts/plot (tests/cli/plot_small_run.sh, about a minute)
# ==============================================================================================
# Helper checks, every figure from synthetic runs (tests/cli/fake_run.py), a dry + wet sweep of
# tests/cli/drum_tiny.toml with the real executable (skipped and resumed on a second and third
# invocation), every PNG checked to be a non-blank PNG, and bad sweep files refused in one line.
#   ctest --test-dir build -R plot_small_run --output-on-failure
add_test(NAME plot_small_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_small_run.sh --mpiexec ${MPIEXEC_EXECUTABLE}
                 --wetdem $<TARGET_FILE:wetdem> --out ${CMAKE_BINARY_DIR}/plot_small_run)
set_tests_properties(plot_small_run PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none"
                     TIMEOUT 600 PROCESSORS 2 PASS_REGULAR_EXPRESSION "plot_small_run.sh: OK")
# ==============================================================================================
# END issue #5
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #17 item 5: scripts/bed_picture (tests/cli/bed_picture.py, a few seconds)
# ==============================================================================================
# drivers/cases/drum_lifters.toml cut to 300 beads and 1000 steps on 2 ranks, then scripts/bed_picture
# on its snapshots: the particles and wall triangles it reports drawing are the snapshot's, the
# triangles it cuts at y = 3 mm are those across that plane, the PNG has the size asked for and the
# same bytes twice, and bad inputs are refused in one line.
#   ctest --test-dir build -R bed_picture --output-on-failure
add_test(NAME bed_picture
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/bed_picture.py --mpiexec ${MPIEXEC_EXECUTABLE}
                 --wetdem $<TARGET_FILE:wetdem> --out ${CMAKE_BINARY_DIR}/bed_picture)
set_tests_properties(bed_picture PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none"
                     TIMEOUT 120 PROCESSORS 2 PASS_REGULAR_EXPRESSION "bed_picture.py: OK")
# ==============================================================================================
# END issue #17 item 5
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #12 point 7: the cross-code angle of repose (tools/wetdem_angle, validation/peers/)
# ==============================================================================================
# wetdem_angle on a snapshot of tests/cli/drum_tiny.toml, through frames.py's HDF5 and LAMMPS-dump
# paths, equals series.csv's angle_of_repose_deg at the snapshot's time (about 20 s).
#   ctest --test-dir build -R peer_angle --output-on-failure
add_test(NAME peer_angle
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/peer_angle.sh --mpiexec ${MPIEXEC_EXECUTABLE}
                 --wetdem $<TARGET_FILE:wetdem> --angle $<TARGET_FILE:wetdem_angle>
                 --out ${CMAKE_BINARY_DIR}/peer_angle)
set_tests_properties(peer_angle PROPERTIES
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_hwloc_base_binding_policy=none"
                     TIMEOUT 300 PROCESSORS 1 PASS_REGULAR_EXPRESSION "peer_angle.sh: OK")
# ==============================================================================================
# END issue #12 point 7
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #12: validation/report (validation/tests/test_report.py, a few minutes)
# ==============================================================================================
# Standard errors from the autocorrelation time (AR(1), white noise), the report of a synthetic
# campaign (tests/cli/fake_run.py --validation-set) byte-identical twice with a verdict on every
# claim, subsets and an empty campaign pending, the "Mesh walls (issue #17)" row (reproduced,
# not reproduced 3 degrees off, pending), and --check (also on the committed validation/).
#   ctest --test-dir build -R validation_report --output-on-failure
add_test(NAME validation_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../validation/tests/test_report.py
                 --out ${CMAKE_BINARY_DIR}/validation_report)
set_tests_properties(validation_report PROPERTIES TIMEOUT 1500 PASS_REGULAR_EXPRESSION "test_report.py: OK")
# validation/campaign's queue: an entry's own end_time extends a finished run (resumable from its
# local checkpoint, listed to the new end); an earlier end_time and a run listed twice are refused.
add_test(NAME validation_campaign_config
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../validation/tests/test_campaign_config.py
                 --out ${CMAKE_BINARY_DIR}/validation_campaign_config)
set_tests_properties(validation_campaign_config PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "test_campaign_config.py: OK")
# ==============================================================================================
# END issue #12
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #13 point 6: fuzzing of the inputs (tests/fuzz/fuzz_inputs.py, a few minutes)
# ==============================================================================================
# 300 seeded mutations of tests/fuzz/base_case.toml and base_particles.csv, 100 of the checkpoint
# the unmutated case writes, and the mutations of tests/fuzz/regressions.json, each on 2 ranks for
# a few steps: each runs with sane output or is refused with one "wetdem: error: " line, within
# 10 s, never a crash or a hang. One mutation: the command the test prints, with --only case:N.
#   ctest --test-dir build -R fuzz_inputs --output-on-failure
add_test(NAME fuzz_inputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.py --wetdem $<TARGET_FILE:wetdem>
                 --mpiexec ${MPIEXEC_EXECUTABLE} --out ${CMAKE_BINARY_DIR}/fuzz_inputs)
set_tests_properties(fuzz_inputs PROPERTIES ENVIRONMENT "${_io4_env}" TIMEOUT 1800 PROCESSORS 2
                     PASS_REGULAR_EXPRESSION "fuzz_inputs.py: OK: ")
# The classes of bug the fuzzing found, one targeted entry each (tests/cli/expect_error.sh).
set(_fuzz_case ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/base_case.toml --set init.csv_file=base_particles.csv)
set(_fuzz_out ${CMAKE_BINARY_DIR}/fuzz_errors)
function(_fuzz_error_test name expected)
  add_test(NAME fuzz_error_${name}
           COMMAND ${_cli_dir}/expect_error.sh "${expected}" -- ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe
                   $<TARGET_FILE:wetdem> ${ARGN} --out ${_fuzz_out}/${name})
  set_tests_properties(fuzz_error_${name} PROPERTIES ENVIRONMENT "${_io4_env}" TIMEOUT 120 PROCESSORS 2
                       PASS_REGULAR_EXPRESSION "expect_error.sh: OK: wetdem: error: ")
endfunction()
# a particle flung beyond the skin in one step (gravity 1.8e19: case:108; a CSV vy of -9.2e18: case:134)
_fuzz_error_test(runaway_gravity "more than neighbor.skin" ${_fuzz_case} --set "gravity=[1e19,0,-9.81]")
_fuzz_error_test(runaway_velocity "more than neighbor.skin" ${_fuzz_case} --set init.speed=1e12 --set init.source=lattice)
# a drum of 1e4 m: more cells than an int counts (the grid's size overflowed)
_fuzz_error_test(grid_too_large "cannot be cut into the cells" ${_fuzz_case} --set drum.radius=1e4)
# an end time of more steps than a 64-bit count holds (llround overflowed)
_fuzz_error_test(end_time_steps "more than a run can count" ${_fuzz_case} --end-time 1e300)
# ==============================================================================================
# END issue #13 point 6
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #13 point 8: the soak's smoke run (benchmarks/soak --quick)
# ==============================================================================================
# The wet sheared periodic box of benchmarks/cases/soak_box.toml on 4 ranks with re-balancing,
# through 2 checkpoint restarts, until 10^4 particles have changed rank: none lost or duplicated
# (audits, count and id checksum, final.csv ids), liquid drift < 1e-12, bridges (about 20 s idle,
# a minute on a loaded 2-core machine). The full soak (10^6 migrations) is not in CI.
#   ctest --test-dir build -R soak_quick --output-on-failure
add_test(NAME soak_quick
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../benchmarks/soak --quick
                 --wetdem $<TARGET_FILE:wetdem> --out ${CMAKE_BINARY_DIR}/soak_quick)
set_tests_properties(soak_quick PROPERTIES
                     ENVIRONMENT "MPIRUN=${MPIEXEC_EXECUTABLE};OMPI_MCA_btl_vader_single_copy_mechanism=none;OMPI_MCA_hwloc_base_binding_policy=none"
                     TIMEOUT 600 PROCESSORS 2 PASS_REGULAR_EXPRESSION "soak: passed")
# ==============================================================================================
# END issue #13 point 8
# ==============================================================================================

# ==============================================================================================
# BEGIN issue #14 item 7: the README's table of case keys is the key table's (a few seconds)
# ==============================================================================================
# README.md's table between "<!-- BEGIN case keys" and "<!-- END case keys -->" must be what
# `wetdem --print-keys markdown` prints; after a change to io/case_keys.cpp rewrite it with
#   tests/docs/readme_case_keys.py --wetdem build/wetdem --write
add_test(NAME docs_case_keys
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_case_keys.py --wetdem $<TARGET_FILE:wetdem>
                 --readme ${PROJECT_SOURCE_DIR}/README.md --check)
set_tests_properties(docs_case_keys PROPERTIES ENVIRONMENT "${_io4_env}" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "readme_case_keys: OK: ")
# ==============================================================================================
# END issue #14 item 7
# ==============================================================================================

# benchmarks/benchlib.py: peak memory per rank and the history of headline figures (issue #15 item 4),
# the mesh drum's row, its cost over the analytic drum and the walls' share (issue #17 item 4)
add_test(NAME tools_benchlib COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_benchlib.py)
set_tests_properties(tools_benchlib PROPERTIES TIMEOUT 120)  # 1 s of CPU; ~40 s on a loaded 2-core machine
