cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})

# Debian's deal.II defaults to "DebugRelease", which would build and test
# everything twice; spatula is a Release program unless asked otherwise.
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()

project(spatula VERSION 2.0.0 LANGUAGES CXX)

# The commit the build is configured from, for --version and summary.json.
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE spatula_commit
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE spatula_git)
if(NOT spatula_git EQUAL 0)
  set(spatula_commit "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    RESULT_VARIABLE spatula_dirty ERROR_QUIET)
  if(NOT spatula_dirty EQUAL 0)
    string(APPEND spatula_commit "-dirty")
  endif()
endif()

file(GLOB spatula_sources ${CMAKE_SOURCE_DIR}/source/*.cc)
list(REMOVE_ITEM spatula_sources ${CMAKE_SOURCE_DIR}/source/main.cc)

# The physics lives in a library so that the tests link exactly the code the
# program runs.
add_library(spatula_core SHARED ${spatula_sources})
target_include_directories(spatula_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/version.cc PROPERTIES
  COMPILE_DEFINITIONS "SPATULA_VERSION=\"${PROJECT_VERSION}\";SPATULA_COMMIT=\"${spatula_commit}\"")
deal_ii_setup_target(spatula_core)
# The direct solvers other than UMFPACK (which deal.II links): KLU from
# SuiteSparse and MUMPS (its MPI build), both Debian packages deal.II needs.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(MUMPS_LIBRARY dmumps REQUIRED)
target_include_directories(spatula_core PRIVATE ${KLU_INCLUDE_DIR} ${MUMPS_INCLUDE_DIR})
target_link_libraries(spatula_core ${KLU_LIBRARY} ${MUMPS_LIBRARY})

add_executable(spatula ${CMAKE_SOURCE_DIR}/source/main.cc)
target_link_libraries(spatula spatula_core)
deal_ii_setup_target(spatula)

# cmake --install build [--prefix DIR]: the program and its library, the
# shipped scenes, the scripts and the documentation.
include(GNUInstallDirs)
set_target_properties(spatula PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS spatula spatula_core
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/parameters/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spatula/parameters)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/spatula/scripts
  USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/doc/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/LICENSE
  ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR}/CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

enable_testing()
add_subdirectory(tests)

# The floor of a Newton iteration (benchmarks/floor.cc), for scripts/benchmark.py;
# not part of ctest.
add_executable(spatula-floor ${CMAKE_SOURCE_DIR}/benchmarks/floor.cc)
target_link_libraries(spatula-floor spatula_core)
deal_ii_setup_target(spatula-floor)
