# libFuzzer targets, one per reader of outside data (S2D_FUZZ=ON, clang; scripts/fuzz.sh runs
# them). Seeds: corpus/TARGET/; inputs that once broke a reader: regressions/TARGET/.
add_library(s2d_fuzz_support STATIC fuzz_input.cpp fuzz_database.cpp)
target_link_libraries(s2d_fuzz_support PUBLIC s2d_session s2d_build s2d_retrieval s2d_part_database s2d_engine)
s2d_expose_folder(s2d_fuzz_support PUBLIC tests)

set(S2D_FUZZ_TARGETS
  fuzz_off fuzz_obj fuzz_gltf fuzz_glb fuzz_labeled_off fuzz_coseg_seg fuzz_strokes fuzz_svg
  fuzz_line_picture fuzz_label_mapping fuzz_orientation fuzz_s2dv fuzz_s2db fuzz_s2db_sections
  fuzz_session fuzz_design_script fuzz_partnet fuzz_vocabulary_set)
foreach(target IN LISTS S2D_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE s2d_fuzz_support)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  s2d_set_warnings(${target})
endforeach()
add_custom_target(s2d_fuzzers DEPENDS ${S2D_FUZZ_TARGETS})

# The seeds made by s2d's own writers (tests/fuzz/corpus/README.md).
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE s2d_fuzz_support)
s2d_set_warnings(make_seeds)
