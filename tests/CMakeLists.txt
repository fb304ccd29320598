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
#   bad_input/   malformed parameter files: one error line, exit code 2
#   mesh/        mesh import: each reader, each refusal, the tet-to-hex split
#   morph/       sulcus-morph on small surfaces
#   data/        both programs on the real brain surfaces (SULCUS_DATA_DIR)
#   shipped/     every parameter_files/*.prm passes --validate, every
#                parameter is documented (plain CTest)
add_executable(sulcus_test_case run_case_main.cc)
target_compile_definitions(sulcus_test_case PRIVATE
  SULCUS_RUN_CASE="${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh"
  SULCUS_EXECUTABLE="$<TARGET_FILE:sulcus>"
  SULCUS_DATA_DIR="${SULCUS_DATA_DIR}")
add_dependencies(sulcus_test_case sulcus)
# The harness reruns a case when its TEST_TARGET changes: relink the
# launcher whenever the simulator or the runner script does.
set_target_properties(sulcus_test_case PROPERTIES LINK_DEPENDS
  "$<TARGET_FILE:sulcus>;${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh")

add_executable(sulcus_morph_test_case run_case_main.cc)
target_compile_definitions(sulcus_morph_test_case PRIVATE
  SULCUS_RUN_CASE="${CMAKE_CURRENT_SOURCE_DIR}/run_morph_case.sh"
  SULCUS_EXECUTABLE="$<TARGET_FILE:sulcus-morph>"
  SULCUS_DATA_DIR="${SULCUS_DATA_DIR}")
add_dependencies(sulcus_morph_test_case sulcus-morph)
set_target_properties(sulcus_morph_test_case PROPERTIES LINK_DEPENDS
  "$<TARGET_FILE:sulcus-morph>;${CMAKE_CURRENT_SOURCE_DIR}/run_morph_case.sh")

foreach(_topic unit physics folding adaptivity restart output bad_input mesh
    morph shipped)
  add_subdirectory(${_topic})
endforeach()
if(EXISTS "${SULCUS_DATA_DIR}/yin2025")
  add_subdirectory(data)
else()
  message(STATUS "SULCUS_DATA_DIR (${SULCUS_DATA_DIR}) has no yin2025 "
    "folder: the tests on real brain surfaces are skipped")
endif()
