# Needs the hand-built test scenes of tests/render (built with the tests).
if(TARGET strale_render_test_scenes)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE strale_render strale_render_test_scenes
                        benchmark::benchmark)
  target_include_directories(render_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
endif()
