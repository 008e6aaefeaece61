add_executable(app_test options_test.cpp)
target_link_libraries(app_test PRIVATE strale_cli GTest::gtest_main)
gtest_discover_tests(app_test)

# End-to-end tests of the executable; they exist once the language and renderer are built.
if(TARGET strale)
  add_executable(cli_test cli_test.cpp reliability_test.cpp)
  target_link_libraries(cli_test PRIVATE GTest::gtest_main)
  target_compile_definitions(cli_test PRIVATE
    STRALE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    STRALE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    STRALE_EXE="$<TARGET_FILE:strale>")
  add_dependencies(cli_test strale)
  gtest_discover_tests(cli_test PROPERTIES TIMEOUT 300)
endif()
