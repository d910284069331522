# The parallel layer every library shares: oneTBB, kept out of public headers.
add_library(shardkit_parallel STATIC src/parallel.cpp)
target_include_directories(shardkit_parallel PUBLIC include)
target_link_libraries(shardkit_parallel PRIVATE TBB::tbb)
if(SHARDKIT_TSAN)
  # TSan cannot see inside Debian's uninstrumented libtbb: std::threads instead (parallel.cpp).
  target_compile_definitions(shardkit_parallel PRIVATE SHARDKIT_PARALLEL_STD_THREADS)
endif()
