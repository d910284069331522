# The parallel layer every library shares: oneTBB, kept out of public headers.
add_library(shardkit_parallel STATIC src/parallel.cpp)
target_include_directories(shardkit_parallel PUBLIC include)
target_link_libraries(shardkit_parallel PRIVATE TBB::tbb)
