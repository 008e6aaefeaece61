find_package(OpenGL REQUIRED COMPONENTS OpenGL)
add_executable(curves_bench curves_bench.cpp)
target_include_directories(curves_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/curves)
target_link_libraries(curves_bench PRIVATE strale_curves benchmark::benchmark OpenGL::GLU)
