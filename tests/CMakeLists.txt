# Tests use deal.II's harness: NAME.cc or NAME.prm with NAME.output, compared
# with numdiff. A NAME.prm is run by run_case.sh (through the small
# sulcus_test_case launcher, since the harness runs "TEST_TARGET NAME.prm");
# the case's "# test:" comment lines say what it expects (exit code, number
# of MPI ranks, columns to compare), see run_case.sh.
add_executable(sulcus_test_case run_case_main.cc)
target_compile_definitions(sulcus_test_case PRIVATE
  SULCUS_RUN_CASE="${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh"
  SULCUS_EXECUTABLE="$<TARGET_FILE:sulcus>"
  SULCUS_DATA_DIR="${SULCUS_DATA_DIR}")
add_dependencies(sulcus_test_case sulcus)

set(TEST_TARGET sulcus_test_case)
set(TEST_LIBRARIES sulcus_lib)

deal_ii_pickup_tests()

# sulcus-morph cases (tests/morph) and the cases on the real brain surfaces
# (tests/data, only when SULCUS_DATA_DIR exists).
add_subdirectory(morph)
add_subdirectory(mesh)
if(EXISTS "${SULCUS_DATA_DIR}/yin2025")
  add_subdirectory(data)
else()
  message(STATUS "SULCUS_DATA_DIR (${SULCUS_DATA_DIR}) has no yin2025 "
    "folder: the tests on real brain surfaces are skipped")
endif()
