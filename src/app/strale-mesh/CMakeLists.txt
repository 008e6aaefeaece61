add_executable(strale-mesh main.cpp)
target_link_libraries(strale-mesh PRIVATE strale_meshio strale_util)
install(TARGETS strale-mesh RUNTIME DESTINATION bin)
