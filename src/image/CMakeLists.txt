find_package(PNG REQUIRED)
add_library(strale_image STATIC image_io.cpp compare.cpp source_image.cpp)
target_link_libraries(strale_image PUBLIC strale_options PRIVATE strale_util PNG::PNG)
