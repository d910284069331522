# Whole-file input and atomic output: what every format part and the tools' own
# inputs share. No third-party dependency.
add_library(shardkit_files STATIC src/read_file.cpp src/atomic_file.cpp src/output_paths.cpp src/output_set.cpp src/byte_pieces.cpp)
target_include_directories(shardkit_files PUBLIC include)
target_link_libraries(shardkit_files PUBLIC shardkit_model)
