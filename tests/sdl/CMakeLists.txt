add_executable(sdl_dump dump_main.cpp)
target_link_libraries(sdl_dump PRIVATE strale_sdl strale_options)

file(GLOB SDL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(SDL_TEST_SOURCES)
  add_executable(sdl_test ${SDL_TEST_SOURCES})
  target_link_libraries(sdl_test PRIVATE strale_sdl strale_render strale_options GTest::gtest_main)
  target_compile_definitions(sdl_test PRIVATE
    STRALE_SDL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STRALE_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
  gtest_discover_tests(sdl_test)
endif()

# POV-Ray's example scenes parse with POV-Ray's parser statistics (the counts POV-Ray 3.7 printed
# are stored in oracle/parse_stats.tsv): only the scenes listed as known failures may differ.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND EXISTS /usr/share/doc/povray/examples)
  add_test(NAME ExampleScenes.ParserStatisticsOwnIncludes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/parse-stats.py
      --strale $<TARGET_FILE:strale> --expect ${CMAKE_CURRENT_SOURCE_DIR}/oracle/parse_stats_known_own.txt)
  add_test(NAME ExampleScenes.ParserStatisticsPovrayIncludes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/parse-stats.py --povray-includes
      --strale $<TARGET_FILE:strale> --expect ${CMAKE_CURRENT_SOURCE_DIR}/oracle/parse_stats_known_povray.txt)
  # Strale's own design libraries (textures.inc, woods.inc, ...) keep POV-Ray's interface.
  if(EXISTS /usr/bin/povray AND EXISTS /usr/share/povray-3.7/include)
    add_test(NAME IncludeFiles.DesignLibrariesKeepPovRayInterface
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/design-include-check.py
        --strale $<TARGET_FILE:strale>)
    set_tests_properties(IncludeFiles.DesignLibrariesKeepPovRayInterface PROPERTIES TIMEOUT 900)
  endif()
  set_tests_properties(ExampleScenes.ParserStatisticsOwnIncludes
    ExampleScenes.ParserStatisticsPovrayIncludes PROPERTIES TIMEOUT 900)
endif()
