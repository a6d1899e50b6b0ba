# The `cairn` command-line tool: try each component on CSV files.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB CAIRN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CAIRN_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Everything but main(), so that a test can drive the tool in-process through cairn::cli::run (run.hpp). An
# OBJECT library keeps the subcommands' static registrations, which a static archive would drop.
add_library(cairn_cli_objects OBJECT ${CAIRN_CLI_SOURCES})
target_compile_definitions(cairn_cli_objects PUBLIC CAIRN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(cairn_cli_objects PUBLIC cairn::cairn CLI11::CLI11 nlohmann_json::nlohmann_json
                                        PRIVATE cairn_warnings cairn_native)
add_executable(cairn_cli ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
set_target_properties(cairn_cli PROPERTIES OUTPUT_NAME cairn RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(cairn_cli PRIVATE cairn_cli_objects cairn_warnings cairn_native)
if(CAIRN_INSTALL)
  install(TARGETS cairn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The demo's bundled data, where an installed `cairn demo` looks for it (<prefix>/share/cairn/data).
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cairn/data)
endif()
