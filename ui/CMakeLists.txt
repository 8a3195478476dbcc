# The s2d command-line tool. (The studio, GLFW + Dear ImGui, will live beside it.)
add_executable(s2d
  cli/main.cpp
  cli/config.cpp
  cli/builtin_meshes.cpp
  cli/cmd_contours.cpp
  cli/cmd_devices.cpp
  cli/cmd_features.cpp
  cli/cmd_build.cpp
  cli/view_build.cpp
  cli/cmd_generate.cpp
  cli/cmd_default_database.cpp
  cli/cmd_query.cpp
  cli/cmd_eval.cpp
  cli/cmd_design.cpp
  cli/progress.cpp
)
target_link_libraries(s2d PRIVATE s2d_engine s2d_database s2d_retrieval s2d_evaluation s2d_session)
target_compile_definitions(s2d PRIVATE S2D_VERSION="${PROJECT_VERSION}")
s2d_set_warnings(s2d)
