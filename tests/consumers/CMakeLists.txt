# Downstream projects, built and run as tests: one through find_package after an install into a
# temporary prefix, one through add_subdirectory.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install-prefix)
set(generator_args -G "${CMAKE_GENERATOR}")

add_test(NAME consumer.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
set_tests_properties(consumer.install PROPERTIES FIXTURES_SETUP cairn_installed LABELS consumer)

add_test(NAME consumer.find_package
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/find_package ${CMAKE_CURRENT_BINARY_DIR}/find_package
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
          --test-command find_package_consumer)
set_tests_properties(consumer.find_package PROPERTIES FIXTURES_REQUIRED cairn_installed LABELS consumer)

add_test(NAME consumer.add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
          --build-generator ${CMAKE_GENERATOR}
          --build-options -DCAIRN_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Release
          --test-command add_subdirectory_consumer)
set_tests_properties(consumer.add_subdirectory PROPERTIES LABELS consumer)

# The installed tool finds the demo's data under <prefix>/share/cairn/data, not in the source tree.
if(CAIRN_BUILD_EXAMPLES)
  add_test(NAME consumer.installed_demo_data COMMAND ${prefix}/bin/cairn demo --help)
  set_tests_properties(consumer.installed_demo_data PROPERTIES FIXTURES_REQUIRED cairn_installed LABELS consumer
    PASS_REGULAR_EXPRESSION "${prefix}/share/cairn/data")
  add_test(NAME consumer.installed_demo_files COMMAND ${CMAKE_COMMAND} -E cat ${prefix}/share/cairn/data/scene_1.csv)
  set_tests_properties(consumer.installed_demo_files PROPERTIES FIXTURES_REQUIRED cairn_installed LABELS consumer)
endif()
