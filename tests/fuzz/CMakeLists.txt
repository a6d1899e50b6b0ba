# Fuzz targets (tests/fuzz/<target>_fuzz.cpp, each an LLVMFuzzerTestOneInput; docs/fuzzing.md).
# - CAIRN_FUZZ=ON with Clang (the `fuzz` preset): real libFuzzer binaries, run by scripts/fuzz.sh TARGET SECONDS.
# - Any other build: each target linked with replay_main.cpp, which runs every file of corpus/<target>/ once, and
#   registered as the CTest fuzz.<target> (label fuzz), so every test run replays the corpora and the crash inputs
#   kept there as regression cases (under ASan/UBSan when the asan preset runs the suite).
option(CAIRN_FUZZ "Build the fuzz targets as libFuzzer binaries (Clang; see the fuzz preset)" OFF)
if(CAIRN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CAIRN_FUZZ=ON needs Clang (libFuzzer): configure with the fuzz preset")
endif()

set(CAIRN_FUZZ_TARGETS csv_reader csv_number density_mst_json sdm_file arithmetic_sdm_file vocabulary_file
                       density_tree roc density_mst)
# The tool's object library is defined later (examples/ is added after tests/); linking it by name is fine.
if(CAIRN_BUILD_EXAMPLES)
  list(APPEND CAIRN_FUZZ_TARGETS cli)
endif()

foreach(target ${CAIRN_FUZZ_TARGETS})
  set(exe cairn_fuzz_${target})
  if(CAIRN_FUZZ)
    add_executable(${exe} ${target}_fuzz.cpp)
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${target}_fuzz.cpp replay_main.cpp)
    add_test(NAME fuzz.${target} COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/examples/cli)
  target_link_libraries(${exe} PRIVATE cairn::cairn cairn_warnings nlohmann_json::nlohmann_json)
endforeach()
if(TARGET cairn_fuzz_cli)
  target_link_libraries(cairn_fuzz_cli PRIVATE cairn_cli_objects)
endif()

# Writes the binary seeds (SDM, arithmetic SDM and vocabulary files saved by the library itself) into corpus/:
# cmake --build BUILD --target cairn_fuzz_make_corpus && BUILD/tests/fuzz/cairn_fuzz_make_corpus tests/fuzz/corpus
add_executable(cairn_fuzz_make_corpus make_corpus.cpp)
target_link_libraries(cairn_fuzz_make_corpus PRIVATE cairn::cairn cairn_warnings)
