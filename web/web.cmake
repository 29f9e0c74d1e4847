# Included by the top-level CMakeLists.txt when SWW_BUILD_WEB is on: builds web/ with emscripten
# as a sub-build in <build>/web (its own toolchain; the native tree's tests use the output in
# <build>/web/dist and the npm package in <build>/web/package). Debian's emscripten runs its
# JavaScript tools with the machine's node, which finds Debian's node-acorn only through
# NODE_PATH.
include(ExternalProject)
set(SWW_EMSCRIPTEN_NODE_PATH "/usr/share/nodejs" CACHE PATH
    "NODE_PATH for emscripten's tools (where node-acorn is)")
set(SWW_WEB_DIST "${CMAKE_BINARY_DIR}/web/dist")
set(sww_web_env ${CMAKE_COMMAND} -E env "NODE_PATH=${SWW_EMSCRIPTEN_NODE_PATH}")
ExternalProject_Add(sww_web
  SOURCE_DIR "${CMAKE_SOURCE_DIR}/web"
  BINARY_DIR "${CMAKE_BINARY_DIR}/web"
  CONFIGURE_COMMAND ${sww_web_env} ${SWW_EMCMAKE} ${CMAKE_COMMAND} -S <SOURCE_DIR> -B <BINARY_DIR>
                    -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWW_VERSION=${PROJECT_VERSION}
  BUILD_COMMAND ${sww_web_env} ${CMAKE_COMMAND} --build <BINARY_DIR>
  INSTALL_COMMAND ""
  BUILD_ALWAYS TRUE
  USES_TERMINAL_BUILD TRUE)
