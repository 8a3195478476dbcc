s2d_add_shaders(TARGET s2d_shaders SOURCES
  contour_perview.comp.glsl
  contour_segments.comp.glsl
  contour_finish.comp.glsl
  contour_depth.vert.glsl
  contour_lines.vert.glsl
  contour_lines.frag.glsl
  contour_raster_depth.comp.glsl
  contour_raster_lines.comp.glsl
  skeleton_zhang_suen.comp.glsl
  galf_filter.comp.glsl
  galf_magnitude.comp.glsl
  assign_words.comp.glsl
  score_histograms.comp.glsl
  studio_image.vert.glsl
  studio_image.frag.glsl
)
