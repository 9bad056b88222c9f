find_package(benchmark REQUIRED)

add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE motionstyle_motion benchmark::benchmark)
target_compile_definitions(motion_bench PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(motion_bench)

add_executable(nn_bench nn_bench.cpp)
target_link_libraries(nn_bench PRIVATE motionstyle_core benchmark::benchmark)
target_precompile_headers(nn_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/nn/torch_pch.h)
motionstyle_warnings(nn_bench)

add_executable(stylize_bench stylize_bench.cpp)
target_link_libraries(stylize_bench PRIVATE motionstyle_stylize benchmark::benchmark)
target_compile_definitions(stylize_bench PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(stylize_bench)

add_executable(server_bench server_bench.cpp)
target_link_libraries(server_bench PRIVATE motionstyle_server PkgConfig::HTTPLIB)
target_compile_definitions(server_bench PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(server_bench)
