# The client's commands as a library, so that tests can call them in-process.
add_library(motionstyle_client_lib
  inspect.cpp
  joint_map.cpp
  svg_plot.cpp
)
target_link_libraries(motionstyle_client_lib PUBLIC motionstyle_motion nlohmann_json::nlohmann_json)
motionstyle_warnings(motionstyle_client_lib)

# The commands that run the engine (libtorch) in-process, kept out of the library above so that
# the client's quick tests build without it.
add_library(motionstyle_client_engine engine_commands.cpp)
target_link_libraries(motionstyle_client_engine PUBLIC motionstyle_client_lib motionstyle_stylize)
motionstyle_warnings(motionstyle_client_engine)

add_executable(motionstyle main.cpp)
target_link_libraries(motionstyle PRIVATE motionstyle_client_engine)
motionstyle_warnings(motionstyle)
