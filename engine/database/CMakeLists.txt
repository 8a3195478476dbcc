# The part database as the online side reads it: classes and labels, the model of parts, the
# build's meta, the matching data and the .s2db file. The offline build (importers, generator,
# analysis, drawing the views) is database/, above this and never below it.
add_library(s2d_part_database STATIC labels.cpp model.cpp meta.cpp view_data.cpp store.cpp growing_database.cpp)
target_link_libraries(s2d_part_database PUBLIC s2d_engine)
s2d_set_warnings(s2d_part_database)
