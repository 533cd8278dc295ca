# pfem -- particle finite element method for tunnelling, on deal.II.
cmake_minimum_required(VERSION 3.16)

find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR}
  /usr/share/cmake/deal.II)
if(NOT ${deal.II_FOUND})
  message(FATAL_ERROR "\npfem needs deal.II >= 9.4 (Debian 12: apt-get install "
    "libdeal.ii-dev). Pass -DDEAL_II_DIR=... if it is installed elsewhere.\n")
endif()
foreach(_feature CGAL TRILINOS MPI HDF5)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "\npfem needs deal.II configured with ${_feature} "
      "(DEAL_II_WITH_${_feature}=ON); the deal.II found at ${DEAL_II_PATH} "
      "was built without it.\n")
  endif()
endforeach()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Release or Debug" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(pfem VERSION 0.1.0 LANGUAGES CXX)

# Link only the libraries a binary names. deal.II's link interface lists
# every Trilinos package (Tpetra, Stokhos, Kokkos, MueLu, ...), about 120
# libraries pfem never calls; loaded, their symbol relocations took 0.8 s of
# the 1.2 s start of every pfem run (doc/performance.md, "Start-up").
string(APPEND CMAKE_SHARED_LINKER_FLAGS " -Wl,--as-needed")
string(APPEND CMAKE_EXE_LINKER_FLAGS " -Wl,--as-needed")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # With precompiled headers ccache caches nothing unless it may ignore
  # the PCH's defines and __TIME__ (it reported 100 % uncacheable, "could
  # not use precompiled header", without these).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
    "CCACHE_SLOPPINESS=pch_defines,time_macros" ${CCACHE_PROGRAM})
  message(STATUS "Using ccache: ${CCACHE_PROGRAM}")
endif()

# The tests (tests/, the tutorials' ctest entries) need GoogleTest and
# numdiff; a cluster build of the binary alone does not (doc/building.md).
option(PFEM_BUILD_TESTS "Build the tests (needs GoogleTest and numdiff)" ON)
if(PFEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_program(NUMDIFF_EXECUTABLE numdiff)
  if(NOT NUMDIFF_EXECUTABLE)
    message(FATAL_ERROR "\nnumdiff is required by the test harness "
      "(apt-get install numdiff, or configure with -DPFEM_BUILD_TESTS=OFF).\n")
  endif()
endif()

# ---- the library: one shared library per room of source/ ----
# A room links only the rooms it reads (doc/architecture.md), so the dependency graph
# is written down here and a room can be built and tested on its own.
function(pfem_add_room _room)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/${_room}/*.cc)
  # A room without sources (or whose dependencies are missing) is skipped,
  # so that a partial tree still configures; the pfem executable needs all.
  if(NOT _sources)
    message(STATUS "room ${_room}: no sources, skipped")
    return()
  endif()
  foreach(_dep ${ARGN})
    if(NOT TARGET pfem_${_dep})
      message(STATUS "room ${_room}: room ${_dep} missing, skipped")
      return()
    endif()
  endforeach()
  add_library(pfem_${_room} SHARED ${_sources})
  target_include_directories(pfem_${_room} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  # No per-library export macro: every target then compiles with the same
  # definitions and can reuse the one precompiled header of pfem_core.
  set_target_properties(pfem_${_room} PROPERTIES DEFINE_SYMBOL "")
  deal_ii_setup_target(pfem_${_room})
  if(${_room} STREQUAL "core")
    target_precompile_headers(pfem_core PRIVATE
      ${CMAKE_SOURCE_DIR}/include/pfem/precompiled.h)
  else()
    target_precompile_headers(pfem_${_room} REUSE_FROM pfem_core)
  endif()
  foreach(_dep ${ARGN})
    target_link_libraries(pfem_${_room} pfem_${_dep})
  endforeach()
endfunction()

pfem_add_room(core)
# pfem --version: the version above and the git commit of the sources,
# written at every build into build/pfem_commit.cc (when it changes)
set(PFEM_COMMIT_SOURCE ${CMAKE_BINARY_DIR}/pfem_commit.cc)
add_custom_target(pfem_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
    -DOUT=${PFEM_COMMIT_SOURCE} -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/pfem_version.cmake
  BYPRODUCTS ${PFEM_COMMIT_SOURCE}
  COMMENT "pfem: the version and git commit of the sources")
target_sources(pfem_core PRIVATE ${PFEM_COMMIT_SOURCE})
add_dependencies(pfem_core pfem_commit)
pfem_add_room(geometry core)
# .geo bodies are meshed through the Gmsh API (libgmsh-dev)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
if(TARGET pfem_geometry)
  target_include_directories(pfem_geometry PRIVATE ${GMSH_INCLUDE_DIR})
  target_link_libraries(pfem_geometry ${GMSH_LIBRARY})
endif()
pfem_add_room(meshing core)
pfem_add_room(materials core)
pfem_add_room(bodies core geometry materials)
# system: the discrete system of a step, the seam between the solver and
# the rooms whose terms it sums (FE space, LinearSystem, the contribution
# interface, StepInput, StepResult). fem (the mechanics solver) and the
# rooms above it (contact, excavation, postprocess) read it; they do not
# read each other: contact adds its term through system/contribution.h.
pfem_add_room(system core meshing materials)
pfem_add_room(fem core meshing materials bodies system)
pfem_add_room(contact core meshing system)
# CHOLMOD (Linear solver = direct) runs OpenMP teams: pfem_fem sets them
# dynamic (source/fem/direct_solver.cc)
if(TARGET pfem_fem)
  target_link_libraries(pfem_fem gomp)
endif()
pfem_add_room(transfer core system)
pfem_add_room(io core meshing system)
# the VTU writer compresses its binary arrays with zlib (zlib1g-dev, which
# libdeal.ii-dev depends on)
find_package(ZLIB REQUIRED)
target_link_libraries(pfem_io ZLIB::ZLIB)
pfem_add_room(excavation core meshing materials bodies contact system)
# postprocess also reads excavation's typed parts (excavation_summary.h),
# which are header-only: it does not link the excavation room (a link would
# move libpfem_excavation.so out of the simulator's --no-as-needed list below
# and its step modules would not be registered)
pfem_add_room(postprocess core bodies contact system)
pfem_add_room(simulator core geometry meshing materials bodies system fem
  contact transfer io excavation postprocess)
# The step modules register themselves when their room's library is loaded
# (PFEM_REGISTER_STEP_MODULE): the libraries of the module rooms must be
# loaded by everything that runs the loop, though nothing names a symbol of
# theirs. libpfem_simulator.so lists them as needed whatever --as-needed
# says; whatever links it loads them with it.
if(TARGET pfem_simulator)
  target_link_libraries(pfem_simulator "-Wl,--no-as-needed" pfem_contact
    pfem_excavation pfem_postprocess "-Wl,--as-needed")
endif()

if(TARGET pfem_simulator)
  add_executable(pfem ${CMAKE_SOURCE_DIR}/source/main.cc)
  deal_ii_setup_target(pfem)
  target_link_libraries(pfem pfem_simulator)
  target_precompile_headers(pfem REUSE_FROM pfem_core)
endif()

# the tutorials are built either way (their ctest entries need no tool)
if(PFEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
if(TARGET pfem)
  add_subdirectory(bench)
endif()
