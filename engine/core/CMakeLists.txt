# Core utilities: vectors, random numbers, sampling, discrete distributions, the pinned thread pool,
# SHA-256 content checksums (scene identity, shared by the server and its clients), and modules
# loaded on first use.
add_library(lightscope_core STATIC thread_pool.cpp thread_name.cpp sha256.cpp loadable_module.cpp)
target_include_directories(lightscope_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(lightscope_core PUBLIC Threads::Threads ${CMAKE_DL_LIBS} PRIVATE OpenSSL::Crypto)
