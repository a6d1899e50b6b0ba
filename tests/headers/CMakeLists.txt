# Every public header compiles on its own: one generated translation unit per header, linked together, with the
# project's warnings as errors (with GCC and Clang: -Wall -Wextra -Wpedantic -Wconversion -Werror), so a header
# that warns under either compiler fails the build here rather than in a user's -Werror build.
file(GLOB_RECURSE CAIRN_PUBLIC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/include
     ${PROJECT_SOURCE_DIR}/include/cairn/*.hpp)
set(generated)
foreach(header ${CAIRN_PUBLIC_HEADERS})
  string(MAKE_C_IDENTIFIER ${header} id)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/self_contained_${id}.cpp)
  file(CONFIGURE OUTPUT ${file} CONTENT "#include <${header}>\n#include <${header}>  // include guard\n" @ONLY)
  list(APPEND generated ${file})
endforeach()
add_executable(cairn_headers_self_contained ${generated} main.cpp)
target_link_libraries(cairn_headers_self_contained PRIVATE cairn::cairn cairn_warnings)
target_compile_options(cairn_headers_self_contained PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
list(LENGTH CAIRN_PUBLIC_HEADERS header_count)
add_test(NAME headers.self_contained COMMAND cairn_headers_self_contained ${header_count})

# The umbrella header included in two translation units of one program: no ODR violation, no duplicate symbol.
add_executable(cairn_headers_odr odr_a.cpp odr_b.cpp)
target_link_libraries(cairn_headers_odr PRIVATE cairn::cairn cairn_warnings)
target_compile_options(cairn_headers_odr PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Werror>)
add_test(NAME headers.odr_two_units COMMAND cairn_headers_odr)
