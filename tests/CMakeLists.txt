# GoogleTest executables, one per tests/<room>/**/<name>_test.cc, registered with CTest. Tests mirror the rooms: each
# room's folder lists its tests with the libraries they use (locobench_test below); a room left out of
# LOCOBENCH_ROOMS has its tests left out too. Tests read ../shared/ (the URDF corpus, external policies) when it is
# there and skip those cases when it is not.
get_filename_component(LOCOBENCH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

# locobench_test(SOURCE LIBS lib...): the test executable <folder path>_<name> (e.g. policies_builtin_leg_ik_test).
function(locobench_test source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  get_filename_component(name "${source}" NAME_WE)
  file(RELATIVE_PATH folder "${PROJECT_SOURCE_DIR}/tests" "${CMAKE_CURRENT_SOURCE_DIR}")
  string(REPLACE "/" "_" prefix "${folder}")
  set(target "${prefix}_${name}")
  add_executable(${target} "${source}")
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE
    LOCOBENCH_SHARED_DIR="${LOCOBENCH_SHARED_DIR}"
    LOCOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOCOBENCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  string(REGEX REPLACE "/.*" "" room "${folder}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS ${room})
endfunction()

foreach(room IN LISTS LOCOBENCH_ROOMS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
  endif()
endforeach()

# report.html in a real browser: needs the locobench command (tests/browser/CMakeLists.txt).
if("bench" IN_LIST LOCOBENCH_ROOMS)
  add_subdirectory(browser)
endif()
