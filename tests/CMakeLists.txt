find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: every tests/unit/**/*.C goes into one gtest binary; ctest lists each test.
file(GLOB_RECURSE SGF_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/*.C")
add_executable(unitTests ${SGF_UNIT_TESTS})
target_link_libraries(unitTests PRIVATE sphGeoFoamLib GTest::gtest GTest::gtest_main)
target_include_directories(unitTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/unit")  # LatticeCloud.H
target_compile_definitions(unitTests PRIVATE
  SGF_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SGF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(unitTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)

# Script tests (interop with real OpenFOAM/ParaView programs, regressions running the
# applications): every tests/{interop,regression}/*.sh is one ctest test. They find the
# applications through etc/bashrc. A script exits 77 to report a skip (and prints why).
file(GLOB SGF_SCRIPT_TESTS CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/interop/*.sh" "${CMAKE_CURRENT_SOURCE_DIR}/regression/*.sh")
foreach(script ${SGF_SCRIPT_TESTS})
  get_filename_component(name ${script} NAME_WE)
  get_filename_component(group ${script} DIRECTORY)
  get_filename_component(group ${group} NAME)
  add_test(NAME ${group}.${name} COMMAND bash ${script})
  set_tests_properties(${group}.${name} PROPERTIES
    ENVIRONMENT "SGF_BUILD_DIR=${CMAKE_BINARY_DIR};SGF_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
