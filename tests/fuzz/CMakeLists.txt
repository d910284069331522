# Fuzz targets (docs/robustness.md, "Fuzzers"). Every parser the tools expose has one
# target in targets/; each builds two ways:
# - SHARDKIT_FUZZ=ON (clang): one libFuzzer executable per target, fuzz_<name>, for
#   `make fuzz`. The libraries are built with -fsanitize=fuzzer-no-link,address,undefined
#   (top-level CMakeLists.txt), so coverage reaches into every reader we compile.
# - otherwise: one fuzz_replay executable holding every target, and one ctest entry per
#   target that replays its committed seeds and the minimised inputs of past findings.
file(GLOB fuzz_target_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*_fuzz.cpp)
set(fuzz_support_sources fuzz_support.cpp fuzz_checks.cpp)
set(fuzz_libraries shardkit_import shardkit_interchange shardkit_frames shardkit_sim)

if(SHARDKIT_FUZZ)
  add_custom_target(fuzzers)
  foreach(source ${fuzz_target_sources})
    get_filename_component(stem ${source} NAME_WE)   # obj_fuzz
    string(REGEX REPLACE "_fuzz$" "" name ${stem})
    add_executable(fuzz_${name} ${source} ${fuzz_support_sources})
    target_compile_definitions(fuzz_${name} PRIVATE SHARDKIT_LIBFUZZER)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libraries})
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
else()
  add_executable(fuzz_replay replay_main.cpp ${fuzz_support_sources} ${fuzz_target_sources})
  target_link_libraries(fuzz_replay PRIVATE ${fuzz_libraries})
  foreach(source ${fuzz_target_sources})
    get_filename_component(stem ${source} NAME_WE)
    string(REGEX REPLACE "_fuzz$" "" name ${stem})
    add_test(NAME fuzz_replay.${name}
             COMMAND fuzz_replay ${name} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
endif()
