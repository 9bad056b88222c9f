# The HTTP service over the engine. No libtorch headers here: only the engine's own.

# The contract and the revision, embedded (server/build_info.h); re-generated when openapi.yaml
# changes. The revision is the one at configure time.
file(READ ${PROJECT_SOURCE_DIR}/openapi.yaml MOTIONSTYLE_OPENAPI_TEXT)
# A tree without .git (the container build's context) is told it: -DMOTIONSTYLE_REVISION=...
set(MOTIONSTYLE_REVISION "" CACHE STRING "The revision /version reports, where git cannot say")
if(MOTIONSTYLE_REVISION)
  set(MOTIONSTYLE_GIT_REVISION ${MOTIONSTYLE_REVISION})
else()
  execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                  OUTPUT_VARIABLE MOTIONSTYLE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
if(NOT MOTIONSTYLE_GIT_REVISION)
  set(MOTIONSTYLE_GIT_REVISION unknown)
endif()
configure_file(build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/openapi.yaml)

add_library(motionstyle_server
  ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
  api_error.cpp
  batcher.cpp
  config.cpp
  cors.cpp
  http_message.cpp
  http_parser.cpp
  http_server.cpp
  json_fields.cpp
  motion_codec.cpp
  process_memory.cpp
  prometheus.cpp
  request_headers.cpp
  request_parsing.cpp
  service.cpp
  startup_timeline.cpp
  static_site.cpp
)
target_link_libraries(motionstyle_server PUBLIC motionstyle_stylize nlohmann_json::nlohmann_json spdlog::spdlog)
motionstyle_warnings(motionstyle_server)

add_executable(motionstyle-server main.cpp)
target_link_libraries(motionstyle-server PRIVATE motionstyle_server)
motionstyle_warnings(motionstyle-server)
