# Test suite (GoogleTest, run by ctest). One executable per test file, mirrored after engine/.
include(GoogleTest)

# lightscope_test(NAME source...) builds one GoogleTest executable and registers its tests.
function(lightscope_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lightscope_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(scene_builder)
add_subdirectory(accel)
add_subdirectory(shading)
add_subdirectory(trace)
add_subdirectory(sppm)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(LIGHTSCOPE_BENCHMARKS)
  add_subdirectory(bench)
endif()
