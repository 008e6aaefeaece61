# The malformed-scene corpus: strale must stop on each with exit code 1 and a message naming the
# file:line:column of the offending token, a key phrase, and the include/macro chain.
if(TARGET strale)
  add_executable(sdl_errors_test errors_corpus_test.cpp)
  target_link_libraries(sdl_errors_test PRIVATE GTest::gtest_main)
  target_compile_definitions(sdl_errors_test PRIVATE
    STRALE_ERRORS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STRALE_EXE="$<TARGET_FILE:strale>")
  add_dependencies(sdl_errors_test strale)
  gtest_discover_tests(sdl_errors_test PROPERTIES TIMEOUT 60)
endif()
