# One Catch2 executable per component directory (tests/<component>/*.cpp), registered with CTest.
find_package(Catch2 QUIET)
if(Catch2_FOUND AND Catch2_VERSION VERSION_GREATER_EQUAL 3)
  set(CAIRN_CATCH_MAIN Catch2::Catch2WithMain)
  set(CAIRN_CATCH_V3 ON)
elseif(Catch2_FOUND)
  set(CAIRN_CATCH_MAIN Catch2::Catch2)
  set(CAIRN_CATCH_V3 OFF)
else()
  message(FATAL_ERROR "Catch2 not found: run scripts/setup.sh (Debian package 'catch2')")
endif()

add_library(cairn_test_support STATIC support/main.cpp)
# GCC 12 reports a false -Wmaybe-uninitialized inside libstdc++'s <regex> (used by Catch2's main) under
# the sanitizers at -O2; the warning is in the standard library, not in cairn.
set_source_files_properties(support/main.cpp PROPERTIES COMPILE_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
target_include_directories(cairn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cairn_test_support PUBLIC cairn::cairn cairn_warnings ${CAIRN_CATCH_MAIN})
if(CAIRN_CATCH_V3)
  target_compile_definitions(cairn_test_support PUBLIC CAIRN_CATCH_V3=1)
endif()
target_compile_definitions(cairn_test_support PUBLIC CAIRN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB CAIRN_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${CAIRN_TEST_DIRS})
  get_filename_component(component ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR component STREQUAL "support" OR component STREQUAL "consumers"
     OR component STREQUAL "headers" OR component STREQUAL "fixtures" OR component STREQUAL "cli_support"
     OR component STREQUAL "compile_fail" OR component STREQUAL "fuzz")
    continue()
  endif()
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(cairn_test_${component} ${sources})
  target_link_libraries(cairn_test_${component} PRIVATE cairn_test_support)
  add_test(NAME ${component} COMMAND cairn_test_${component} --order lex)
  set_tests_properties(${component} PROPERTIES LABELS unit)
endforeach()

# The cairn tool's helpers (examples/cli/*.hpp) with unit tests of their own; they need nlohmann_json.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB CAIRN_CLI_SUPPORT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_support/*.cpp)
add_executable(cairn_test_cli_support ${CAIRN_CLI_SUPPORT_TESTS})
target_include_directories(cairn_test_cli_support PRIVATE ${PROJECT_SOURCE_DIR}/examples/cli)
target_link_libraries(cairn_test_cli_support PRIVATE cairn_test_support nlohmann_json::nlohmann_json)
add_test(NAME cli_support COMMAND cairn_test_cli_support --order lex)
set_tests_properties(cli_support PROPERTIES LABELS unit)

# The density tree's SIMD kernels are compiled once per instruction set and chosen at run time; the cluster suite
# above runs its kernel tests once for every copy this CPU supports (AVX-512, AVX2+FMA, SSE2 / NEON, scalar) and
# prints which it skipped. The same test file runs again built with -march=native (every copy then compiled with
# the build's FMA: the baseline copies fuse too) and built with CAIRN_DENSITY_SCALAR_KERNELS (only the portable
# scalar copy compiled, as for a compiler without target attributes).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native CAIRN_HAS_MARCH_NATIVE)
set(CAIRN_KERNEL_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cluster/density_tree_test.cpp)
if(CAIRN_HAS_MARCH_NATIVE)
  add_executable(cairn_test_density_kernels_native ${CAIRN_KERNEL_TEST_SOURCES})
  target_link_libraries(cairn_test_density_kernels_native PRIVATE cairn_test_support)
  target_compile_options(cairn_test_density_kernels_native PRIVATE -march=native)
  add_test(NAME cluster.kernels_native COMMAND cairn_test_density_kernels_native --order lex)
  set_tests_properties(cluster.kernels_native PROPERTIES LABELS unit)
endif()
add_executable(cairn_test_density_kernels_scalar ${CAIRN_KERNEL_TEST_SOURCES})
target_link_libraries(cairn_test_density_kernels_scalar PRIVATE cairn_test_support)
target_compile_definitions(cairn_test_density_kernels_scalar PRIVATE CAIRN_DENSITY_SCALAR_KERNELS=1)
add_test(NAME cluster.kernels_scalar_only COMMAND cairn_test_density_kernels_scalar --order lex)
set_tests_properties(cluster.kernels_scalar_only PROPERTIES LABELS unit)

# The NEON copies, on this x86 machine: the same kernel tests cross-compiled for aarch64 and run under qemu-user
# (Debian's g++-aarch64-linux-gnu and qemu-user, which scripts/setup.sh installs; skipped when either is missing).
find_program(CAIRN_AARCH64_CXX aarch64-linux-gnu-g++)
find_program(CAIRN_QEMU_AARCH64 qemu-aarch64)
if(CAIRN_AARCH64_CXX AND CAIRN_QEMU_AARCH64 AND EXISTS /usr/aarch64-linux-gnu)
  find_path(CAIRN_CATCH2_DIR catch2/catch.hpp)
  string(REPLACE ";" "|" CAIRN_CROSS_SOURCES "${CAIRN_KERNEL_TEST_SOURCES}")
  get_target_property(CAIRN_CROSS_EIGEN Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  list(GET CAIRN_CROSS_EIGEN 0 CAIRN_CROSS_EIGEN)
  add_test(NAME kernels.neon_under_qemu
           COMMAND ${CMAKE_COMMAND} -DCXX=${CAIRN_AARCH64_CXX} -DEMULATOR=${CAIRN_QEMU_AARCH64}
                   -DSYSROOT=/usr/aarch64-linux-gnu -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBINARY_DIR=${CMAKE_CURRENT_BINARY_DIR} "-DSOURCES=${CAIRN_CROSS_SOURCES}"
                   "-DHEADER_DIRS=${CAIRN_CROSS_EIGEN}|${CAIRN_CATCH2_DIR}/catch2"
                   "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_cross_kernels.cmake)
  set_tests_properties(kernels.neon_under_qemu PROPERTIES LABELS cross)
else()
  message(STATUS "cairn: no aarch64 cross compiler or qemu-aarch64: the NEON kernels are not built here "
                 "(apt-get install g++-aarch64-linux-gnu qemu-user)")
endif()

add_subdirectory(headers)
# Fuzz targets: libFuzzer binaries with -DCAIRN_FUZZ=ON (Clang), else corpus replays registered as fuzz.<target>.
add_subdirectory(fuzz)

# The module rule of docs/architecture.md: every #include "cairn/..." in include/cairn is one its table allows.
add_test(NAME architecture.include_rule
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
# ... and the check itself fails on a tree that breaks its table (roc including cluster).
add_test(NAME architecture.include_rule_catches_violation
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/include_rule_violation
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
set_tests_properties(architecture.include_rule_catches_violation PROPERTIES
  PASS_REGULAR_EXPRESSION "cairn/roc/contingency.hpp \\(module roc\\) includes cairn/cluster/validity.hpp")
# docs/reliability.md and the tests cannot drift: every row has its test and every row test its row.
add_test(NAME docs.reliability_rows
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_reliability.cmake)
set_tests_properties(docs.reliability_rows PROPERTIES LABELS docs)
# ... and its library table is what scripts/reliability_rows.py writes from those tests' comments.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.reliability_table_generated
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/reliability_rows.py --check)
  set_tests_properties(docs.reliability_table_generated PROPERTIES LABELS docs)
endif()
add_subdirectory(consumers)

# Compile-fail tests: each tests/compile_fail/*.cpp must fail to compile with exactly one error, the message on its
# "// EXPECT:" line, and compile when CAIRN_COMPILE_FAIL_FIXED is defined (cmake/check_compile_fail.cmake).
get_target_property(CAIRN_EIGEN_INCLUDES Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
set(CAIRN_COMPILE_FAIL_FLAGS -std=c++20 -I${PROJECT_SOURCE_DIR}/include)
foreach(dir ${CAIRN_EIGEN_INCLUDES})
  list(APPEND CAIRN_COMPILE_FAIL_FLAGS -isystem ${dir})
endforeach()
string(REPLACE ";" "\\;" CAIRN_COMPILE_FAIL_FLAGS_ARG "${CAIRN_COMPILE_FAIL_FLAGS}")
file(GLOB CAIRN_COMPILE_FAIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp)
foreach(source ${CAIRN_COMPILE_FAIL_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${source} -DFLAGS=${CAIRN_COMPILE_FAIL_FLAGS_ARG}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_compile_fail.cmake)
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS compile_fail)
endforeach()

# Documentation examples are the real, compiled example programs.
foreach(doc docs/concepts.md docs/first_steps.md)
  get_filename_component(name ${doc} NAME_WE)
  add_test(NAME docs.${name}_example
           COMMAND ${CMAKE_COMMAND} -DDOC=${doc} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_example.cmake)
endforeach()

# Every ```cpp block of docs/*.md and README.md compiles (front end only) with the project's include path, unless
# marked <!-- fragment --> on the line before it (cmake/check_doc_blocks.cmake). Pages listed in
# CAIRN_DOC_BLOCKS_PENDING (none now) would list pages whose illustrations are neither marked nor complete; keep it
# empty.
set(CAIRN_DOC_BLOCKS_PENDING)
set(CAIRN_DOC_BLOCK_FLAGS ${CAIRN_COMPILE_FAIL_FLAGS} -I${PROJECT_SOURCE_DIR}/bench -I${PROJECT_SOURCE_DIR}/examples/cli)
string(REPLACE ";" "\\;" CAIRN_DOC_BLOCK_FLAGS_ARG "${CAIRN_DOC_BLOCK_FLAGS}")
file(GLOB CAIRN_DOC_PAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(page ${CAIRN_DOC_PAGES} ${PROJECT_SOURCE_DIR}/README.md)
  get_filename_component(name ${page} NAME_WE)
  if(name IN_LIST CAIRN_DOC_BLOCKS_PENDING)
    continue()
  endif()
  add_test(NAME docs.${name}_blocks
           COMMAND ${CMAKE_COMMAND} -DDOC=${page} -DCXX=${CMAKE_CXX_COMPILER} -DFLAGS=${CAIRN_DOC_BLOCK_FLAGS_ARG}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/doc_blocks -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_blocks.cmake)
  set_tests_properties(docs.${name}_blocks PROPERTIES LABELS docs)
endforeach()

# The command-line tool end to end (exit codes, one-line errors, outputs).
if(CAIRN_BUILD_EXAMPLES)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:cairn_cli>
                            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli-work)
  set_tests_properties(cli PROPERTIES LABELS cli)
endif()
