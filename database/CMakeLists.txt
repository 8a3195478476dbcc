# The part database: data model, importers, analysis (and, next, the generator, the offline
# build and the .s2db store).
add_library(s2d_database STATIC
  labels.cpp
  model.cpp
  orientation.cpp
  part_cutting.cpp
  import_labeled_off.cpp
  store.cpp
  generator.cpp
  import_gltf.cpp
  default_database.cpp
  view_features.cpp
  light_field.cpp
)
target_link_libraries(s2d_database PUBLIC s2d_engine)
s2d_set_warnings(s2d_database)
