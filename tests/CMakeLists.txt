# GoogleTest executables. Each test executable links the library and the
# shared MPI-aware main in test_main.cc.
find_package(GTest REQUIRED)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)

add_library(capsule_test_main OBJECT test_main.cc)
target_link_libraries(capsule_test_main capsuleft GTest::gtest)
deal_ii_setup_target(capsule_test_main)

set(_test_env
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# capsule_add_test(NAME LABEL [NP n]): one executable tests/NAME.cc, run
# serially, or under mpirun with n ranks.
function(capsule_add_test name label)
  cmake_parse_arguments(ARG "" "NP" "" ${ARGN})
  if(NOT TARGET ${name})
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} capsule_test_main)
    deal_ii_setup_target(${name})
  endif()
  if(ARG_NP)
    add_test(NAME ${name}_np${ARG_NP}
      COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe
              -np ${ARG_NP} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}_np${ARG_NP} PROPERTIES
      LABELS ${label} PROCESSORS ${ARG_NP} TIMEOUT 300
      ENVIRONMENT "${_test_env}")
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
      LABELS ${label} TIMEOUT 300 ENVIRONMENT "${_test_env}")
  endif()
endfunction()

capsule_add_test(constitutive_law_test unit)
capsule_add_test(elastic_force_test unit)
capsule_add_test(bending_force_test unit)
capsule_add_test(membrane_relaxation_test unit)
capsule_add_test(shape_diagnostics_test unit)
capsule_add_test(shell_mesh_test unit)
capsule_add_test(tridiagonal_factors_test unit)
capsule_add_test(adi_viscous_step_test unit)
capsule_add_test(staggered_stepper_test unit)
capsule_add_test(cell_centred_poisson_test unit)
capsule_add_test(staggered_stepper_test mpi NP 2)
capsule_add_test(staggered_stokes_test unit)
capsule_add_test(staggered_stokes_test mpi NP 2)
capsule_add_test(cartesian_grid_test unit)
capsule_add_test(cartesian_grid_test mpi NP 2)
capsule_add_test(adaptive_grid_test unit)
capsule_add_test(adaptive_grid_test mpi NP 2)
capsule_add_test(adaptive_stepper_test unit)
capsule_add_test(adaptive_stepper_test mpi NP 2)
capsule_add_test(adaptive_stokes_test unit)
capsule_add_test(adaptive_stokes_test mpi NP 2)
capsule_add_test(adaptive_coupling_test unit)
capsule_add_test(adaptive_coupling_test mpi NP 2)
capsule_add_test(adaptive_writer_test unit)
capsule_add_test(adaptive_writer_test mpi NP 2)
capsule_add_test(adaptive_capsule_test unit)
capsule_add_test(adaptive_capsule_test mpi NP 2)
capsule_add_test(adaptive_indicator_test unit)
capsule_add_test(adaptive_indicator_test mpi NP 2)
capsule_add_test(finite_difference_pressure_test unit)
capsule_add_test(finite_difference_pressure_test mpi NP 2)
capsule_add_test(fluid_parameters_test unit)
capsule_add_test(pressure_projection_test unit)
capsule_add_test(pressure_projection_test mpi NP 2)
capsule_add_test(finite_element_pressure_test unit)
capsule_add_test(finite_element_pressure_test mpi NP 2)
capsule_add_test(constraint_distributor_test unit)
capsule_add_test(constraint_distributor_test mpi NP 2)
capsule_add_test(finite_element_viscous_step_test unit)
capsule_add_test(finite_element_viscous_step_test mpi NP 2)
capsule_add_test(uniform_q1_operators_test unit)
capsule_add_test(uniform_q1_operators_test mpi NP 2)
capsule_add_test(node_advection_test unit)
capsule_add_test(tank_treading_tracker_test unit)
capsule_add_test(fluid_writer_test unit)
capsule_add_test(marker_coupling_test unit)
capsule_add_test(velocity_coupling_test unit)
capsule_add_test(indicator_function_test unit)
capsule_add_test(front_tracking_test unit)
capsule_add_test(laplace_law_test regression)
capsule_add_test(front_tracking_mpi_test mpi NP 2)
capsule_add_test(projection_stepper_test unit)
capsule_add_test(projection_stepper_mpi_test mpi NP 2)
capsule_add_test(parameter_test unit)
capsule_add_test(checkpoint_test unit)
capsule_add_test(membrane_demo_test regression)
capsule_add_test(membrane_stretch_test unit)
capsule_add_test(capsule_shear_test regression)
capsule_add_test(membrane_replication_test mpi NP 2)
capsule_add_test(suspension_test unit)

