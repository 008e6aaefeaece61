# Strale's subdivision against OpenSubdiv (found directly: Debian's CMake config for it names
# a static library the package does not ship).
find_library(STRALE_OSD_CPU_BENCH osdCPU)
find_path(STRALE_OSD_INCLUDE_BENCH opensubdiv/far/topologyRefiner.h)
if(STRALE_OSD_CPU_BENCH AND STRALE_OSD_INCLUDE_BENCH)
  add_executable(mesh_bench subdivision_bench.cpp)
  target_include_directories(mesh_bench PRIVATE ${STRALE_OSD_INCLUDE_BENCH})
  target_link_libraries(mesh_bench PRIVATE strale_mesh ${STRALE_OSD_CPU_BENCH} benchmark::benchmark)
endif()
