# Checks that every #include "paraload/..." in src/paraload/ and app/ names a
# folder its layer may include (cmake/paraload_layers.cmake): a target
# includes only what it links, and so the physics never includes integrate/,
# run/ or io/. Run by the `layering` test and the `check_layering` target:
#
#   cmake -DPARALOAD_ROOT=<repository> -P cmake/check_layering.cmake
#
# Fails (non-zero exit) listing every file:line that breaks the table, every
# folder that no layer owns, and every relative include that climbs out of
# its folder ("../"), which would hide an include from the check.
cmake_minimum_required(VERSION 3.20)
if(NOT PARALOAD_ROOT)
  set(PARALOAD_ROOT ${CMAKE_CURRENT_LIST_DIR}/..)
endif()
get_filename_component(PARALOAD_ROOT ${PARALOAD_ROOT} ABSOLUTE)
include(${CMAKE_CURRENT_LIST_DIR}/paraload_layers.cmake)

set(src ${PARALOAD_ROOT}/src/paraload)
set(problems "")
set(checked 0)

# Every folder of src/paraload/ belongs to one layer.
file(GLOB entries LIST_DIRECTORIES true RELATIVE ${src} ${src}/*)
foreach(entry ${entries})
  if(IS_DIRECTORY ${src}/${entry})
    paraload_folder_layer(${entry} owner)
    if(NOT owner)
      list(APPEND problems
           "src/paraload/${entry}/ is in no layer: add it to a layer's FOLDERS in cmake/paraload_layers.cmake")
    endif()
  endif()
endforeach()

# check_files(<what may be included, as layers> <description> <files...>)
function(check_files allowed who)
  foreach(f ${ARGN})
    math(EXPR n "${checked} + 1")
    set(checked ${n})
    file(RELATIVE_PATH rel ${PARALOAD_ROOT} ${f})
    # One list element a line, so that line numbers can be given: ";" and
    # brackets would split or join elements, and no include needs them.
    file(READ ${f} content)
    string(REGEX REPLACE "[][;\\]" " " content "${content}")
    string(REPLACE "\n" ";" all_lines "${content}")
    set(line_no 0)
    foreach(line IN LISTS all_lines)
      math(EXPR line_no "${line_no} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">]")
        continue()
      endif()
      set(path ${CMAKE_MATCH_1})
      if(path MATCHES "^\\.\\./|/\\.\\./")
        list(APPEND problems "${rel}:${line_no}: relative include \"${path}\" leaves its folder: include it as \"paraload/...\"")
        continue()
      endif()
      if(NOT path MATCHES "^paraload/(.*)$")
        continue()
      endif()
      set(inner ${CMAKE_MATCH_1})
      if(inner MATCHES "^([^/]+)/")
        set(folder ${CMAKE_MATCH_1})
      else()
        set(folder .)
      endif()
      paraload_folder_layer(${folder} target_layer)
      if(NOT target_layer)
        list(APPEND problems "${rel}:${line_no}: includes \"${path}\", whose folder is in no layer")
      elseif(NOT target_layer IN_LIST allowed)
        string(REPLACE ";" ", " allowed_text "${allowed}")
        list(APPEND problems
             "${rel}:${line_no}: ${who} includes \"${path}\" (layer ${target_layer}), but it links only ${allowed_text}")
      endif()
    endforeach()
  endforeach()
  set(problems ${problems} PARENT_SCOPE)
  set(checked ${checked} PARENT_SCOPE)
endfunction()

foreach(layer ${PARALOAD_LAYERS})
  paraload_layer_closure(${layer} allowed)
  set(files "")
  foreach(folder ${PARALOAD_LAYER_${layer}_FOLDERS})
    if(folder STREQUAL ".")
      file(GLOB found ${src}/*.hpp ${src}/*.cpp ${src}/*.h)
    else()
      file(GLOB_RECURSE found ${src}/${folder}/*.hpp ${src}/${folder}/*.cpp ${src}/${folder}/*.h)
    endif()
    list(APPEND files ${found})
  endforeach()
  check_files("${allowed}" "layer ${layer}" ${files})
endforeach()

foreach(program ${PARALOAD_CHECKED_PROGRAMS})
  set(allowed "")
  foreach(l ${PARALOAD_PROGRAM_${program}_LINKS})
    paraload_layer_closure(${l} c)
    list(APPEND allowed ${c})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  file(GLOB_RECURSE files ${PARALOAD_ROOT}/${program}/*.hpp ${PARALOAD_ROOT}/${program}/*.cpp)
  check_files("${allowed}" "${program}/" ${files})
endforeach()

if(problems)
  list(LENGTH problems count)
  string(REPLACE ";" "\n  " text "${problems}")
  message(FATAL_ERROR "layering: ${count} problem(s) (cmake/paraload_layers.cmake):\n  ${text}")
endif()
message(STATUS "layering: ${checked} files checked, every include allowed")