# Every shipped case must parse and run (results go below the build tree).
file(GLOB _cases ${CMAKE_SOURCE_DIR}/prm/*.prm)
foreach(_case ${_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME case_${_name} COMMAND capsule-ft --overwrite ${_case}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(case_${_name} PROPERTIES
    LABELS regression TIMEOUT 600 ENVIRONMENT "${_test_env}")
endforeach()

# The paper's cases (prm/paper) run at 96 x 96 x 48 for tens of minutes,
# the adaptive, converged, Stokes and bending ones (prm/adaptive,
# prm/converged, prm/stokes, prm/bending, prm/suspension, the red cells in
# shear of prm/rbc)
# too: the tests check that each one
# parses, sets up and takes 10 steps.
file(GLOB _paper_cases ${CMAKE_SOURCE_DIR}/prm/paper/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/adaptive/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/converged/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/stokes/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/bending/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/suspension/*.prm
                       ${CMAKE_SOURCE_DIR}/prm/rbc/*shear*.prm)
foreach(_case ${_paper_cases})
  get_filename_component(_name ${_case} NAME_WLE)
  get_filename_component(_folder ${_case} DIRECTORY)
  get_filename_component(_folder ${_folder} NAME)
  add_test(NAME ${_folder}_${_name} COMMAND capsule-ft --overwrite --steps 10 ${_case}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${_folder}_${_name} PROPERTIES
    LABELS regression TIMEOUT 300 ENVIRONMENT "${_test_env}")
endforeach()

# The tweezers stretch has no time steps to cut short: it runs whole
# (13 equilibria, about 90 s).
add_test(NAME rbc_tweezers
  COMMAND capsule-ft --overwrite ${CMAKE_SOURCE_DIR}/prm/rbc/tweezers.prm
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(rbc_tweezers PROPERTIES
  LABELS regression TIMEOUT 600 ENVIRONMENT "${_test_env}")

# The executable itself under mpirun -np 2 against its serial run.
add_test(NAME executable_mpi_np2
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_test.sh $<TARGET_FILE:capsule-ft>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/executable_mpi)
set_tests_properties(executable_mpi_np2 PROPERTIES
  LABELS mpi PROCESSORS 2 TIMEOUT 300 ENVIRONMENT "${_test_env}")

# Kill and resume (issue 12): SIGKILL at a random step, --resume, the same
# state to 1e-10 as the uninterrupted run; serially and on 2 ranks. On the
# adaptive mesh (issue 11: its checkpoint holds p4est's mesh and field
# files) on 2 ranks only: there the files are written and read by several
# ranks at once, and one rank takes the same code paths.
add_executable(checkpoint_diff checkpoint_diff.cc)
target_link_libraries(checkpoint_diff capsuleft)
deal_ii_setup_target(checkpoint_diff)
function(capsule_add_resume_test _name _np _prm)
  # An optional fourth argument: the comparison's tolerance (1e-10).
  add_test(NAME ${_name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_resume_test.sh
            $<TARGET_FILE:capsule-ft> $<TARGET_FILE:checkpoint_diff>
            ${MPIEXEC_EXECUTABLE} ${_np} ${CMAKE_CURRENT_BINARY_DIR}/${_name}
            ${CMAKE_CURRENT_SOURCE_DIR}/data/${_prm} ${ARGN})
  set_tests_properties(${_name} PROPERTIES
    LABELS regression PROCESSORS ${_np} TIMEOUT 300
    ENVIRONMENT "${_test_env}")
endfunction()
foreach(_np 1 2)
  capsule_add_resume_test(resume_after_kill_np${_np} ${_np} resume.prm)
endforeach()
capsule_add_resume_test(resume_after_kill_adaptive_np2 2 resume_adaptive.prm)
capsule_add_resume_test(resume_after_kill_suspension 1 resume_suspension.prm)
capsule_add_resume_test(resume_after_kill_viscosity_ratio_np2 2
                        resume_viscosity_ratio.prm)
# To 1e-6: its solves agree with the uninterrupted run's to the GMRES
# tolerance, not to round-off (the data file says why).
capsule_add_resume_test(resume_after_kill_adaptive_stokes_np2 2
                        resume_adaptive_stokes.prm 1e-6)

# The malformed-input corpus (issue 12): exit 2, a message naming the
# problem, no time step, no output folder left behind.
add_test(NAME malformed_inputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_input_corpus.sh
          $<TARGET_FILE:capsule-ft> ${CMAKE_CURRENT_SOURCE_DIR}/malformed_inputs
          ${CMAKE_CURRENT_BINARY_DIR}/malformed_inputs)
set_tests_properties(malformed_inputs PROPERTIES
  LABELS regression TIMEOUT 300 ENVIRONMENT "${_test_env}")
