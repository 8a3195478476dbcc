# The studio: GLFW + Dear ImGui (Debian's libimgui-dev, with its GLFW and Vulkan backends) on
# the engine's Vulkan device.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(s2d_studio STATIC studio/vulkan_window.cpp studio/texture.cpp studio/shaded_panel.cpp studio/image_pipeline.cpp studio/input_script.cpp studio/retrieval_worker.cpp studio/database_updates.cpp studio/stroke_input.cpp studio/background_task.cpp studio/imgui_layer.cpp studio/frame_stats.cpp studio/shortcuts.cpp studio/canvas_layer.cpp studio/design_view.cpp studio/gallery_view.cpp studio/input_player.cpp studio/bench_scene.cpp studio/panels.cpp studio/studio_session.cpp studio/studio.cpp)
target_link_libraries(s2d_studio PUBLIC s2d_session PkgConfig::GLFW3 PkgConfig::IMGUI)
s2d_expose_folder(s2d_studio PUBLIC ui)
s2d_set_warnings(s2d_studio)

# The input of the stage benchmarks, shared by `s2d bench` and bench/features_bench.
add_library(s2d_stage_input STATIC cli/bench/stage_input.cpp)
target_link_libraries(s2d_stage_input PUBLIC s2d_engine s2d_build)
s2d_expose_folder(s2d_stage_input PUBLIC ui)
s2d_set_warnings(s2d_stage_input)

# The s2d command-line tool.
add_executable(s2d
  cli/main.cpp
  cli/config.cpp
  cli/builtin_meshes.cpp
  cli/cmd_contours.cpp
  cli/cmd_devices.cpp
  cli/cmd_features.cpp
  cli/cmd_build.cpp
  cli/build_options.cpp
  cli/cmd_shards.cpp
  cli/cmd_generate.cpp
  cli/cmd_default_database.cpp
  cli/cmd_query.cpp
  cli/cmd_eval.cpp
  cli/cmd_realism.cpp
  cli/cmd_design.cpp
  cli/cmd_studio.cpp
  cli/progress.cpp
  cli/cmd_bench.cpp
  cli/bench/peak.cpp
  cli/bench/stages.cpp
  cli/bench/report.cpp
  cli/bench/plot.cpp
)
target_link_libraries(s2d PRIVATE s2d_engine s2d_build s2d_retrieval s2d_evaluation s2d_session s2d_studio s2d_stage_input)
target_compile_definitions(s2d PRIVATE S2D_VERSION="${PROJECT_VERSION}")
s2d_set_warnings(s2d)
