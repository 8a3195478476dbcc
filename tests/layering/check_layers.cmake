# The tiers, checked on the source tree ROOT (cmake -DROOT=DIR -P check_layers.cmake):
#  1. no file under engine/ includes a header of database/ (the offline build sits above the
#     engine, never below it);
#  2. no file under engine/ or database/ reads the environment or the command line (only ui/
#     does: ui/cli/config is the one place);
#  3. no target under engine/ links s2d_build, and the studio does not (the online side links
#     the part database, not the importers or the generator);
#  4. the engine's rooms keep their order: the core rooms (gpu, geometry, contours, features,
#     index, image, io, render, faults) include none of the rooms above them; the part database
#     (engine/database) none of retrieval, assembly, session, evaluation; retrieval and assembly
#     not each other, nor session or evaluation; session not evaluation.
# Prints every violation with file and line; fails when there is one.
if(NOT ROOT)
  message(FATAL_ERROR "usage: cmake -DROOT=SOURCE_DIR -P check_layers.cmake")
endif()
set(violations 0)
macro(violation file line what)
  file(RELATIVE_PATH rel "${ROOT}" "${file}")
  message("${rel}:${line}: ${what}")
  math(EXPR violations "${violations} + 1")
endmacro()

function(scan_lines file regex what)
  file(STRINGS "${file}" lines)
  set(n 0)
  foreach(line IN LISTS lines)
    math(EXPR n "${n} + 1")
    if(line MATCHES "${regex}")
      violation("${file}" ${n} "${what}")
    endif()
  endforeach()
  set(violations ${violations} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE engine_sources "${ROOT}/engine/*.h" "${ROOT}/engine/*.cpp")
foreach(f IN LISTS engine_sources)
  scan_lines("${f}" "^[ \t]*#[ \t]*include[ \t]*[\"<]database/" "engine/ includes a header of database/ (the offline build)")
endforeach()

# Rule 4: room -> the rooms above it, which it must not include.
set(above_core database retrieval assembly session evaluation)
set(above_database retrieval assembly session evaluation)
set(above_retrieval assembly session evaluation)
set(above_assembly retrieval session evaluation)
set(above_session evaluation)
foreach(room gpu geometry contours features index image io render faults database retrieval assembly session)
  if(room STREQUAL "database" OR room STREQUAL "retrieval" OR room STREQUAL "assembly" OR room STREQUAL "session")
    set(above ${above_${room}})
  else()
    set(above ${above_core})
  endif()
  list(JOIN above "|" alternatives)
  file(GLOB_RECURSE room_sources "${ROOT}/engine/${room}/*.h" "${ROOT}/engine/${room}/*.cpp")
  foreach(f IN LISTS room_sources)
    scan_lines("${f}" "^[ \t]*#[ \t]*include[ \t]*[\"<]engine/(${alternatives})/"
               "engine/${room} includes a room above it (engine order: core < database < retrieval, assembly < session < evaluation)")
  endforeach()
endforeach()

file(GLOB_RECURSE library_sources "${ROOT}/engine/*.h" "${ROOT}/engine/*.cpp" "${ROOT}/database/*.h" "${ROOT}/database/*.cpp")
foreach(f IN LISTS library_sources)
  scan_lines("${f}" "(^|[^A-Za-z0-9_])(secure_)?getenv[ \t]*\\(|(^|[^A-Za-z0-9_])environ([^A-Za-z0-9_]|$)|(^|[^A-Za-z0-9_])argv([^A-Za-z0-9_]|$)"
             "reads the environment or the command line outside ui/")
endforeach()

file(GLOB_RECURSE engine_cmake "${ROOT}/engine/CMakeLists.txt" "${ROOT}/engine/*/CMakeLists.txt")
foreach(f IN LISTS engine_cmake)
  scan_lines("${f}" "target_link_libraries.*s2d_build" "an engine target links s2d_build (the offline build)")
endforeach()
if(EXISTS "${ROOT}/ui/CMakeLists.txt")
  scan_lines("${ROOT}/ui/CMakeLists.txt" "target_link_libraries[ \t]*\\([ \t]*s2d_studio[^)]*s2d_build" "the studio links s2d_build (the offline build)")
endif()

if(violations GREATER 0)
  message(FATAL_ERROR "${violations} layering violation(s); see docs/architecture.md, \"Tiers\"")
endif()
message("layering: clean (${ROOT})")
