# The HTTP service over the engine. No libtorch headers here: only the engine's own.

add_library(motionstyle_server
  api_error.cpp
  batcher.cpp
  config.cpp
  cors.cpp
  http_message.cpp
  http_parser.cpp
  http_server.cpp
  json_fields.cpp
  motion_codec.cpp
  prometheus.cpp
  request_headers.cpp
  request_parsing.cpp
  service.cpp
)
target_link_libraries(motionstyle_server PUBLIC motionstyle_stylize nlohmann_json::nlohmann_json spdlog::spdlog)
motionstyle_warnings(motionstyle_server)

add_executable(motionstyle-server main.cpp)
target_link_libraries(motionstyle-server PRIVATE motionstyle_server)
motionstyle_warnings(motionstyle-server)
