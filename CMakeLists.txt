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

# Two libraries. sulcus_surface (triangle surfaces, their readers and
# writers, and the morphometry of sulcus-morph) uses deal.II's Point and
# Tensor headers only, so it gets deal.II's compiler flags but not its
# libraries: a program linked to libdeal.ii loads about 200 shared
# libraries (Trilinos, PETSc, ...), and resolving their symbols cost
# sulcus-morph 0.5 s at every start. sulcus_lib (meshes, model, solvers,
# simulator) links deal.II and sulcus_surface.
file(GLOB_RECURSE SULCUS_SURFACE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/surface/*.cc
  ${CMAKE_SOURCE_DIR}/source/morph/*.cc)
list(APPEND SULCUS_SURFACE_SOURCES
  ${CMAKE_SOURCE_DIR}/source/base/command_line.cc
  ${CMAKE_SOURCE_DIR}/source/base/input_error.cc
  ${CMAKE_SOURCE_DIR}/source/base/json_writer.cc)
file(GLOB_RECURSE SULCUS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM SULCUS_SOURCES ${SULCUS_SURFACE_SOURCES})

add_library(sulcus_surface SHARED ${SULCUS_SURFACE_SOURCES})
target_include_directories(sulcus_surface PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_include_directories(sulcus_surface SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
if(CMAKE_BUILD_TYPE STREQUAL "Debug" AND DEAL_II_BUILD_TYPE MATCHES "Debug")
  set(_dealii_build DEBUG)
else()
  set(_dealii_build RELEASE)
endif()
set(_dealii_flags "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_${_dealii_build}}")
separate_arguments(_dealii_flags)
target_compile_options(sulcus_surface PUBLIC
  $<$<COMPILE_LANGUAGE:CXX>:${_dealii_flags}>)
target_compile_definitions(sulcus_surface PUBLIC ${DEAL_II_USER_DEFINITIONS}
  ${DEAL_II_USER_DEFINITIONS_${_dealii_build}})

add_library(sulcus_lib SHARED ${SULCUS_SOURCES})
target_link_libraries(sulcus_lib sulcus_surface)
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
# CGAL's exact predicates (convex hulls, triangle intersections) need GMP
# and MPFR; libdeal.ii brought them in before the split.
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
# deal.II's headers include mpi.h (with Open MPI's C++ bindings) and, for
# its number traits, Sacado, whose Teuchos headers define static objects:
# those are all sulcus_surface needs of deal.II's dependencies (about 15
# libraries instead of 200).
find_package(MPI REQUIRED COMPONENTS CXX)
find_library(TEUCHOS_CORE_LIBRARY trilinos_teuchoscore REQUIRED)
find_library(TEUCHOS_COMM_LIBRARY trilinos_teuchoscomm REQUIRED)
target_link_libraries(sulcus_surface PUBLIC ZLIB::ZLIB ${MPFR_LIBRARY}
  ${GMP_LIBRARY} ${TEUCHOS_COMM_LIBRARY} ${TEUCHOS_CORE_LIBRARY} MPI::MPI_CXX)

# CHOLMOD (SuiteSparse, which deal.II depends on) factorises the Laplacians
# of the disk maps.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(sulcus_surface PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(sulcus_surface PUBLIC ${CHOLMOD_LIBRARY})

add_executable(sulcus apps/sulcus.cc)
target_link_libraries(sulcus sulcus_lib)
deal_ii_setup_target(sulcus)

add_executable(sulcus-morph apps/sulcus_morph.cc)
target_link_libraries(sulcus-morph sulcus_surface)

# Mutated inputs for every reader (benchmarks/fuzz; a subset is a test).
add_executable(sulcus-fuzz benchmarks/fuzz/fuzz_readers.cc)
target_link_libraries(sulcus-fuzz sulcus_lib)
deal_ii_setup_target(sulcus-fuzz)

# The internal force by FEValues, precomputed cells and MatrixFree
# (benchmarks/residual_speed); built only when asked for.
add_executable(sulcus-residual-speed EXCLUDE_FROM_ALL
  benchmarks/residual_speed/residual_speed.cc)
target_link_libraries(sulcus-residual-speed sulcus_lib)
deal_ii_setup_target(sulcus-residual-speed)

# The contact surface's per-step exchange by deal.II's all_gather and by
# raw MPI_Allgatherv (benchmarks/gather_speed); built only when asked for.
add_executable(sulcus-gather-speed EXCLUDE_FROM_ALL
  benchmarks/gather_speed/gather_speed.cc)
target_link_libraries(sulcus-gather-speed sulcus_lib)
deal_ii_setup_target(sulcus-gather-speed)

enable_testing()
add_subdirectory(tests)
