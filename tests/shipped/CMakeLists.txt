# Every shipped parameter file must stay valid as the parameters evolve:
# `sulcus --validate` parses it, checks every entry and reads the mesh file
# it names (exit 0, and no error line). Plain CTest
# cases, not harness ones: the files live in parameter_files/, and the
# check has no output to compare. Files that name ${SULCUS_DATA_DIR} run
# only where the real brain surfaces are.
file(GLOB _shipped CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/parameter_files/*.prm)
foreach(_file ${_shipped})
  get_filename_component(_name ${_file} NAME_WE)
  file(READ ${_file} _text)
  string(FIND "${_text}" "SULCUS_DATA_DIR" _needs_data)
  if(NOT _needs_data EQUAL -1 AND NOT EXISTS "${SULCUS_DATA_DIR}/yin2025")
    continue()
  endif()
  add_test(NAME shipped/${_name}.validate
    COMMAND $<TARGET_FILE:sulcus> --validate ${_file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(shipped/${_name}.validate PROPERTIES
    ENVIRONMENT "SULCUS_DATA_DIR=${SULCUS_DATA_DIR}"
    FAIL_REGULAR_EXPRESSION "error"
    TIMEOUT 300)
endforeach()

add_test(NAME shipped/parameters_documented
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/documented.sh $<TARGET_FILE:sulcus>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The checksum step of meshes/fetch.sh, against the data folder (the
# download itself needs the network and is not tested).
if(EXISTS "${SULCUS_DATA_DIR}/yin2025")
  add_test(NAME shipped/mesh_checksums
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/checksums.sh
      ${CMAKE_SOURCE_DIR}/meshes/fetch.sh ${SULCUS_DATA_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
