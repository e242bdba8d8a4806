# The explorer's window and headless runner: the ImGui panels over the
# explorer model, on the GL layer. Linked into the saltbed program as the
# view command.

add_library(saltbed_viewer_app STATIC
  explorer_ui.cpp
  run_viewer.cpp)
add_library(saltbed::viewer_app ALIAS saltbed_viewer_app)
target_include_directories(saltbed_viewer_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(saltbed_viewer_app
  PUBLIC saltbed::explorer saltbed::viewer_gl
  PRIVATE saltbed::support saltbed::compile_options)
