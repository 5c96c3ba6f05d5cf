# Every tests/<room>/**/*_test.cc becomes one GoogleTest executable, registered with CTest. Tests mirror the rooms.
# Tests read ../shared/ (the URDF corpus, external policies) when it is there and skip those cases when it is not.
get_filename_component(LOCOBENCH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)

set(locobench_test_libs "")
foreach(lib locobench_common locobench_robots locobench_terrains locobench_sim locobench_policies locobench_neural
            locobench_metrics locobench_reports locobench_bench)
  if(TARGET ${lib})
    list(APPEND locobench_test_libs ${lib})
  endif()
endforeach()

foreach(room IN LISTS LOCOBENCH_ROOMS)
  file(GLOB_RECURSE room_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${room}/*_test.cc")
  foreach(test_source IN LISTS room_tests)
    get_filename_component(test_name "${test_source}" NAME_WE)
    set(target "${room}_${test_name}")
    add_executable(${target} "${test_source}")
    target_link_libraries(${target} PRIVATE ${locobench_test_libs} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${target} PRIVATE
      LOCOBENCH_SHARED_DIR="${LOCOBENCH_SHARED_DIR}"
      LOCOBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      LOCOBENCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${room}/data"
      LOCOBENCH_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS ${room})
  endforeach()
endforeach()
