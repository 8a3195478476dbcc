# The evaluation harness: simulated sketches and the paper's experiments, above retrieval.
add_library(s2d_evaluation STATIC human_sketch.cpp sketch_gallery.cpp noise_sweep.cpp real_sketches.cpp accuracy.cpp early_database.cpp rebuild.cpp part_similarity.cpp realism.cpp part_recall.cpp bootstrap.cpp)
target_link_libraries(s2d_evaluation PUBLIC s2d_retrieval s2d_session)
s2d_set_warnings(s2d_evaluation)
