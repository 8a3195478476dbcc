# Part assembly: fitting, placement (R1-R3), snapping and stitching of chosen parts into a
# design. Reads the database's models; knows nothing of retrieval.
add_library(s2d_assembly STATIC part_transform.cpp canvas.cpp fit.cpp placement.cpp snapping.cpp stitching.cpp assemble.cpp)
target_link_libraries(s2d_assembly PUBLIC s2d_part_database)
s2d_set_warnings(s2d_assembly)
