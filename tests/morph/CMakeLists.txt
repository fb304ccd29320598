# Cases of sulcus-morph: NAME.prm describes the command line (see
# ../run_morph_case.sh), NAME.output is what it must print. Small input
# surfaces are in input/.
set(TEST_TARGET sulcus_morph_test_case)
deal_ii_pickup_tests()

# The writers against an independent reader: nibabel reads what
# sulcus-morph writes as GIfTI and FreeSurfer files (only where nibabel is
# installed; Debian: python3-nibabel).
find_program(SULCUS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SULCUS_PYTHON3)
  execute_process(COMMAND ${SULCUS_PYTHON3} -c "import nibabel"
    RESULT_VARIABLE _no_nibabel OUTPUT_QUIET ERROR_QUIET)
  if(_no_nibabel EQUAL 0)
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/nibabel_check)
    file(MAKE_DIRECTORY ${_dir})
    add_test(NAME morph/neuroimaging_writers_nibabel
      COMMAND ${SULCUS_PYTHON3}
        ${CMAKE_CURRENT_SOURCE_DIR}/input/neuroimaging/check_written.py
        $<TARGET_FILE:sulcus-morph>
        ${CMAKE_CURRENT_SOURCE_DIR}/input/neuroimaging
      WORKING_DIRECTORY ${_dir})
  endif()
endif()
