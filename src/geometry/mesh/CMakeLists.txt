add_library(strale_mesh STATIC
  mesh.cpp
  subdivide.cpp
  catmull_clark.cpp
  loop.cpp
  limit.cpp
  operations.cpp
  primitives.cpp
)
target_link_libraries(strale_mesh PUBLIC strale_math)
