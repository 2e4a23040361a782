# `dynlift serve`: the local web server of the interactive page. serve_api turns a request body
# into a scenario and the command line's own JSON (no HTTP); http_server wires it to
# cpp-httplib with the limits and headers; embedded_assets holds the page, compiled in.
#
# The page's files (verify/serve/assets/*) and Debian's Chart.js are embedded at build time
# (embed_assets.cmake): nothing is downloaded, and the built binary serves them from memory.
# A checkout without assets/index.html gets a placeholder page, so the server always has a "/".
# Debian's cpp-httplib is a compiled library whose class layout depends on the defines of its
# build (OpenSSL, zlib, brotli): pkg-config gives them, so the header matches the library.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_file(DYNLIFT_CHARTJS chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH REQUIRED)
find_package(Threads REQUIRED)

file(GLOB DYNLIFT_SERVE_ASSETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/*)
set(_assets "chart.js=${DYNLIFT_CHARTJS}")
set(_has_index OFF)
foreach(_file ${DYNLIFT_SERVE_ASSETS})
  get_filename_component(_name ${_file} NAME)
  if(_name STREQUAL "index.html")
    set(_has_index ON)
  endif()
  list(APPEND _assets "${_name}=${_file}")
endforeach()
if(NOT _has_index)
  set(_placeholder ${CMAKE_CURRENT_BINARY_DIR}/placeholder/index.html)
  file(WRITE ${_placeholder}.in "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>dynlift serve</title></head>\n<body><h1>dynlift serve</h1><p>The page is not built into this binary; the API is at /api/ (docs/serve.md).</p></body></html>\n")
  configure_file(${_placeholder}.in ${_placeholder} COPYONLY)
  list(APPEND _assets "index.html=${_placeholder}")
endif()
set(_asset_files "")
foreach(_pair ${_assets})
  string(REGEX REPLACE "^[^=]*=" "" _path "${_pair}")
  list(APPEND _asset_files ${_path})
endforeach()
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets_data.cc)
# One argument for cmake -P: the pairs joined by "|" (a ";" would split the command line).
string(REPLACE ";" "|" _asset_arg "${_assets}")
add_custom_command(
  OUTPUT ${_generated}
  COMMAND ${CMAKE_COMMAND} "-DOUT=${_generated}" "-DASSETS=${_asset_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the page's assets"
  VERBATIM)

add_library(dynlift_serve STATIC
  embedded_assets.cc
  ${_generated}
  http_server.cc
  serve_api.cc)
target_include_directories(dynlift_serve PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dynlift_serve PUBLIC dynlift_report dynlift_output nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::HTTPLIB)
