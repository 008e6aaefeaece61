# Plain data: the scene description shared by the language and the renderer.
add_library(strale_scene INTERFACE)
target_link_libraries(strale_scene INTERFACE strale_math)
