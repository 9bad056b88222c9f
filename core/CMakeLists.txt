# The library, in two layers: motionstyle_motion (motion data, no networks, quick to build) and
# motionstyle_core (adds the networks and training, on libtorch). Arrows point one way.
add_library(motionstyle_motion
  motion/analysis.cpp
  motion/base64.cpp
  motion/text_file.cpp
  motion/body_joints.cpp
  motion/bvh_reader.cpp
  motion/bvh_writer.cpp
  motion/channel_layout.cpp
  motion/clip.cpp
  motion/clip_file.cpp
  motion/contacts.cpp
  motion/feature_mirror.cpp
  motion/features.cpp
  motion/gait_loop.cpp
  motion/gltf_reader.cpp
  motion/gltf_writer.cpp
  motion/kinematics.cpp
  motion/local_frame.cpp
  motion/message_text.cpp
  motion/mirror.cpp
  motion/motion_import.cpp
  motion/resample.cpp
  motion/rig_presets.cpp
  motion/rotation.cpp
  motion/skeleton.cpp
  motion/treadmill.cpp
  motion/rig_proportions.cpp
  motion/rest_pose.cpp
  motion/loop.cpp
  motion/up_axis.cpp
  motion/windows.cpp
  metrics/contact_metrics.cpp
  metrics/foot_skating.cpp
  metrics/frechet.cpp
  metrics/motion_fmd.cpp
  metrics/trajectory_error.cpp
  train/dataset.cpp
  train/feature_cache.cpp
)
target_include_directories(motionstyle_motion PUBLIC ${PROJECT_SOURCE_DIR})
# glTF files are parsed by Debian's tinygltf (libtinygltf-dev); answers are written by editing
# the file's own JSON, so nothing else in it changes.
find_package(TinyGLTF REQUIRED)
target_link_libraries(motionstyle_motion PUBLIC Threads::Threads PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
motionstyle_warnings(motionstyle_motion)

add_library(motionstyle_core
  nn/checkpoint.cpp
  nn/contact_net.cpp
  nn/hip_path.cpp
  nn/allocator.cpp
  nn/inference_transformer.cpp
  nn/layers.cpp
  nn/manifold.cpp
  nn/model_bundle.cpp
  nn/model_options.cpp
  nn/precision.cpp
  nn/style_classifier.cpp
  nn/threads.cpp
  nn/transfer_net.cpp
  train/foot_contact_loss.cpp
  train/manifold_probe.cpp
  train/model_report.cpp
  train/model_trainers.cpp
  train/posture_loss.cpp
  train/slow_part.cpp
  train/stride_speed_loss.cpp
  train/style_code_fit.cpp
  train/style_takes.cpp
  train/trainer.cpp
  train/training_set.cpp
  train/transfer_trainer.cpp
)
target_link_libraries(motionstyle_core PUBLIC motionstyle_motion ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS}
                      PRIVATE nlohmann_json::nlohmann_json)
# libtorch's headers are not ours: no -Werror on their warnings.
target_include_directories(motionstyle_core SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS})
target_precompile_headers(motionstyle_core PRIVATE nn/torch_pch.h)
motionstyle_warnings(motionstyle_core)

add_executable(motionstyle-train train/train_main.cpp)
target_link_libraries(motionstyle-train PRIVATE motionstyle_core)
target_precompile_headers(motionstyle-train PRIVATE nn/torch_pch.h)
motionstyle_warnings(motionstyle-train)

# The engine: transfer, interpolation, speed and hip control, contact editing, projection.
add_library(motionstyle_stylize
  stylize/contact_editing.cpp
  stylize/foot_lock.cpp
  stylize/path_correction.cpp
  stylize/posture_refinement.cpp
  stylize/prepared_motion.cpp
  stylize/quality_report.cpp
  stylize/reconstruct.cpp
  stylize/resampled_legs.cpp
  stylize/style_code_file.cpp
  stylize/stylizer.cpp
  stylize/stylizer_impl.cpp
)
target_link_libraries(motionstyle_stylize PUBLIC motionstyle_core)
target_precompile_headers(motionstyle_stylize PRIVATE nn/torch_pch.h)
motionstyle_warnings(motionstyle_stylize)

# The paper's tables on the validation split, next to baselines: above the engine and the
# training data (the engine itself never includes core/train).
add_library(motionstyle_evaluation
  evaluation/adain_baseline.cpp
  evaluation/contact_editing_eval.cpp
  evaluation/eval_pictures.cpp
  evaluation/example_eval.cpp
  evaluation/evaluation.cpp
  evaluation/filmstrip.cpp
  evaluation/named_style_eval.cpp
  evaluation/posture_classifier.cpp
  evaluation/other_rigs.cpp
  evaluation/proportions.cpp
)
target_link_libraries(motionstyle_evaluation PUBLIC motionstyle_stylize)
target_precompile_headers(motionstyle_evaluation PRIVATE nn/torch_pch.h)
motionstyle_warnings(motionstyle_evaluation)

add_executable(motionstyle-eval evaluation/eval_main.cpp)
target_link_libraries(motionstyle-eval PRIVATE motionstyle_evaluation)
target_precompile_headers(motionstyle-eval PRIVATE nn/torch_pch.h)
motionstyle_warnings(motionstyle-eval)
