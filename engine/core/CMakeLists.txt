# Core utilities: vectors, random numbers, sampling, discrete distributions, the pinned thread pool,
# and SHA-256 content checksums (scene identity, shared by the server and its clients).
add_library(lightscope_core STATIC thread_pool.cpp sha256.cpp)
target_include_directories(lightscope_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(lightscope_core PUBLIC Threads::Threads PRIVATE OpenSSL::Crypto)
