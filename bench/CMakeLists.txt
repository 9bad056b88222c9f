find_package(benchmark REQUIRED)

add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE motionstyle_motion benchmark::benchmark)
target_compile_definitions(motion_bench PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(motion_bench)
