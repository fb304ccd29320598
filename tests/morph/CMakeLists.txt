# Cases of sulcus-morph: NAME.prm describes the command line (see
# ../run_morph_case.sh), NAME.output is what it must print. Small input
# surfaces are in input/.
add_executable(sulcus_morph_test_case ../run_case_main.cc)
target_compile_definitions(sulcus_morph_test_case PRIVATE
  SULCUS_RUN_CASE="${CMAKE_CURRENT_SOURCE_DIR}/../run_morph_case.sh"
  SULCUS_EXECUTABLE="$<TARGET_FILE:sulcus-morph>"
  SULCUS_DATA_DIR="${SULCUS_DATA_DIR}")
add_dependencies(sulcus_morph_test_case sulcus-morph)

set(TEST_TARGET sulcus_morph_test_case)
deal_ii_pickup_tests()
