# Acceleration structures: the BVH over boxes (the scene's top level and every mesh).
add_library(strale_accel STATIC bvh.cpp)
target_link_libraries(strale_accel PUBLIC strale_math strale_options)
