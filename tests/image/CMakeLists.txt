add_executable(image_test image_io_test.cpp image_readers_test.cpp test_images.cpp)
find_package(JPEG REQUIRED)
find_package(TIFF REQUIRED)
find_package(GIF REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(PNG REQUIRED)
target_link_libraries(image_test PRIVATE strale_image GTest::gtest_main JPEG::JPEG TIFF::TIFF
                      GIF::GIF OpenEXR::OpenEXR PkgConfig::STB PNG::PNG)
gtest_discover_tests(image_test)

# The small images of every format the golden scenes read (tests/golden/scenes/make-format-images.sh).
add_executable(write_test_images write_test_images_main.cpp test_images.cpp)
target_link_libraries(write_test_images PRIVATE JPEG::JPEG TIFF::TIFF GIF::GIF OpenEXR::OpenEXR
                      PkgConfig::STB PNG::PNG)

# The strale-compare command: its printed metrics agree with compare.h, and its side-by-side
# picture has the three panels.
if(TARGET strale-compare)
  add_executable(compare_cli_test compare_cli_test.cpp)
  target_link_libraries(compare_cli_test PRIVATE strale_image GTest::gtest_main)
  target_compile_definitions(compare_cli_test PRIVATE
    STRALE_COMPARE_EXE="$<TARGET_FILE:strale-compare>")
  add_dependencies(compare_cli_test strale-compare)
  gtest_discover_tests(compare_cli_test)
endif()
