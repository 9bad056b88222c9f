# The client's commands as libraries, so that tests can call them in-process.
add_library(motionstyle_client_lib
  arguments.cpp
  inspect.cpp
  joint_map.cpp
  motion_files.cpp
  request_bodies.cpp
  svg_plot.cpp
)
target_link_libraries(motionstyle_client_lib PUBLIC motionstyle_motion nlohmann_json::nlohmann_json)
motionstyle_warnings(motionstyle_client_lib)

# Talking to servers: single calls, batch jobs and load tests. No libtorch here.
add_library(motionstyle_client_remote
  batch_manifest.cpp
  batch_runner.cpp
  load_command.cpp
  load_generator.cpp
  prometheus_scrape.cpp
  server_pool.cpp
)
target_link_libraries(motionstyle_client_remote PUBLIC motionstyle_client_lib PkgConfig::HTTPLIB Threads::Threads)
motionstyle_warnings(motionstyle_client_remote)

# The clip commands, which can also run the engine (libtorch) in-process with --local.
add_library(motionstyle_client_engine clip_commands.cpp)
target_link_libraries(motionstyle_client_engine PUBLIC motionstyle_client_remote motionstyle_stylize)
motionstyle_warnings(motionstyle_client_engine)

add_executable(motionstyle main.cpp)
target_link_libraries(motionstyle PRIVATE motionstyle_client_engine)
motionstyle_warnings(motionstyle)
