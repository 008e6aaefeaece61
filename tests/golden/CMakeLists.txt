# Needs the strale executable, which exists once the language and the renderer are built.
if(TARGET strale)
  add_executable(golden_test golden_test.cpp)
  target_link_libraries(golden_test PRIVATE strale_image GTest::gtest_main)
  target_compile_definitions(golden_test PRIVATE
    STRALE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    STRALE_BINARY_DIR="${CMAKE_BINARY_DIR}"
    STRALE_EXE="$<TARGET_FILE:strale>")
  add_dependencies(golden_test strale)
  gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 300)
endif()
