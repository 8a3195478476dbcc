find_package(GTest REQUIRED)
include(GoogleTest)

add_library(s2d_test_support STATIC support/gpu_test.cpp support/test_meshes.cpp support/image_compare.cpp)
target_link_libraries(s2d_test_support PUBLIC s2d_engine s2d_build s2d_retrieval s2d_assembly s2d_session s2d_evaluation GTest::gtest)
s2d_expose_folder(s2d_test_support PUBLIC tests)
target_compile_definitions(s2d_test_support PUBLIC S2D_DATASETS_DIR="${S2D_DATASETS_DIR}" S2D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# One test program per stage; every test runs under the validation layer (support/gpu_test.h).
# LABELS: CTest labels for its tests ("threads": what scripts/sanitize.sh thread runs).
function(s2d_add_test name)
  cmake_parse_arguments(ARG "" "" "LABELS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE s2d_test_support GTest::gtest_main)
  s2d_set_warnings(${name})
  set(labels "")
  if(ARG_LABELS)
    set(labels LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime" ${labels})
endfunction()

# A program whose tests share one expensive fixture (a corpus it builds) runs as one CTest
# test, so the fixture is built once.
function(s2d_add_test_program name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE s2d_test_support GTest::gtest_main)
  s2d_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
endfunction()

s2d_add_test(gpu_context_test)
s2d_add_test(geometry_mesh_io_test)
s2d_add_test(geometry_curvature_test)
s2d_add_test(geometry_lofting_test)
s2d_add_test(evaluation_realism_test)
s2d_add_test(evaluation_recall_test)
s2d_add_test(contours_view_sphere_test)
s2d_add_test(contours_render_test)
s2d_add_test(features_test)
s2d_add_test_program(index_test)
# The longest test programs start first: a clean tree has no timings of its own for CTest to
# order by, and in number order they started late in CI's ASan job and ran on past the rest.
set_tests_properties(index_test PROPERTIES COST 1000)
s2d_add_test(index_gpu_test)
s2d_add_test(database_import_test)
s2d_add_test(database_store_test)
s2d_add_test(database_generator_test)
s2d_add_test(database_sources_test)
s2d_add_test(database_partnet_test)
s2d_add_test(database_shards_test)
s2d_add_test(database_progressive_test LABELS threads)
s2d_add_test(view_build_gpu_test)
s2d_add_test_program(describe_test)
s2d_add_test(hostile_input_test)
s2d_add_test(render_shaded_test)
s2d_add_test(render_shaded_gpu_test)
s2d_add_test_program(retrieval_test)
s2d_add_test_program(assembly_test)
s2d_add_test_program(session_test)
s2d_add_test(studio_input_test)
target_link_libraries(studio_input_test PRIVATE s2d_studio)
s2d_add_test(studio_background_test LABELS threads)
target_link_libraries(studio_background_test PRIVATE s2d_studio)
s2d_add_test(studio_retrieval_worker_test LABELS threads)
target_link_libraries(studio_retrieval_worker_test PRIVATE s2d_studio)

file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/xdg-runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/xdg-runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)

# Every embedded SPIR-V module passes spirv-val.
get_property(spirv_files GLOBAL PROPERTY S2D_SPIRV_FILES)
foreach(spv IN LISTS spirv_files)
  get_filename_component(module "${spv}" NAME_WE)
  get_filename_component(stage_ext "${spv}" NAME)
  add_test(NAME spirv_val.${stage_ext} COMMAND ${SPIRV_VAL} --target-env vulkan1.2 "${spv}")
endforeach()

# The command-line tool: exit codes and messages, run as a user would.
set(expect "${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.cmake")
function(s2d_cli_test name expected_exit regex)
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=${expected_exit} "-DEXPECT_REGEX=${regex}"
           "-DCOMMAND=$<TARGET_FILE:s2d>;${ARGN}" -P "${expect}")
  # The commands' cache (whole-object drawings) goes in the build tree, never the user's.
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT
                       "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")
