# The explorer's model: a session over one trajectory (history, checkpoints,
# edits), the camera, the view drawn through render/'s Canvas, the script
# commands and the exports. No GL here: it is tested, scripted and exported
# (Cairo) without a display.

find_package(nlohmann_json 3.10 REQUIRED)

add_library(saltbed_explorer STATIC
  camera.cpp
  explorer_state.cpp
  export.cpp
  history.cpp
  scene_entries.cpp
  script.cpp
  session.cpp
  view_drawing.cpp)
add_library(saltbed::explorer ALIAS saltbed_explorer)
target_include_directories(saltbed_explorer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(saltbed_explorer
  PUBLIC saltbed::core saltbed::render
  PRIVATE saltbed::io saltbed::support nlohmann_json::nlohmann_json saltbed::compile_options)
