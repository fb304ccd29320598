# Tests use deal.II's harness: NAME.cc or NAME.prm with NAME.output, compared
# with numdiff. A NAME.prm is run by run_case.sh through the sulcus
# executable; the case's "# test:" comment lines say what it expects (exit
# code, number of MPI ranks), see run_case.sh.
set(TEST_TARGET sulcus)
set(TEST_LIBRARIES sulcus_lib)

file(GLOB _cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/*.prm)
foreach(_case ${_cases})
  get_filename_component(_name ${_case} NAME_WE)
  set(tests_${_name}_RUNARGS_PREFIX ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh)
endforeach()

deal_ii_pickup_tests()
