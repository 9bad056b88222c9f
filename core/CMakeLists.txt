# motionstyle_core: the library. No HTTP in it; core/motion knows nothing of networks.
add_library(motionstyle_core
  motion/analysis.cpp
  motion/body_joints.cpp
  motion/bvh_reader.cpp
  motion/bvh_writer.cpp
  motion/clip.cpp
  motion/contacts.cpp
  motion/feature_mirror.cpp
  motion/features.cpp
  motion/kinematics.cpp
  motion/local_frame.cpp
  motion/mirror.cpp
  motion/resample.cpp
  motion/rotation.cpp
  motion/skeleton.cpp
  motion/windows.cpp
  train/dataset.cpp
  train/feature_cache.cpp
)
target_include_directories(motionstyle_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(motionstyle_core PUBLIC Threads::Threads)
motionstyle_warnings(motionstyle_core)

add_executable(motionstyle-train train/train_main.cpp)
target_link_libraries(motionstyle-train PRIVATE motionstyle_core)
motionstyle_warnings(motionstyle-train)
