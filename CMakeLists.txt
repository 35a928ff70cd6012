cmake_minimum_required(VERSION 3.20)
project(sphGeoFoamSuite VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# The interaction loop keeps ~20 values live per pair: with the x86-64 baseline (16 SSE
# registers, no FMA) they spill to the stack; -march=native (AVX2/AVX-512, FMA) keeps them in
# registers (the gain is measured in docs/performance.md). Allwmake -portable: OFF.
option(SGF_NATIVE "Optimise for the build machine (-march=native)" ON)
if(SGF_NATIVE)
  add_compile_options(-march=native)
endif()

# Installed inside the tree, as OpenFOAM does (etc/bashrc puts these on PATH).
set(SGF_PLATFORM "${CMAKE_SOURCE_DIR}/platforms/linux64GccDPInt32Opt")
set(CMAKE_INSTALL_RPATH "${SGF_PLATFORM}/lib")
set(CMAKE_BUILD_WITH_INSTALL_RPATH OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# --- inter-process communication, as OpenFOAM's Pstream (src/core/Pstream/Pstream.H): the
# library linked in is the one-process dummy; where CMake finds MPI the same library is also built
# over MPI into lib/openmpi, which etc/bashrc puts first on LD_LIBRARY_PATH (so `mpirun
# sphGeoFoam -parallel` runs it, and the build tree's tests select it the same way) ---
add_library(sgfPstream SHARED "${CMAKE_SOURCE_DIR}/src/core/Pstream/dummy/Pstream.C")
target_include_directories(sgfPstream PUBLIC "${CMAKE_SOURCE_DIR}/src")
install(TARGETS sgfPstream LIBRARY DESTINATION "${SGF_PLATFORM}/lib")
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(sgfPstreamMPI SHARED "${CMAKE_SOURCE_DIR}/src/core/Pstream/mpi/Pstream.C")
  target_include_directories(sgfPstreamMPI PUBLIC "${CMAKE_SOURCE_DIR}/src")
  target_link_libraries(sgfPstreamMPI PUBLIC MPI::MPI_CXX)
  set_target_properties(sgfPstreamMPI PROPERTIES OUTPUT_NAME sgfPstream
                        LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/openmpi")
  install(TARGETS sgfPstreamMPI LIBRARY DESTINATION "${SGF_PLATFORM}/lib/openmpi")
  message(STATUS "MPI found: libsgfPstream for MPI in lib/openmpi (sphGeoFoam -parallel)")
else()
  message(STATUS "MPI not found: only the one-process libsgfPstream (no -parallel runs)")
endif()

# --- the library: everything under src/ but Pstream (models register themselves, so it is SHARED) ---
file(GLOB_RECURSE SGF_SOURCES CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/*.C")
list(FILTER SGF_SOURCES EXCLUDE REGEX "/src/core/Pstream/")
add_library(sphGeoFoamLib SHARED ${SGF_SOURCES})
# run control in plain IEEE arithmetic (no fused multiply-add): write and end times are the
# same numbers whichever way they are reached (Time.H)
set_source_files_properties("${CMAKE_SOURCE_DIR}/src/core/time/Time.C" PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(sphGeoFoamLib PUBLIC "${CMAKE_SOURCE_DIR}/src" ${HDF5_INCLUDE_DIRS})
target_link_libraries(sphGeoFoamLib PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES} sgfPstream)
install(TARGETS sphGeoFoamLib LIBRARY DESTINATION "${SGF_PLATFORM}/lib")

# --- applications: one executable per folder under applications/*/ ---
file(GLOB SGF_APP_DIRS LIST_DIRECTORIES true "${CMAKE_SOURCE_DIR}/applications/*/*")
foreach(appDir ${SGF_APP_DIRS})
  if(IS_DIRECTORY ${appDir})
    get_filename_component(app ${appDir} NAME)
    file(GLOB appSources CONFIGURE_DEPENDS "${appDir}/*.C")
    if(appSources)
      add_executable(${app} ${appSources})
      target_link_libraries(${app} PRIVATE sphGeoFoamLib)
      install(TARGETS ${app} RUNTIME DESTINATION "${SGF_PLATFORM}/bin")
    endif()
  endif()
endforeach()

# --- tests ---
option(SGF_TESTS "Build the test suite" ON)
if(SGF_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
