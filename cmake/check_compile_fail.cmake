# A compile-fail test: SOURCE must not compile, and the compiler must report exactly one error, whose text contains
# the words on SOURCE's "// EXPECT: " line; the same file with -DCAIRN_COMPILE_FAIL_FIXED must compile
# (so the failure is the one the test is about). Only the front end runs (-fsyntax-only).
# Usage: cmake -DCXX=<compiler> -DSOURCE=<file.cpp> "-DFLAGS=-std=c++20;-I..." -P check_compile_fail.cmake
file(STRINGS ${SOURCE} expect_line REGEX "^// EXPECT: ")
if(NOT expect_line)
  message(FATAL_ERROR "${SOURCE}: no '// EXPECT: <message>' line")
endif()
string(REGEX REPLACE "^// EXPECT: " "" expected "${expect_line}")

execute_process(COMMAND ${CXX} ${FLAGS} -fsyntax-only -DCAIRN_COMPILE_FAIL_FIXED ${SOURCE}
                RESULT_VARIABLE fixed_result OUTPUT_VARIABLE fixed_out ERROR_VARIABLE fixed_out)
if(NOT fixed_result EQUAL 0)
  message(FATAL_ERROR "${SOURCE}: the fixed variant (-DCAIRN_COMPILE_FAIL_FIXED) must compile, but:\n${fixed_out}")
endif()

execute_process(COMMAND ${CXX} ${FLAGS} -fsyntax-only ${SOURCE}
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(result EQUAL 0)
  message(FATAL_ERROR "${SOURCE}: compiled, but must fail with: ${expected}")
endif()
string(FIND "${out}" "${expected}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${SOURCE}: failed, but without the message \"${expected}\":\n${out}")
endif()
string(REGEX MATCHALL "error:" errors "${out}")
list(LENGTH errors error_count)
if(NOT error_count EQUAL 1)
  message(FATAL_ERROR "${SOURCE}: ${error_count} errors, expected exactly one (\"${expected}\"):\n${out}")
endif()
message(STATUS "${SOURCE}: fails as expected with one error: ${expected}")
