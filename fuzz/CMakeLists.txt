# Built with clang: cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DMOTIONSTYLE_BUILD_FUZZ=ON
# Run: scripts/fuzz.sh [seconds] [target...]
# The parsers are built again from their sources here, with the fuzzer's coverage and ASan +
# UBSan, without libtorch: none of them needs it.
add_library(motionstyle_parsers_fuzz STATIC
  ${PROJECT_SOURCE_DIR}/core/motion/base64.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/bvh_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/bvh_writer.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/channel_layout.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/clip.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/features.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/gltf_reader.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/gltf_writer.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/kinematics.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/message_text.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/motion_import.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/rig_presets.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/rotation.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/skeleton.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/text_file.cpp
  ${PROJECT_SOURCE_DIR}/core/motion/up_axis.cpp
  ${PROJECT_SOURCE_DIR}/server/api_error.cpp
  ${PROJECT_SOURCE_DIR}/server/http_message.cpp
  ${PROJECT_SOURCE_DIR}/server/http_parser.cpp
  ${PROJECT_SOURCE_DIR}/server/json_fields.cpp
  ${PROJECT_SOURCE_DIR}/server/motion_codec.cpp
  ${PROJECT_SOURCE_DIR}/server/request_headers.cpp
  ${PROJECT_SOURCE_DIR}/server/request_parsing.cpp
)
target_include_directories(motionstyle_parsers_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
find_package(TinyGLTF REQUIRED)
target_link_libraries(motionstyle_parsers_fuzz PUBLIC nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
target_compile_options(motionstyle_parsers_fuzz PUBLIC -g -O1 -fsanitize=fuzzer-no-link,address,undefined)
target_link_options(motionstyle_parsers_fuzz PUBLIC -fsanitize=address,undefined)

foreach(target bvh_reader gltf_reader http_request request_body query_and_headers)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE motionstyle_parsers_fuzz)
  target_compile_options(${target}_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
