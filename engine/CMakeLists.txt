# The engine: everything the CLI, the studio and the tests share. No window system here.
add_library(s2d_engine STATIC
  gpu/check.cpp
  gpu/validation.cpp
  gpu/context.cpp
  gpu/backend.cpp
  gpu/buffer.cpp
  gpu/device_memory.cpp
  gpu/offscreen.cpp
  gpu/image.cpp
  gpu/pipeline.cpp
  gpu/timer.cpp
  gpu/descriptor_sets.cpp
  geometry/mesh.cpp
  geometry/mesh_io.cpp
  geometry/one_sided.cpp
  geometry/curvature.cpp
  geometry/primitives.cpp
  geometry/curves.cpp
  geometry/sections.cpp
  geometry/lofting.cpp
  geometry/sampling.cpp
  geometry/submesh.cpp
  geometry/point_index.cpp
  geometry/obb.cpp
  geometry/gltf_io.cpp
  geometry/shape_distribution.cpp
  geometry/symmetry.cpp
  contours/view_sphere.cpp
  contours/contour_mesh.cpp
  contours/contour_cpu.cpp
  contours/contour_renderer.cpp
  image/png.cpp
  image/text.cpp
  image/draw.cpp
  render/shaded_cpu.cpp
  render/device_meshes.cpp
  render/shaded_gpu.cpp
  render/shaded_painter.cpp
  features/line_image.cpp
  features/line_picture.cpp
  features/strokes.cpp
  features/svg_sketch.cpp
  features/normalize.cpp
  features/skeleton.cpp
  features/skeleton_gpu.cpp
  features/bit_image.cpp
  features/galf.cpp
  features/feature_backend.cpp
  features/describe.cpp
  features/galf_gpu.cpp
  features/feature_pass_gpu.cpp
  features/vkfft_glue.cpp
  index/vocabulary.cpp
  index/word_search.cpp
  index/tfidf.cpp
  index/inverted_index.cpp
  index/assign_gpu.cpp
  index/score_gpu.cpp
  index/term_index.cpp
  index/vocabulary_file.cpp
  io/atomic_file.cpp
  io/section_file.cpp
  io/json_file.cpp
  faults/injected_faults.cpp
)
s2d_expose_folder(s2d_engine PUBLIC engine)
target_include_directories(s2d_engine PUBLIC "${CMAKE_SOURCE_DIR}/shaders")
target_link_libraries(s2d_engine PUBLIC Vulkan::Vulkan s2d_shaders OpenMP::OpenMP_CXX PkgConfig::STB PkgConfig::FFTW3F PkgConfig::XXHASH PkgConfig::ZSTD PkgConfig::TINYXML2 TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
                                        glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(s2d_engine PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
s2d_set_warnings(s2d_engine)
include(${CMAKE_SOURCE_DIR}/cmake/S2DVkFFT.cmake)
target_include_directories(s2d_engine PRIVATE "${S2D_VKFFT_INCLUDE_DIR}")
# VkFFT's own warnings are not ours to fix.
set_source_files_properties(features/vkfft_glue.cpp PROPERTIES COMPILE_OPTIONS "-w")
