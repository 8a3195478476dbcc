# The offline build: label mappings, importers of every source kind, orientation, part
# analysis, the generator, light fields, drawing and describing the views, and the build
# driver that writes a .s2db. Nothing online links it: retrieval, assembly, sessions and the
# studio see only engine/database.
add_library(s2d_build STATIC
  label_mapping.cpp
  orientation.cpp
  part_cutting.cpp
  import_labeled_off.cpp
  import_partnet.cpp
  import_gltf.cpp
  generator.cpp
  generator/shapes.cpp
  generator/chairs.cpp
  generator/tables.cpp
  generator/airplanes.cpp
  generator/birds.cpp
  generator/vases.cpp
  generator/lamps.cpp
  default_database.cpp
  light_field.cpp
  sources.cpp
  source_kinds.cpp
  source_folders.cpp
  shards.cpp
  vocabulary_set.cpp
  part_queue.cpp
  view_build.cpp
  build.cpp
  progressive_build.cpp
)
target_link_libraries(s2d_build PUBLIC s2d_part_database)
s2d_expose_folder(s2d_build PUBLIC database)
s2d_set_warnings(s2d_build)
