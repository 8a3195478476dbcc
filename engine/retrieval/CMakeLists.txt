# Retrieval reads the database's data, so it is its own library above s2d_part_database.
add_library(s2d_retrieval STATIC retrieval.cpp suggestions.cpp sketch_encoder.cpp whole_object.cpp whole_object_cache.cpp)
target_link_libraries(s2d_retrieval PUBLIC s2d_part_database)
s2d_set_warnings(s2d_retrieval)
