add_executable(fracture fracture/main.cpp fracture/settings.cpp fracture/report.cpp)
target_include_directories(fracture PRIVATE fracture)
target_link_libraries(fracture PRIVATE shardkit_fracture shardkit_formats nlohmann_json::nlohmann_json)
