find_package(GTest REQUIRED)
include(GoogleTest)

add_library(s2d_test_support STATIC support/gpu_test.cpp support/test_meshes.cpp support/image_compare.cpp)
target_link_libraries(s2d_test_support PUBLIC s2d_engine s2d_database GTest::gtest)
target_compile_definitions(s2d_test_support PUBLIC S2D_DATASETS_DIR="${S2D_DATASETS_DIR}")

# One test program per stage; every test runs under the validation layer (support/gpu_test.h).
function(s2d_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE s2d_test_support GTest::gtest_main)
  s2d_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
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
s2d_add_test(contours_view_sphere_test)
s2d_add_test(contours_render_test)
s2d_add_test(features_test)
s2d_add_test_program(index_test)
s2d_add_test(index_gpu_test)
s2d_add_test(database_import_test)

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
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;S2D_VALIDATION=1")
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
s2d_cli_test(contours_bad_backend 1 "unknown contour backend 'metal'" contours builtin:sphere --backend metal --out ${cli_out}/x)
s2d_cli_test(contours_missing_file 1 "missing\\.off: cannot open file" contours ${fixtures}/missing.off --out ${cli_out}/x)
s2d_cli_test(contours_bad_index 1 "out_of_range\\.off:8: vertex index 9 out of range" contours ${fixtures}/out_of_range.off --out ${cli_out}/x)
s2d_cli_test(contours_unknown_builtin 1 "unknown builtin mesh" contours builtin:teapot --out ${cli_out}/x)
s2d_cli_test(contours_bad_view 1 "--view 9 is not below --views 4" contours builtin:sphere --views 4 --view 9 --out ${cli_out}/x)
s2d_cli_test(contours_unwritable 1 "cannot create output folder" contours builtin:sphere --views 2 --out /proc/s2d-not-here)
s2d_cli_test(devices 0 "llvmpipe|[0-9]: " devices)
s2d_cli_test(features_strokes 0 "features \\([0-9]+ empty patches dropped\\)" features ${fixtures}/chair_back_strokes.json --out ${cli_out}/features)
s2d_cli_test(features_vulkan 0 "backends: thin vulkan, gabor vulkan, assign vulkan" features ${fixtures}/chair_back_strokes.json --backend vulkan --out ${cli_out}/features_vulkan)
s2d_cli_test(features_auto 0 "backends: thin (cpu|vulkan) \\(cpu [0-9.]+, vulkan [0-9.]+ ms/image\\)" features ${fixtures}/chair_back_strokes.json --backend auto --out ${cli_out}/features_auto)
s2d_cli_test(features_empty_strokes 1 "empty_strokes\\.json: the sketch is empty" features ${fixtures}/empty_strokes.json --out ${cli_out}/x)
s2d_cli_test(features_nan_strokes 1 "nan_strokes\\.json: stroke 1, point 2: coordinates must be numbers" features ${fixtures}/nan_strokes.json --out ${cli_out}/x)
s2d_cli_test(features_nan_literal 1 "nan_literal_strokes\\.json: not valid JSON.*line 1, column" features ${fixtures}/nan_literal_strokes.json --out ${cli_out}/x)
s2d_cli_test(features_bad_image 1 "not_an_image\\.png: cannot read image" features ${fixtures}/not_an_image.png --out ${cli_out}/x)
s2d_cli_test(features_blank_image 1 "blank\\.png: the image has no lines" features ${fixtures}/blank.png --out ${cli_out}/x)
add_test(NAME cli.no_vulkan_driver COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_REGEX=no Vulkan (driver|device)"
         "-DCOMMAND=$<TARGET_FILE:s2d>;contours;builtin:sphere;--views;2;--out;${cli_out}/nodev" -P "${expect}")
set_tests_properties(cli.no_vulkan_driver PROPERTIES ENVIRONMENT
  "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime;VK_DRIVER_FILES=/nonexistent/icd.json;VK_ICD_FILENAMES=/nonexistent/icd.json")
