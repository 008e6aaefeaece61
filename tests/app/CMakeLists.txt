add_executable(app_test options_test.cpp)
target_link_libraries(app_test PRIVATE strale_cli GTest::gtest_main)
gtest_discover_tests(app_test)
