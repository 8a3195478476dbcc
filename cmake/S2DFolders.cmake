# Which top-level folders a target may include from. Each folder is reachable as
# #include "FOLDER/..." through a directory of its own that holds one symbolic link to it, so
# linking a library brings in only the folders that library exposes: "engine/" with s2d_engine,
# "database/" only with s2d_build, "ui/" only with the tool's own targets. An engine file that
# includes a header of database/ or ui/ does not compile.
function(s2d_expose_folder target scope folder)
  set(dir "${CMAKE_BINARY_DIR}/folders/${folder}")
  if(NOT EXISTS "${dir}/${folder}")
    file(MAKE_DIRECTORY "${dir}")
    file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${folder}" "${dir}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} "${dir}")
endfunction()
