add_executable(image_test image_io_test.cpp)
target_link_libraries(image_test PRIVATE strale_image GTest::gtest_main)
gtest_discover_tests(image_test)

# The strale-compare command: its printed metrics agree with compare.h, and its side-by-side
# picture has the three panels.
if(TARGET strale-compare)
  add_executable(compare_cli_test compare_cli_test.cpp)
  target_link_libraries(compare_cli_test PRIVATE strale_image GTest::gtest_main)
  target_compile_definitions(compare_cli_test PRIVATE
    STRALE_COMPARE_EXE="$<TARGET_FILE:strale-compare>")
  add_dependencies(compare_cli_test strale-compare)
  gtest_discover_tests(compare_cli_test)
endif()
