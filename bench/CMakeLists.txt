find_package(benchmark REQUIRED)

# Each GPU stage against its CPU reference, in one run, with the device named in the output.
function(s2d_add_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE s2d_engine benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE S2D_DATASETS_DIR="${S2D_DATASETS_DIR}")
  s2d_set_warnings(${name})
endfunction()

s2d_add_bench(contours_bench)
s2d_add_bench(features_bench)
s2d_add_bench(retrieval_bench)
target_link_libraries(retrieval_bench PRIVATE s2d_evaluation s2d_build)
s2d_add_bench(build_bench)
target_link_libraries(build_bench PRIVATE s2d_build)
s2d_add_bench(assembly_bench)
target_link_libraries(assembly_bench PRIVATE s2d_assembly s2d_build)
