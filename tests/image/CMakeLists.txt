add_executable(image_test image_io_test.cpp)
target_link_libraries(image_test PRIVATE strale_image GTest::gtest_main)
gtest_discover_tests(image_test)
