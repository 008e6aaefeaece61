add_executable(sdl_dump dump_main.cpp)
target_link_libraries(sdl_dump PRIVATE strale_sdl strale_options)

file(GLOB SDL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(SDL_TEST_SOURCES)
  add_executable(sdl_test ${SDL_TEST_SOURCES})
  target_link_libraries(sdl_test PRIVATE strale_sdl strale_options GTest::gtest_main)
  target_compile_definitions(sdl_test PRIVATE
    STRALE_SDL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    STRALE_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")
  gtest_discover_tests(sdl_test)
endif()
