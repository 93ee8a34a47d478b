# Benchmark programs (print JSON; run by hand or by scripts/bench.sh, never as timed tests).
add_executable(trace_bench trace_bench.cpp)
target_link_libraries(trace_bench PRIVATE lightscope_test_support CLI11::CLI11 embree)
add_executable(frame_bench frame_bench.cpp)
target_link_libraries(frame_bench PRIVATE lightscope_test_support CLI11::CLI11)
add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE lightscope_server_test_support lightscope_server_core
  CLI11::CLI11 PkgConfig::httplib)
add_dependencies(server_bench lightscope-server)
add_executable(backend_bench backend_bench.cpp)
target_link_libraries(backend_bench PRIVATE lightscope_test_support CLI11::CLI11)
