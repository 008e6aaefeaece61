add_executable(math_test transform_test.cpp)
target_link_libraries(math_test PRIVATE strale_math GTest::gtest_main)
gtest_discover_tests(math_test)
