# Design sessions: the history of steps, undo and redo, session files, the canvas line
# drawings, pictures and export. Above retrieval and assembly.
add_library(s2d_session STATIC session.cpp steps.cpp session_file.cpp line_drawing.cpp export.cpp step_picture.cpp canvas_picture.cpp canvas_hits.cpp gallery.cpp script.cpp recovery.cpp)
target_link_libraries(s2d_session PUBLIC s2d_retrieval s2d_assembly)
s2d_set_warnings(s2d_session)
