find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(motionstyle_tests
  client/inspect_test.cpp
  core/metrics/contact_metrics_test.cpp
  core/metrics/foot_skating_test.cpp
  core/metrics/frechet_test.cpp
  core/metrics/motion_fmd_test.cpp
  core/metrics/trajectory_error_test.cpp
  core/motion/bvh_reader_test.cpp
  core/motion/bvh_writer_test.cpp
  core/motion/channel_layout_test.cpp
  core/motion/contacts_test.cpp
  core/motion/feature_mirror_test.cpp
  core/motion/features_test.cpp
  core/motion/gait_loop_test.cpp
  core/motion/gltf_test.cpp
  core/motion/kinematics_test.cpp
  core/motion/local_frame_test.cpp
  core/motion/loop_test.cpp
  core/motion/treadmill_test.cpp
  core/motion/mirror_test.cpp
  core/motion/resample_test.cpp
  core/motion/rig_presets_test.cpp
  core/motion/rig_proportions_test.cpp
  core/motion/rotation_test.cpp
  core/motion/skeleton_test.cpp
  core/motion/up_axis_test.cpp
  core/motion/windows_test.cpp
  core/train/dataset_test.cpp
  core/train/feature_cache_test.cpp
)
target_link_libraries(motionstyle_tests PRIVATE motionstyle_client_lib nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(motionstyle_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motionstyle_tests PRIVATE
  MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(motionstyle_tests)
gtest_discover_tests(motionstyle_tests DISCOVERY_TIMEOUT 60)

# Tests of the networks and training: a separate binary so the motion tests build without
# libtorch's headers.
add_executable(motionstyle_nn_tests
  core/nn/bundled_models_test.cpp
  core/nn/checkpoint_test.cpp
  core/nn/inference_transformer_test.cpp
  core/nn/model_bundle_test.cpp
  core/nn/precision_test.cpp
  core/train/manifold_probe_test.cpp
  core/train/posture_loss_test.cpp
  core/train/slow_part_test.cpp
  core/train/stride_speed_loss_test.cpp
  core/train/style_code_fit_test.cpp
  core/train/style_takes_test.cpp
  core/train/training_test.cpp
  core/train/transfer_training_test.cpp
)
target_link_libraries(motionstyle_nn_tests PRIVATE motionstyle_core nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(motionstyle_nn_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motionstyle_nn_tests PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(motionstyle_nn_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/nn/torch_pch.h)
motionstyle_warnings(motionstyle_nn_tests)
gtest_discover_tests(motionstyle_nn_tests DISCOVERY_TIMEOUT 120)

# Tests of the engine on the bundled model. No libtorch headers here: only the engine's own.
add_executable(motionstyle_stylize_tests
  core/evaluation/evaluation_test.cpp
  core/evaluation/example_pairs_test.cpp
  core/evaluation/posture_classifier_test.cpp
  core/evaluation/filmstrip_test.cpp
  core/evaluation/proportions_test.cpp
  core/stylize/editing_test.cpp
  core/stylize/foot_lock_test.cpp
  core/stylize/other_rigs_test.cpp
  core/stylize/path_correction_test.cpp
  core/stylize/posture_refinement_test.cpp
  core/stylize/resampled_legs_test.cpp
  core/stylize/style_code_file_test.cpp
  core/stylize/style_mix_test.cpp
  core/stylize/transfer_test.cpp
)
target_link_libraries(motionstyle_stylize_tests PRIVATE motionstyle_evaluation GTest::gtest GTest::gtest_main)
target_include_directories(motionstyle_stylize_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motionstyle_stylize_tests PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionstyle_warnings(motionstyle_stylize_tests)
gtest_discover_tests(motionstyle_stylize_tests DISCOVERY_TIMEOUT 120)

# Integration tests: the real motionstyle-server on a loopback port, over HTTP.
add_executable(motionstyle_server_tests
  server/batcher_test.cpp
  server/contract_test.cpp
  server/cors_test.cpp
  server/deployment_test.cpp
  server/fuzz_corpus_test.cpp
  server/hardening_test.cpp
  server/http_server_test.cpp
  server/http_parser_test.cpp
  server/request_parsing_test.cpp
  server/round_trip_test.cpp
  server/server_test.cpp
)
target_link_libraries(motionstyle_server_tests PRIVATE motionstyle_server PkgConfig::HTTPLIB GTest::gtest GTest::gtest_main)
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
  # Under the sanitizers gcc 12 warns falsely inside libstdc++'s std::regex (which the contract
  # and deployment tests use to read YAML); warnings are errors here.
  target_compile_options(motionstyle_server_tests PRIVATE -Wno-maybe-uninitialized)
endif()
target_include_directories(motionstyle_server_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motionstyle_server_tests PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           MOTIONSTYLE_SERVER_BINARY="$<TARGET_FILE:motionstyle-server>")
add_dependencies(motionstyle_server_tests motionstyle-server)
motionstyle_warnings(motionstyle_server_tests)
gtest_discover_tests(motionstyle_server_tests DISCOVERY_TIMEOUT 120)

# The client against fake servers of known behaviour and against the real server; the commands
# run as child processes, as a user or a farm runs them.
add_executable(motionstyle_client_tests
  client/batch_manifest_test.cpp
  client/batch_test.cpp
  client/load_test.cpp
  client/remote_commands_test.cpp
  client/server_pool_test.cpp
)
target_link_libraries(motionstyle_client_tests PRIVATE motionstyle_client_remote GTest::gtest GTest::gtest_main)
target_include_directories(motionstyle_client_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(motionstyle_client_tests PRIVATE MOTIONSTYLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           MOTIONSTYLE_SERVER_BINARY="$<TARGET_FILE:motionstyle-server>"
                           MOTIONSTYLE_CLIENT_BINARY="$<TARGET_FILE:motionstyle>")
add_dependencies(motionstyle_client_tests motionstyle-server motionstyle)
motionstyle_warnings(motionstyle_client_tests)
gtest_discover_tests(motionstyle_client_tests DISCOVERY_TIMEOUT 60)

# The page in a real browser (Debian's Chromium, playwright-core) and the contract under the
# linter that API tools run; both come from web/ (scripts/setup.sh installs them).
add_test(NAME WebPage.InChromium COMMAND node --test ${PROJECT_SOURCE_DIR}/web/test/page.test.mjs)
set_tests_properties(WebPage.InChromium PROPERTIES TIMEOUT 300
                     ENVIRONMENT "MOTIONSTYLE_SERVER_BINARY=$<TARGET_FILE:motionstyle-server>")
# three.js's BVHLoader and GLTFLoader (web/node_modules) read the server's answers.
add_test(NAME ThreeJs.LoadsAnswers COMMAND node --test ${PROJECT_SOURCE_DIR}/web/test/loaders.test.mjs)
set_tests_properties(ThreeJs.LoadsAnswers PROPERTIES TIMEOUT 300 ENVIRONMENT "MOTIONSTYLE_BUILD_DIR=${CMAKE_BINARY_DIR}")
# Round trips through Debian's Blender (scripts/setup.sh installs it unless
# MOTIONSTYLE_BLENDER_TESTS=0): its exports restyled and imported back.
find_program(BLENDER_EXECUTABLE blender)
if(BLENDER_EXECUTABLE)
  add_test(NAME Blender.RoundTrips
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender/round_trip.sh ${BLENDER_EXECUTABLE} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Blender.RoundTrips PROPERTIES TIMEOUT 300)
else()
  message(STATUS "blender not found: the Blender round-trip test is left out")
endif()
add_test(NAME OpenApi.PassesRedoclyLint
         COMMAND ${PROJECT_SOURCE_DIR}/web/node_modules/.bin/redocly lint --format=stylish ${PROJECT_SOURCE_DIR}/openapi.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/web)
