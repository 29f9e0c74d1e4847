# The viewer: sww_viewer_logic (plain C++ state, camera, colours, stream timing, step-through,
# the thickness view's data;
# no GL, driven by tests/viewer) and swingwrapper-viewer (GLFW + GLAD + Dear ImGui, owns all GL
# state).

find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# stb (stb_image for the screenshot checks; the imgui package depends on it).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(sww_viewer_logic STATIC
  draw_data.cpp
  edge_lengths.cpp
  file_browser.cpp
  image_stats.cpp
  model_pipeline.cpp
  orbit_camera.cpp
  palette.cpp
  rate_distortion.cpp
  retiler_step_source.cpp
  step_controller.cpp
  stream_demo.cpp
  thickness_view.cpp
  viewer_options.cpp)
target_include_directories(sww_viewer_logic PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sww_viewer_logic PUBLIC sww_core sww_compare glm::glm Threads::Threads
                                              PkgConfig::STB)

# GLSL from shaders/ embedded as string constants (regenerated when a shader changes).
set(sww_shaders
  "${CMAKE_SOURCE_DIR}/shaders/mesh.vert"
  "${CMAKE_SOURCE_DIR}/shaders/mesh.frag"
  "${CMAKE_SOURCE_DIR}/shaders/line.vert"
  "${CMAKE_SOURCE_DIR}/shaders/line.frag")
set(sww_shader_header "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_shaders.h")
add_custom_command(
  OUTPUT "${sww_shader_header}"
  COMMAND "${CMAKE_COMMAND}" "-DSHADERS=${sww_shaders}" "-DOUTPUT=${sww_shader_header}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  DEPENDS ${sww_shaders} "${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake"
  COMMENT "Embedding viewer shaders"
  VERBATIM)

add_executable(swingwrapper-viewer
  gl_resources.cpp
  main.cpp
  renderer.cpp
  screenshot.cpp
  viewer_app.cpp
  viewer_buffers.cpp
  viewer_capture.cpp
  viewer_frame.cpp
  viewer_input.cpp
  viewer_jobs.cpp
  viewer_legends.cpp
  viewer_panels.cpp
  viewer_step_through.cpp
  viewer_thickness.cpp
  viewer_trials.cpp
  "${sww_shader_header}")
target_include_directories(swingwrapper-viewer PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(swingwrapper-viewer PRIVATE sww_viewer_logic sww_glad glfw PkgConfig::IMGUI)

# The GUI smoke tests in tests/viewer run this binary: make the test target depend on it. The
# tests folder is configured after app/, hence the deferred call at the end of the top level.
function(sww_viewer_test_depends)
  if(TARGET sww_viewer_tests)
    add_dependencies(sww_viewer_tests swingwrapper-viewer)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL sww_viewer_test_depends)
