# One Google Benchmark executable per bench/<name>_bench.cpp (cairn_bench_<name>).
find_package(benchmark REQUIRED)
file(GLOB CAIRN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${CAIRN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  add_executable(cairn_bench_${name} ${source})
  target_include_directories(cairn_bench_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(cairn_bench_${name} PRIVATE CAIRN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(cairn_bench_${name} PRIVATE cairn::cairn cairn_warnings cairn_native benchmark::benchmark)
endforeach()

# The per-call overhead comparison in parallel_bench.cpp includes an OpenMP loop when OpenMP is found; cairn
# itself does not use OpenMP.
find_package(OpenMP COMPONENTS CXX QUIET)
if(OpenMP_CXX_FOUND)
  target_link_libraries(cairn_bench_parallel PRIVATE OpenMP::OpenMP_CXX)
  target_compile_definitions(cairn_bench_parallel PRIVATE CAIRN_BENCH_OPENMP=1)
endif()
