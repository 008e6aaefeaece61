add_executable(strale-compare main.cpp)
target_link_libraries(strale-compare PRIVATE strale_image)
install(TARGETS strale-compare RUNTIME DESTINATION bin)
