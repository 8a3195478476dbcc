cmake_minimum_required(VERSION 3.25)
project(s2d VERSION 0.1.0 LANGUAGES C CXX)

# s2d: Sketch-to-Design (Xie et al.), a part-assembly modeler driven by sketches.
# Every dependency is a Debian 12 package; see README.md for why each one is here.

option(S2D_WERROR "Treat compiler warnings as errors" OFF)
# S2D_SANITIZE: "address" (AddressSanitizer with UndefinedBehaviorSanitizer; ON means the
# same), "thread" (ThreadSanitizer), or OFF. scripts/sanitize.sh builds and runs each.
set(S2D_SANITIZE OFF CACHE STRING "Sanitizer build: OFF, address (ASan + UBSan) or thread (TSan)")
set_property(CACHE S2D_SANITIZE PROPERTY STRINGS OFF address thread)
# S2D_FUZZ: the libFuzzer targets of tests/fuzz (clang only), every library instrumented for
# coverage and built with AddressSanitizer + UndefinedBehaviorSanitizer. The test suite builds in
# the same tree (scripts/sanitize.sh address runs it there); scripts/fuzz.sh runs the targets.
option(S2D_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(S2D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(S2D_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(S2D_DATASETS_DIR "${CMAKE_SOURCE_DIR}/../shared/datasets" CACHE PATH
    "Real labeled data sets used by some tests (skipped when absent); never needed at run time")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenMP REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)  # SVG sketches
find_package(nlohmann_json 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(Threads REQUIRED)
find_package(glslang REQUIRED)  # VkFFT compiles its kernels with it
find_package(CLI11 CONFIG QUIET)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

include(cmake/S2DWarnings.cmake)
include(cmake/S2DFolders.cmake)
include(cmake/S2DShaders.cmake)

if(S2D_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "S2D_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif()
  # Coverage feedback for the fuzzer in every library it drives; the targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
  # At -O1 and instrumented, clang cannot vectorise the `omp simd` loops, and says so.
  add_compile_options(-Wno-pass-failed)
  # Gives the fuzz targets their switch to take wrong checksums (io::checksums_refuse); the
  # tests never turn it, so they refuse damaged files here as everywhere.
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  set(S2D_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  set(S2D_SANITIZE address CACHE STRING "" FORCE)
endif()
if(S2D_SANITIZE STREQUAL "address" OR S2D_SANITIZE STREQUAL "ON")
  # Undefined behaviour is an error, not a message the run goes past.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Every program keeps the libraries it loads (engine/gpu/keep_libraries_loaded.cpp says why).
  add_library(s2d_keep_libraries_loaded OBJECT engine/gpu/keep_libraries_loaded.cpp)
  link_libraries(s2d_keep_libraries_loaded)
elseif(S2D_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(S2D_SANITIZE AND NOT S2D_SANITIZE STREQUAL "OFF")
  message(FATAL_ERROR "S2D_SANITIZE=${S2D_SANITIZE}: use OFF, address or thread")
endif()

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(engine/database)
add_subdirectory(database)
add_subdirectory(engine/retrieval)
add_subdirectory(engine/assembly)
add_subdirectory(engine/session)
add_subdirectory(engine/evaluation)
add_subdirectory(ui)

if(S2D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(S2D_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(S2D_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
