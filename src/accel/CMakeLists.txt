# Acceleration structures: the BVH over finite shapes.
add_library(strale_accel STATIC bvh.cpp)
target_link_libraries(strale_accel PUBLIC strale_shapes strale_options)
