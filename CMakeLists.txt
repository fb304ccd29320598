cmake_minimum_required(VERSION 3.13.4)

# Release by default: Debian's deal.II ships both variants, and a
# DebugRelease build would compile everything twice.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()

find_package(deal.II 9.4 REQUIRED
  HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache caches precompiled-header builds only with this sloppiness.
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND}" -E env
    "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
    "${CCACHE_PROGRAM}")
endif()

project(sulcus CXX)

foreach(_feature MPI P4EST TRILINOS CGAL)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "sulcus needs deal.II configured with ${_feature}")
  endif()
endforeach()

set(SULCUS_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data"
  CACHE PATH "Folder with the real brain surfaces (tests skip if absent)")

# The reader fuzzing of benchmarks/fuzz runs in a build of its own with
# AddressSanitizer and UndefinedBehaviorSanitizer; any report aborts.
option(SULCUS_SANITIZE "Compile with -fsanitize=address,undefined" OFF)
if(SULCUS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

file(GLOB_RECURSE SULCUS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
add_library(sulcus_lib SHARED ${SULCUS_SOURCES})
target_include_directories(sulcus_lib PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(sulcus_lib)
set_target_properties(sulcus_lib PROPERTIES OUTPUT_NAME sulcus)

# Most of a compile of the simulator's files is parsing the same deal.II
# headers (10-15 s of a 15-30 s translation unit on this code): compile
# the simulator's layers as one unity source per folder, as ASPECT's unity
# build does. Each file stays a file of its own (anonymous namespaces must
# not share names within a folder). The measured effect is in
# doc/benchmarks.md; turn it off for quick incremental rebuilds of one
# file.
option(SULCUS_UNITY_BUILD "Compile the simulator's folders as unity sources" ON)
if(SULCUS_UNITY_BUILD)
  set_target_properties(sulcus_lib PROPERTIES
    UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(_geometry scenes/*.cc scene.cc point_supports.cc initial_refinement.cc
    ellipsoid_manifold.cc mesh_quality.cc surface_snap.cc surface_distance.cc)
  set(_import mesh_import.cc mesh_import_parameters.cc tet_mesh.cc
    cortex_layers.cc)
  foreach(_group geometry import)
    list(TRANSFORM _${_group} PREPEND ${CMAKE_SOURCE_DIR}/source/geometry/)
    file(GLOB _sources CONFIGURE_DEPENDS ${_${_group}})
    set_source_files_properties(${_sources} PROPERTIES UNITY_GROUP ${_group})
  endforeach()
  foreach(_group model postprocess physics refinement simulator solver output)
    file(GLOB_RECURSE _sources CONFIGURE_DEPENDS
      ${CMAKE_SOURCE_DIR}/source/${_group}/*.cc)
    set_source_files_properties(${_sources} PROPERTIES UNITY_GROUP ${_group})
  endforeach()
endif()

find_package(ZLIB REQUIRED)
target_link_libraries(sulcus_lib ZLIB::ZLIB)

# CHOLMOD (SuiteSparse, which deal.II depends on) factorises the Laplacians
# of the disk maps.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(sulcus_lib PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(sulcus_lib ${CHOLMOD_LIBRARY})

add_executable(sulcus apps/sulcus.cc)
target_link_libraries(sulcus sulcus_lib)
deal_ii_setup_target(sulcus)

add_executable(sulcus-morph apps/sulcus_morph.cc)
target_link_libraries(sulcus-morph sulcus_lib)
deal_ii_setup_target(sulcus-morph)

# Mutated inputs for every reader (benchmarks/fuzz; a subset is a test).
add_executable(sulcus-fuzz benchmarks/fuzz/fuzz_readers.cc)
target_link_libraries(sulcus-fuzz sulcus_lib)
deal_ii_setup_target(sulcus-fuzz)

enable_testing()
add_subdirectory(tests)
