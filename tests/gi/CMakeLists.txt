add_executable(gi_test
  form_factor_test.cpp
  solver_test.cpp
  meshing_test.cpp

)
target_link_libraries(gi_test PRIVATE strale_gi GTest::gtest_main)
gtest_discover_tests(gi_test)
