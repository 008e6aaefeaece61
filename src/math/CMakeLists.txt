add_library(strale_math STATIC matrix.cpp)
target_link_libraries(strale_math PUBLIC strale_options)
