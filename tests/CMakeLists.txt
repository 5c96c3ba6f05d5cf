# One folder per room; each registers its GoogleTest executables with CTest via gtest_discover_tests.
# Tests read ../shared/ (the corpus, external policies) when it is there; those tests skip when it is not.
get_filename_component(LOCOBENCH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

function(locobench_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LOCOBENCH_SHARED_DIR="${LOCOBENCH_SHARED_DIR}"
    LOCOBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LOCOBENCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(room IN LISTS LOCOBENCH_ROOMS)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/CMakeLists.txt")
    add_subdirectory(${room})
  endif()
endforeach()
