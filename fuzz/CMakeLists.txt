# Built with clang: cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DMOTIONSTYLE_BUILD_FUZZ=ON
# Run: scripts/fuzz.sh [seconds]
add_library(motionstyle_core_fuzz STATIC
  ${PROJECT_SOURCE_DIR}/core/motion/bvh_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/bvh_writer.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/clip.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/rotation.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/skeleton.cpp
)
target_include_directories(motionstyle_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(motionstyle_core_fuzz PUBLIC -g -O1 -fsanitize=fuzzer-no-link,address,undefined)
target_link_options(motionstyle_core_fuzz PUBLIC -fsanitize=address,undefined)

add_executable(bvh_reader_fuzzer bvh_reader_fuzzer.cpp)
target_link_libraries(bvh_reader_fuzzer PRIVATE motionstyle_core_fuzz)
target_compile_options(bvh_reader_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
target_link_options(bvh_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