endfunction()
set(cli_out "${CMAKE_BINARY_DIR}/cli-test-output")
set(fixtures "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
s2d_cli_test(version 0 "s2d [0-9]+\\.[0-9]+\\.[0-9]+" --version)
s2d_cli_test(help 0 "contours" --help)
s2d_cli_test(no_subcommand 106 "subcommand" )
s2d_cli_test(contours_builtin 0 "8 views of 64x64" contours builtin:torus --views 8 --size 64 --out ${cli_out}/torus)
s2d_cli_test(contours_one_view 0 "1 views of 96x96" contours builtin:vase --view 3 --size 96 --out ${cli_out}/vase)
s2d_cli_test(contours_cpu 0 "on the CPU" contours builtin:sphere --views 4 --size 64 --backend cpu --out ${cli_out}/cpu)
s2d_cli_test(contours_auto 0 "4 views of 64x64 on " contours builtin:sphere --views 4 --size 64 --backend auto --out ${cli_out}/auto)
s2d_cli_test(contours_bad_backend 1 "--backend: unknown backend 'metal' \\(auto, vulkan, cpu\\)" contours builtin:sphere --backend metal --out ${cli_out}/x)
s2d_cli_test(contours_missing_file 1 "missing\\.off: cannot open file" contours ${fixtures}/missing.off --out ${cli_out}/x)
s2d_cli_test(contours_bad_index 1 "out_of_range\\.off:8: vertex index 9 out of range" contours ${fixtures}/out_of_range.off --out ${cli_out}/x)
s2d_cli_test(contours_unknown_builtin 1 "unknown builtin mesh" contours builtin:teapot --out ${cli_out}/x)
s2d_cli_test(contours_bad_view 1 "--view 9 is not below --views 4" contours builtin:sphere --views 4 --view 9 --out ${cli_out}/x)
s2d_cli_test(contours_unwritable 1 "cannot create output folder" contours builtin:sphere --views 2 --out /proc/s2d-not-here)
s2d_cli_test(devices 0 "llvmpipe|[0-9]: " devices)
if(EXISTS "${S2D_DATASETS_DIR}/labeled-psb")
  s2d_cli_test(build_psb 0 "wrote .*psb\\.s2db" build ${S2D_DATASETS_DIR}/labeled-psb --limit 2 --views 0 --out ${cli_out}/psb.s2db)
  s2d_cli_test(info_psb 0 "chair \\(chairs\\+tables\\): 2 models" info ${cli_out}/psb.s2db)
  set_tests_properties(cli.build_psb PROPERTIES FIXTURES_SETUP cli.build_psb)
  set_tests_properties(cli.info_psb PROPERTIES FIXTURES_REQUIRED cli.build_psb)
endif()
# The sources a user has: the real COSEG sample, and a Labeled PSB folder with only Chair/ and
# Table/ (links made here to the real category folders).
if(EXISTS "${S2D_DATASETS_DIR}/labeled-psb")
  # Four real chairs and tables against a 12-model default collection: a row per class.
  s2d_cli_test(realism_psb 0 "\\| chair \\| 4 \\| 3 \\|.*\\| table \\| 4 \\| 2 \\|.*realism of 8 real models against 12 candidates"
               realism ${S2D_DATASETS_DIR}/labeled-psb --categories Chair,Table --limit 4 --count 12 --samples 256 --out ${cli_out}/realism)
endif()
s2d_cli_test(realism_nothing_to_compare 1 "no-such-folder" realism ${cli_out}/no-such-folder --count 12 --out ${cli_out}/realism-bad)
if(EXISTS "${S2D_DATASETS_DIR}/coseg-chairs-sample")
  s2d_cli_test(build_coseg 0 "coseg-chairs-sample: 5 models \\(coseg\\).*wrote .*coseg\\.s2db" build ${S2D_DATASETS_DIR}/coseg-chairs-sample --out ${cli_out}/coseg.s2db --views 12 --vocab 64)
  s2d_cli_test(info_coseg 0 "chair \\(chairs\\+tables\\): 5 models; parts:.* back 4 legs 5 seat 5.*vocabularies: sketch 64" info ${cli_out}/coseg.s2db)
  set_tests_properties(cli.build_coseg PROPERTIES FIXTURES_SETUP cli.build_coseg)
  set_tests_properties(cli.info_coseg PROPERTIES FIXTURES_REQUIRED cli.build_coseg)
endif()
# The sharded build through a single-node Slurm cluster the test starts.
add_test(NAME slurm.sharded_build COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sharded_build.sh $<TARGET_FILE:s2d> ${CMAKE_SOURCE_DIR} ${cli_out}/slurm)
set_tests_properties(slurm.sharded_build PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 1200 ENVIRONMENT
                     "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")
# The one real PartNet shape of the sample, a mug: a vase with body and handle when asked for.
if(EXISTS "${S2D_DATASETS_DIR}/partnet-sample/8554")
  s2d_cli_test(build_partnet_mug 0 "partnet-sample: 1 models \\(partnet\\).*wrote .*partnet\\.s2db" build ${S2D_DATASETS_DIR}/partnet-sample --categories Mug --class vase --views 0 --out ${cli_out}/partnet.s2db)
  s2d_cli_test(build_partnet_mug_unasked 1 "none of a category s2d can import \\(Chair, Table, Lamp, Vase\\); found 1 Mug \\(import one as a class with --categories NAME --class CLASS\\)" build ${S2D_DATASETS_DIR}/partnet-sample --views 0 --out ${cli_out}/x.s2db)
endif()
if(EXISTS "${S2D_DATASETS_DIR}/labeled-psb")
  set(psb_subset "${CMAKE_BINARY_DIR}/psb-chair-table")
  file(MAKE_DIRECTORY "${psb_subset}")
  foreach(category Chair Table)
    if(NOT EXISTS "${psb_subset}/${category}")
      file(CREATE_LINK "${S2D_DATASETS_DIR}/labeled-psb/${category}" "${psb_subset}/${category}" SYMBOLIC)
    endif()
  endforeach()
  s2d_cli_test(build_psb_subset 0 "psb-chair-table: 4 models \\(labeled-psb\\)" build ${psb_subset} --limit 2 --views 0 --out ${cli_out}/psb-subset.s2db)
  s2d_cli_test(info_psb_subset 0 "chair \\(chairs\\+tables\\): 2 models.*table \\(chairs\\+tables\\): 2 models" info ${cli_out}/psb-subset.s2db)
  set_tests_properties(cli.build_psb_subset PROPERTIES FIXTURES_SETUP cli.build_psb_subset)
  set_tests_properties(cli.info_psb_subset PROPERTIES FIXTURES_REQUIRED cli.build_psb_subset)
  s2d_cli_test(build_psb_missing_category 1 "Airplane: no such category folder \\(present: Chair, Table\\)" build ${psb_subset} --categories Airplane --views 0 --out ${cli_out}/x.s2db)
endif()
s2d_cli_test(build_backend_unknown 1 "--backend: unknown backend 'metal' \\(auto, vulkan, cpu\\)" build ${fixtures} --backend metal --out ${cli_out}/x.s2db)
s2d_cli_test(build_class_unknown 1 "--class 'sofa': no such class" build ${fixtures} --class sofa --out ${cli_out}/x.s2db)

# The layout (.clang-format): every C++ file of the tree in it, and the check catches one that is not.
find_program(S2D_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(S2D_CLANG_FORMAT)
  add_test(NAME format.check COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DCLANG_FORMAT=${S2D_CLANG_FORMAT} -P ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.cmake)
  add_test(NAME format.catches_unformatted COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1
           "-DEXPECT_REGEX=engine/bad.cpp: not in the layout of .clang-format.*1 of 1 files are not formatted"
           "-DCOMMAND=${CMAKE_COMMAND};-DROOT=${fixtures}/format_violation;-DCLANG_FORMAT=${S2D_CLANG_FORMAT};-DSTYLE_FILE=${CMAKE_SOURCE_DIR}/.clang-format;-P;${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.cmake" -P "${expect}")
else()
  add_test(NAME format.check COMMAND ${CMAKE_COMMAND} -E echo "clang-format is not installed: scripts/install-test-tools.sh installs clang-format-14")
  set_tests_properties(format.check PROPERTIES WILL_FAIL TRUE)
endif()

# The tiers (docs/architecture.md): the real tree is clean, and the check catches a tree that is not.
add_test(NAME layering.tree COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake)
add_test(NAME layering.catches_violations COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1
         "-DEXPECT_REGEX=engine/retrieval/bad.cpp:2: engine/ includes a header of database/.*engine/geometry/bad.cpp:2: engine/geometry includes a room above it.*database/bad.cpp:1: reads the environment.*the studio links s2d_build.*5 layering violation"
         "-DCOMMAND=${CMAKE_COMMAND};-DROOT=${fixtures}/layering_violation;-P;${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.cmake" -P "${expect}")

s2d_cli_test(generate 0 "generated 12 models" generate --count 12 --out ${cli_out}/generated)
s2d_cli_test(build_generated 0 "views, features and vocabularies" build ${cli_out}/generated --views 4 --size 128 --vocab 24 --out ${cli_out}/generated.s2db)
s2d_cli_test(info_generated 0 "vocabularies: sketch 24, detail 24, style 24 words.*matching data: XXH3 [0-9a-f]+.*build: import and analysis [0-9.]+ s \\([0-9.]+ cores\\);.*drawings for the vocabularies [0-9.]+ s.*k-means [0-9.]+ s \\([0-9.]+ cores\\); every part.s words [0-9.]+ s" info ${cli_out}/generated.s2db --sheet ${cli_out}/generated-sheet.png)
set_tests_properties(cli.build_generated PROPERTIES FIXTURES_SETUP cli.build_generated)
set_tests_properties(cli.info_generated PROPERTIES FIXTURES_REQUIRED cli.build_generated)
s2d_cli_test(query_generated 0 " 1  chair-[0-9]+ +back +score" query ${cli_out}/generated.s2db --class chair --label back --sketch ${fixtures}/chair_back_strokes.json --view 0,10 --placed chair-0001:seat --gallery ${cli_out}/gallery.png --suggest 2)
s2d_cli_test(query_bad_label 1 "'cushion' is no chair label" query ${cli_out}/generated.s2db --class chair --label cushion --sketch ${fixtures}/chair_back_strokes.json)
s2d_cli_test(query_bad_view 1 "--view '10,200': expected AZIMUTH,ELEVATION" query ${cli_out}/generated.s2db --class chair --label back --sketch ${fixtures}/chair_back_strokes.json --view 10,200)
s2d_cli_test(query_bad_placed 1 "no model named generated/nothing" query ${cli_out}/generated.s2db --class chair --label back --sketch ${fixtures}/chair_back_strokes.json --placed generated/nothing:seat)
s2d_cli_test(query_empty_sketch 1 "empty_strokes\\.json: the sketch is empty" query ${cli_out}/generated.s2db --class chair --label back --sketch ${fixtures}/empty_strokes.json)
s2d_cli_test(eval_generated 0 "chairs\\+tables \\| [0-9]+ \\|.*95% CI.*\\| chair \\| 1 \\| [0-9]+ \\| [0-9.]+ / [0-9.]+ / [0-9]+ / [0-9]+ \\|.*retrieval median" eval ${cli_out}/generated.s2db --scenarios 3 --designs 1 --out ${cli_out}/eval)
s2d_cli_test(query_whole 0 " 1  (chair|table)-[0-9]+ +(chair|table) +score" query ${cli_out}/generated.s2db --class chair --whole --sketch ${fixtures}/chair_back_strokes.json --view 0,10 --gallery ${cli_out}/whole.png)
# The second run reads the first's whole-model drawings from the cache.
s2d_cli_test(query_whole_cached 0 "whole-model drawings of view [0-9]+ read from the cache" query ${cli_out}/generated.s2db --class chair --whole --sketch ${fixtures}/chair_back_strokes.json --view 0,10)
set_tests_properties(cli.query_whole PROPERTIES FIXTURES_SETUP cli.query_whole)
set_tests_properties(cli.query_whole_cached PROPERTIES FIXTURES_REQUIRED cli.query_whole)
s2d_cli_test(query_no_label 1 "--label is needed" query ${cli_out}/generated.s2db --class chair --sketch ${fixtures}/chair_back_strokes.json)
set_tests_properties(cli.query_whole cli.query_no_label PROPERTIES FIXTURES_REQUIRED cli.build_generated)
s2d_cli_test(eval_noise_sweep 0 "\\| chair \\| 0.00 \\| 1 \\| [0-9.]+ \\| [0-9.]+ \\| [-+][0-9.]+ .*\\| chair \\| 1.50 \\| 1 \\|" eval ${cli_out}/generated.s2db --scenarios 2 --designs 1 --noise-sweep 0,1.5 --out ${cli_out}/eval-sweep)
s2d_cli_test(eval_bad_noise 105 "--noise: Value 9 not in range" eval ${cli_out}/generated.s2db --noise 9 --out ${cli_out}/eval-bad)
s2d_cli_test(eval_real_sketches 0 "\\| chair \\| 1 \\| [0-9.]+ \\|.*\\| table \\| 1 \\| [0-9.]+ \\|.*\\| airplane \\| 1 \\| [0-9.]+ \\|.*chairs\\+tables \\| 2 \\| [0-9.]+ \\|.*skipped: cup" eval ${cli_out}/generated.s2db --scenarios 2 --designs 1 --sketches ${fixtures}/sketch-folders --out ${cli_out}/eval-real)
s2d_cli_test(eval_real_sketches_bad_view 1 "--sketch-view 'up': expected AZIMUTH,ELEVATION" eval ${cli_out}/generated.s2db --scenarios 2 --designs 1 --sketches ${fixtures}/sketch-folders --sketch-view up --out ${cli_out}/eval-real-bad)
s2d_cli_test(eval_recall 0 "part recall:.*\\| chair \\| 0.0 \\| [0-9]+ \\| [0-9]+ \\| [0-9.]+ \\([0-9.]+-[0-9.]+\\) \\|.*\\| lamp \\| 1.0 \\|.*wrote" eval ${cli_out}/generated.s2db --recall-only --recall-parts 3 --recall-noise 0,1 --out ${cli_out}/eval-recall)
s2d_cli_test(eval_recall_bad_noise 105 "--recall-noise: Value 7 not in range" eval ${cli_out}/generated.s2db --recall-only --recall-noise 0,7 --out ${cli_out}/eval-recall-bad)
set_tests_properties(cli.eval_generated cli.eval_noise_sweep cli.eval_bad_noise cli.eval_recall cli.eval_recall_bad_noise cli.eval_real_sketches cli.eval_real_sketches_bad_view PROPERTIES FIXTURES_REQUIRED cli.build_generated)
set_tests_properties(cli.query_generated cli.query_bad_label cli.query_bad_view cli.query_bad_placed cli.query_empty_sketch PROPERTIES FIXTURES_REQUIRED cli.build_generated)
set_tests_properties(cli.generate PROPERTIES FIXTURES_SETUP cli.generate)
set_tests_properties(cli.build_generated PROPERTIES FIXTURES_REQUIRED cli.generate)
add_test(NAME cli.reproducible_build COMMAND ${CMAKE_COMMAND} "-DS2D=$<TARGET_FILE:s2d>" "-DSOURCE=${cli_out}/generated"
         "-DOUT=${cli_out}/reproducible" -P "${CMAKE_CURRENT_SOURCE_DIR}/cli/reproducible_build.cmake")
set_tests_properties(cli.reproducible_build PROPERTIES FIXTURES_REQUIRED cli.generate ENVIRONMENT
                     "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")
s2d_cli_test(generate_unwritable 1 "cannot create output folder" generate --count 6 --out /proc/s2d-not-here)
s2d_cli_test(features_unwritable 1 "cannot create output folder" features ${fixtures}/chair_back_strokes.json --out /proc/s2d-not-here)
s2d_cli_test(generate_bad_count 1 "--count must be at least 6" generate --count 2 --out ${cli_out}/x)
s2d_cli_test(build_unknown_source 1 "fixtures: not a source s2d can build from" build ${fixtures} --out ${cli_out}/x.s2db)
s2d_cli_test(info_not_a_database 1 "chair_back_strokes\\.json: not an s2d S2DB file" info ${fixtures}/chair_back_strokes.json)
s2d_cli_test(features_strokes 0 "features \\([0-9]+ empty patches dropped\\)" features ${fixtures}/chair_back_strokes.json --out ${cli_out}/features)
s2d_cli_test(features_vulkan 0 "backends: thin vulkan, gabor vulkan, assign vulkan" features ${fixtures}/chair_back_strokes.json --backend vulkan --out ${cli_out}/features_vulkan)
s2d_cli_test(features_auto 0 "backends: thin (cpu|vulkan) \\(cpu [0-9.]+, vulkan [0-9.]+ ms/image\\)" features ${fixtures}/chair_back_strokes.json --backend auto --out ${cli_out}/features_auto)
s2d_cli_test(features_empty_strokes 1 "empty_strokes\\.json: the sketch is empty" features ${fixtures}/empty_strokes.json --out ${cli_out}/x)
s2d_cli_test(features_nan_strokes 1 "nan_strokes\\.json: stroke 1: point 2: must be \\[x, y\\], two numbers \\(NaN is not one\\)" features ${fixtures}/nan_strokes.json --out ${cli_out}/x)
s2d_cli_test(features_nan_literal 1 "nan_literal_strokes\\.json: not valid JSON.*line 1, column" features ${fixtures}/nan_literal_strokes.json --out ${cli_out}/x)
s2d_cli_test(design_script 0 "design: [0-9]+ parts; wrote" design ${cli_out}/generated.s2db --script ${fixtures}/design_script.json --out ${cli_out}/design)
s2d_cli_test(design_replay 0 "design: [0-9]+ parts; wrote" design ${cli_out}/generated.s2db --script ${cli_out}/design/session.json --out ${cli_out}/design-replay --no-pictures)
add_test(NAME cli.design_replay_identical COMMAND ${CMAKE_COMMAND} -E compare_files ${cli_out}/design/session.json ${cli_out}/design-replay/session.json)
s2d_cli_test(design_not_a_script 1 "chair_back_strokes\\.json: not a design script" design ${cli_out}/generated.s2db --script ${fixtures}/chair_back_strokes.json --out ${cli_out}/x)
s2d_cli_test(design_bad_step 1 "bad_design_script\\.json: script step 2 \\(label\\): 'wings' is no chair label" design ${cli_out}/generated.s2db --script ${fixtures}/bad_design_script.json --out ${cli_out}/x)
# The step pictures and exports painted by the Vulkan renderer (validation layer on), and a renderer that does not exist.
s2d_cli_test(design_vulkan_pictures 0 "pictures painted by vulkan.*, with outlines.*design: [0-9]+ parts; wrote" design ${cli_out}/generated.s2db
             --script ${fixtures}/design_script.json --out ${cli_out}/design-vulkan --renderer vulkan --outlines)
s2d_cli_test(design_bad_renderer 1 "--renderer: unknown backend 'opengl' \\(auto, vulkan, cpu\\)" design ${cli_out}/generated.s2db
             --script ${fixtures}/design_script.json --out ${cli_out}/x --renderer opengl)
s2d_cli_test(design_unwritable 1 "cannot create output folder" design ${cli_out}/generated.s2db --script ${fixtures}/design_script.json --out /proc/s2d-not-here)
# Several scripts in one run: each design in its own folder, named after its script.
s2d_cli_test(design_two_scripts 0 "wrote .*/designs/design_script/design\\.\\{glb.*wrote .*/designs/demo-vase/design\\.\\{glb" design ${cli_out}/generated.s2db
             --script ${fixtures}/design_script.json --script ${CMAKE_SOURCE_DIR}/ui/demos/demo-vase.json --out ${cli_out}/designs --no-pictures)
set_tests_properties(cli.design_script cli.design_not_a_script cli.design_bad_step cli.design_two_scripts cli.design_vulkan_pictures cli.design_bad_renderer
                     PROPERTIES FIXTURES_REQUIRED cli.build_generated)
set_tests_properties(cli.design_script PROPERTIES FIXTURES_SETUP cli.design_script)
set_tests_properties(cli.design_replay PROPERTIES FIXTURES_REQUIRED cli.design_script)
set_tests_properties(cli.design_replay PROPERTIES FIXTURES_SETUP cli.design_replay)
set_tests_properties(cli.design_replay_identical PROPERTIES FIXTURES_REQUIRED cli.design_replay)
# The exported glTF files against the Khronos glTF Validator (installed by scripts/install-test-tools.sh).
set(S2D_GLTF_VALIDATOR_DIR "${CMAKE_SOURCE_DIR}/.cache/gltf-validator" CACHE PATH "where npm installed gltf-validator")
add_test(NAME gltf_validator COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_gltf.sh" ${cli_out}/design/chair.glb ${cli_out}/design/chair.gltf
                                     ${cli_out}/design/design.glb)
set_tests_properties(gltf_validator PROPERTIES FIXTURES_REQUIRED cli.design_script SKIP_RETURN_CODE 77
                     ENVIRONMENT "S2D_GLTF_VALIDATOR_DIR=${S2D_GLTF_VALIDATOR_DIR}")
# The studio in a real window under Xvfb, validation layer on: a scripted session
# (tests/fixtures/studio_input.json) with screenshots, exports and the session file; then its
# screenshots checked, its glb validated, and its session replayed headlessly to the same file.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME studio.session COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_REGEX=studio: [0-9]+ frames, median [0-9.]+ ms, [1-9][0-9]* swapchain rebuilds"
         "-DCOMMAND=${XVFB_RUN};-a;-s;-screen 0 1400x900x24;$<TARGET_FILE:s2d>;studio;${cli_out}/generated.s2db;--input;${fixtures}/studio_input.json;--out;${cli_out}/studio;--frame-stats;${cli_out}/studio/frames.json"
         -P "${expect}")
set_tests_properties(studio.session PROPERTIES FIXTURES_REQUIRED cli.build_generated ENVIRONMENT
                     "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")
# Strokes from events, not from frames: 20 strokes sent in real time 30 ms apart while every
# frame takes 50 ms are recorded whole.
# A scripted studio run under Xvfb on the test database, validation layer on: the fixture's
# input, the output folder, the exit line to expect, then any other studio options.
function(s2d_studio_test name input out regex)
  add_test(NAME studio.${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_REGEX=${regex}"
           "-DCOMMAND=${XVFB_RUN};-a;-s;-screen 0 1400x900x24;$<TARGET_FILE:s2d>;studio;${cli_out}/generated.s2db;--input;${fixtures}/${input};--out;${cli_out}/${out};${ARGN}"
           -P "${expect}")
  set_tests_properties(studio.${name} PROPERTIES FIXTURES_REQUIRED cli.build_generated ENVIRONMENT
                       "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")
endfunction()
s2d_studio_test(timed_strokes studio_timed_strokes.json studio-timed "studio: [0-9]+ frames" --slow-frames 50)
add_test(NAME studio.timed_strokes_whole COMMAND ${CMAKE_COMMAND} -DSESSION=${cli_out}/studio-timed/studio-session.json -DSTROKES=20 -DPOINTS=15
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_timed_strokes.cmake)
set_tests_properties(studio.timed_strokes PROPERTIES FIXTURES_SETUP studio.timed_strokes)
set_tests_properties(studio.timed_strokes_whole PROPERTIES FIXTURES_REQUIRED studio.timed_strokes)
# Replace in one action: the studio's replace button, then a candidate: one replace step,
# replayed headlessly to the same session.
s2d_studio_test(replace studio_replace.json studio-replace "studio: [0-9]+ frames")
add_test(NAME studio.replace_step COMMAND ${CMAKE_COMMAND} -DSESSION=${cli_out}/studio-replace/studio-session.json -DOP=replace -DCOUNT=1
         -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_session_ops.cmake)
set_tests_properties(studio.replace PROPERTIES FIXTURES_SETUP studio.replace)
set_tests_properties(studio.replace_step PROPERTIES FIXTURES_REQUIRED studio.replace)
s2d_cli_test(studio_replace_replay 0 "design: 2 parts; wrote" design ${cli_out}/generated.s2db --script ${cli_out}/studio-replace/studio-session.json --out ${cli_out}/studio-replace-replay --no-pictures)
set_tests_properties(cli.studio_replace_replay PROPERTIES FIXTURES_REQUIRED studio.replace)
add_test(NAME studio.replace_replay_identical COMMAND ${CMAKE_COMMAND} -E compare_files ${cli_out}/studio-replace/studio-session.json ${cli_out}/studio-replace-replay/session.json)
set_tests_properties(cli.studio_replace_replay PROPERTIES FIXTURES_SETUP cli.studio_replace_replay)
set_tests_properties(studio.replace_replay_identical PROPERTIES FIXTURES_REQUIRED cli.studio_replace_replay)
# The soak: ~2,000 frames of resizing, minimising, sketching, hovering, placing and
# undoing under the validation layer; every device memory block freed at exit, none piling up.
s2d_studio_test(soak studio_soak.json studio-soak "studio: device memory back to its [0-9]+ blocks at exit" --frame-stats ${cli_out}/studio-soak/frames.json)
# 32 s on a quiet 2-core machine; 120 s was not enough beside a build of the same size.
set_property(TEST studio.soak APPEND PROPERTY ENVIRONMENT "S2D_TEST_HANG_LIMIT=480")
add_test(NAME studio.soak_memory COMMAND ${CMAKE_COMMAND} -DSTATS=${cli_out}/studio-soak/frames.json -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_soak.cmake)
set_tests_properties(studio.soak PROPERTIES FIXTURES_SETUP studio.soak)
set_tests_properties(studio.soak_memory PROPERTIES FIXTURES_REQUIRED studio.soak)
add_executable(studio_screenshots_test studio_screenshots_test.cpp)
target_link_libraries(studio_screenshots_test PRIVATE s2d_test_support GTest::gtest_main)
s2d_set_warnings(studio_screenshots_test)
add_test(NAME studio.screenshots COMMAND studio_screenshots_test)
set_tests_properties(studio.session PROPERTIES FIXTURES_SETUP studio.session)
set_tests_properties(studio.screenshots PROPERTIES FIXTURES_REQUIRED studio.session ENVIRONMENT "S2D_STUDIO_OUT=${cli_out}/studio")
s2d_cli_test(studio_replay 0 "design: [0-9]+ parts; wrote" design ${cli_out}/generated.s2db --script ${cli_out}/studio/studio-session.json --out ${cli_out}/studio-replay --no-pictures)
set_tests_properties(cli.studio_replay PROPERTIES FIXTURES_REQUIRED studio.session)
add_test(NAME studio.replay_identical COMMAND ${CMAKE_COMMAND} -E compare_files ${cli_out}/studio/studio-session.json ${cli_out}/studio-replay/session.json)
set_tests_properties(cli.studio_replay PROPERTIES FIXTURES_SETUP cli.studio_replay)
set_tests_properties(studio.replay_identical PROPERTIES FIXTURES_REQUIRED cli.studio_replay)
add_test(NAME studio.gltf_validator COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/cli/validate_gltf.sh" ${cli_out}/studio/studio-design.glb ${cli_out}/studio/studio-design.gltf)
set_tests_properties(studio.gltf_validator PROPERTIES FIXTURES_REQUIRED studio.session SKIP_RETURN_CODE 77 ENVIRONMENT "S2D_GLTF_VALIDATOR_DIR=${S2D_GLTF_VALIDATOR_DIR}")
add_test(NAME cli.studio_no_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
         ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=no display.*s2d design default --script" "-DCOMMAND=$<TARGET_FILE:s2d>;studio;${cli_out}/generated.s2db" -P "${expect}")
# s2d bench: every stage ran on both paths (a rate in both columns) and the JSON was written.
# Every stage's row, in order, with both rates and their ratio.
s2d_cli_test(bench_quick 0 "\\| contours \\| views \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| contours-compute \\| views \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| shaded \\| pictures \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| orbit \\| frames \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| orbit-1x \\| frames \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| thinning \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| gabor \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| assign \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| score \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| describe \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| describe-staged \\| images \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*\\| build \\| parts \\| [0-9,.]+ \\| [0-9,.]+ \\| [0-9.]+ \\|.*wrote .*bench\\.json.*wrote .*bench\\.png" bench --quick --json ${cli_out}/bench.json --plot ${cli_out}/bench.png)
s2d_cli_test(bench_json_folder_missing 1 "cannot write the results: folder .*no-such-folder does not exist" bench --quick --json ${cli_out}/no-such-folder/bench.json)
s2d_cli_test(features_bad_image 1 "not_an_image\\.png: cannot read image" features ${fixtures}/not_an_image.png --out ${cli_out}/x)
s2d_cli_test(features_blank_image 1 "blank\\.png: the image has no lines" features ${fixtures}/blank.png --out ${cli_out}/x)
add_test(NAME cli.no_vulkan_driver COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=no Vulkan (driver|device)"
         "-DCOMMAND=$<TARGET_FILE:s2d>;contours;builtin:sphere;--views;2;--out;${cli_out}/nodev" -P "${expect}")
set_tests_properties(cli.no_vulkan_driver PROPERTIES ENVIRONMENT
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;VK_DRIVER_FILES=/nonexistent/icd.json;VK_ICD_FILENAMES=/nonexistent/icd.json")

# Kill trials: s2d design and the studio killed at random steps (their autosave at
# most one step behind, kept and offered by the next run), and kills in the middle of the final
# write of a session and of a database (the previous file intact). Under Xvfb for the studio.
add_executable(kill_trials_test kill_trials_test.cpp)
target_link_libraries(kill_trials_test PRIVATE s2d_test_support GTest::gtest_main)
target_compile_definitions(kill_trials_test PRIVATE S2D_FIXTURES_DIR="${fixtures}")
s2d_set_warnings(kill_trials_test)
add_test(NAME kill_trials COMMAND ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:kill_trials_test>)
set_tests_properties(kill_trials PROPERTIES FIXTURES_REQUIRED cli.build_generated TIMEOUT 1800 COST 1000 ENVIRONMENT
                     "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_BINARY=$<TARGET_FILE:s2d>;S2D_TEST_DATABASE=${cli_out}/generated.s2db;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache")

# Device faults, injected (engine/faults/injected_faults.h): a failed allocation and a
# lost device end a command with the reason and what to do, never a hang; the studio retries a
# failed swapchain rebuild, and when rebuilds keep failing or the device is lost it ends with
# the session saved.
function(s2d_fault_test name fault expected_exit regex)
  add_test(NAME fault.${name} COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=${expected_exit} "-DEXPECT_REGEX=${regex}"
           "-DCOMMAND=${ARGN}" -P "${expect}")
  set_tests_properties(fault.${name} PROPERTIES FIXTURES_REQUIRED cli.build_generated ENVIRONMENT
                       "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1;XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/cli-cache;S2D_INJECT_FAULT=${fault}")
endfunction()
set(studio_run ${XVFB_RUN} -a -s "-screen 0 1400x900x24" $<TARGET_FILE:s2d> studio ${cli_out}/generated.s2db --input ${fixtures}/studio_input.json)
s2d_fault_test(contours_out_of_memory vk-out-of-memory:3 1 "VK_ERROR_OUT_OF_DEVICE_MEMORY.*the device ran out of memory"
               $<TARGET_FILE:s2d> contours builtin:sphere --views 4 --size 64 --backend vulkan --out ${cli_out}/fault-oom)
s2d_fault_test(contours_device_lost vk-device-lost:1 1 "VK_ERROR_DEVICE_LOST.*the device was lost"
               $<TARGET_FILE:s2d> contours builtin:sphere --views 4 --size 64 --backend vulkan --out ${cli_out}/fault-lost)
s2d_fault_test(build_device_lost vk-device-lost:4 1 "VK_ERROR_DEVICE_LOST.*the device was lost"
               $<TARGET_FILE:s2d> build ${cli_out}/generated --views 2 --size 64 --vocab 8 --backend vulkan --out ${cli_out}/fault-build.s2db)
s2d_fault_test(build_out_of_memory vk-out-of-memory:6 1 "VK_ERROR_OUT_OF_DEVICE_MEMORY.*the device ran out of memory"
               $<TARGET_FILE:s2d> build ${cli_out}/generated --views 2 --size 64 --vocab 8 --backend vulkan --out ${cli_out}/fault-build.s2db)
s2d_fault_test(studio_swapchain_once swapchain:2 0 "studio: [0-9]+ frames.*rebuilding the swapchain failed \\(try 1 of 4\\)"
               ${studio_run} --out ${cli_out}/fault-swapchain-once)
s2d_fault_test(studio_swapchain_keeps_failing swapchain:2+ 4 "swapchain could not be rebuilt \\(4 tries\\).*the session \\([1-9][0-9]* steps\\) is saved in"
               ${studio_run} --out ${cli_out}/fault-swapchain)
s2d_fault_test(studio_device_lost vk-device-lost:60 4 "VK_ERROR_DEVICE_LOST.*the session \\([1-9][0-9]* steps\\) is saved in"
               ${studio_run} --out ${cli_out}/fault-studio-lost)
