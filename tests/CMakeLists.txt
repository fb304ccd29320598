# Tests use deal.II's harness: NAME.cc or NAME.prm with NAME.output, compared
# with numdiff; NAME.mpirun=N.output runs the same case on N MPI ranks. A
# NAME.prm is run by run_case.sh (through the small sulcus_test_case
# launcher, since the harness runs "TEST_TARGET NAME.prm"); the case's
# "# test:" comment lines say what it expects (exit code, columns to
# compare), see run_case.sh. One folder per topic:
#
#   unit/        unit checks of the pieces (three executables)
#   physics/     exact solutions and invariants: manufactured solutions,
#                free growth, the flat film
#   folding/     growth through the folding instability (2D disk, 3D
#                ellipsoid), each Newton globalisation
#   adaptivity/  adaptive refinement while growing
#   restart/     a run stopped after step K and resumed from its checkpoint
#                equals the straight run
#   output/      the solution files: HDF5 with XDMF, grouped VTU
#   stages/      runs of more than one stage: continued, started again from
#                a scene, placed onto the previous stage's result
#   bad_input/   malformed parameter files: one error line, exit code 2
#   mesh/        mesh import: each reader, each refusal, the tet-to-hex split
#   morph/       sulcus-morph on small surfaces
#   fuzz/        mutated inputs for every reader (a short run of
#                benchmarks/fuzz, see there), run like a morph/ case
#   data/        sulcus-morph on the real brain surfaces (SULCUS_DATA_DIR)
#   brain/       sulcus on a real brain surface, imported end to end
#   shipped/     every parameter_files/*.prm passes --validate, every
#                parameter is documented (plain CTest)
# The TEST_TARGET of a folder of cases: runs RUNNER with the executable
# TARGET. The harness reruns a case when its TEST_TARGET changes: the
# launcher is relinked whenever the executable or the runner script is.
function(sulcus_case_launcher _name _runner _target)
  add_executable(${_name} run_case_main.cc)
  target_compile_definitions(${_name} PRIVATE
    SULCUS_RUN_CASE="${CMAKE_CURRENT_SOURCE_DIR}/${_runner}"
    SULCUS_EXECUTABLE="$<TARGET_FILE:${_target}>"
    SULCUS_DATA_DIR="${SULCUS_DATA_DIR}")
  add_dependencies(${_name} ${_target})
  set_target_properties(${_name} PROPERTIES LINK_DEPENDS
    "$<TARGET_FILE:${_target}>;${CMAKE_CURRENT_SOURCE_DIR}/${_runner}")
endfunction()
sulcus_case_launcher(sulcus_test_case run_case.sh sulcus)
sulcus_case_launcher(sulcus_morph_test_case run_morph_case.sh sulcus-morph)
sulcus_case_launcher(sulcus_fuzz_test_case run_morph_case.sh sulcus-fuzz)

foreach(_topic unit physics folding adaptivity restart output stages
    bad_input mesh morph fuzz shipped)
  add_subdirectory(${_topic})
endforeach()
if(EXISTS "${SULCUS_DATA_DIR}/yin2025")
  add_subdirectory(data)
  add_subdirectory(brain)
else()
  message(STATUS "SULCUS_DATA_DIR (${SULCUS_DATA_DIR}) has no yin2025 "
    "folder: the tests on real brain surfaces are skipped")
endif()
