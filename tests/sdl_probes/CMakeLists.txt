# SDL probes: each *.pov prints with #debug, and strale's output must equal POV-Ray 3.7's,
# stored in expected/ by scripts/sdl-probes.sh --refresh. Probes in pending.txt are skipped.
if(TARGET strale)
  add_executable(sdl_probes_test probes_test.cpp)
  target_link_libraries(sdl_probes_test PRIVATE GTest::gtest_main)
  target_compile_definitions(sdl_probes_test PRIVATE
    STRALE_PROBES_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STRALE_PROBES_OUT="${CMAKE_CURRENT_BINARY_DIR}"
    STRALE_EXE="$<TARGET_FILE:strale>")
  add_dependencies(sdl_probes_test strale)
  gtest_discover_tests(sdl_probes_test PROPERTIES TIMEOUT 60)
endif()
