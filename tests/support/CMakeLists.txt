# Shared test helpers: generated test scenes (glTF written by the engine's builder) and statistics.
add_library(lightscope_test_support STATIC test_scenes.cpp trace_fixture.cpp test_backend.cpp)
target_include_directories(lightscope_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lightscope_test_support PUBLIC lightscope_engine GTest::gtest)
