# The library targets, one a layer of cmake/paraload_layers.cmake, each built
# from its folders' sources (globbed with CONFIGURE_DEPENDS, so a new file or
# a new layer's first file is picked up by the next build). Static and
# position-independent: a shared object or a Python module can link them.
include(${CMAKE_CURRENT_LIST_DIR}/paraload_layers.cmake)
set(PARALOAD_SOURCE_ROOT ${PROJECT_SOURCE_DIR}/src/paraload)

# A folder no layer owns would be compiled into nothing (and fail at link).
file(GLOB entries LIST_DIRECTORIES true RELATIVE ${PARALOAD_SOURCE_ROOT} ${PARALOAD_SOURCE_ROOT}/*)
foreach(entry ${entries})
  if(IS_DIRECTORY ${PARALOAD_SOURCE_ROOT}/${entry})
    paraload_folder_layer(${entry} owner)
    if(NOT owner)
      message(FATAL_ERROR "src/paraload/${entry}/ is in no layer: add it to a layer's FOLDERS "
                          "in cmake/paraload_layers.cmake (docs/architecture.md)")
    endif()
  endif()
endforeach()

set(PARALOAD_LIBRARY_TARGETS "")
foreach(layer ${PARALOAD_LAYERS})
  # A layer under an option (mpi): built when it is on, for the command only.
  set(option ${PARALOAD_LAYER_${layer}_OPTION})
  if(option AND NOT ${option})
    continue()
  endif()
  set(sources "")
  foreach(folder ${PARALOAD_LAYER_${layer}_FOLDERS})
    if(folder STREQUAL ".")
      file(GLOB found CONFIGURE_DEPENDS ${PARALOAD_SOURCE_ROOT}/*.cpp)
    else()
      file(GLOB_RECURSE found CONFIGURE_DEPENDS ${PARALOAD_SOURCE_ROOT}/${folder}/*.cpp)
    endif()
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    message(STATUS "paraload: layer ${layer} has no sources yet: no paraload_${layer} target")
    continue()
  endif()

  set(target paraload_${layer})
  add_library(${target} STATIC ${sources})
  add_library(paraload::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${layer})
  if(NOT option)
    list(APPEND PARALOAD_LIBRARY_TARGETS ${target})
  endif()
  foreach(dep ${PARALOAD_LAYER_${layer}_LINKS})
    if(NOT TARGET paraload_${dep})
      message(FATAL_ERROR "paraload_${layer} links paraload_${dep}, which has no sources")
    endif()
    target_link_libraries(${target} PUBLIC paraload_${dep})
  endforeach()
  # toml++ and nlohmann_json are header-only and no installed header includes
  # them (io/case/toml_library.hpp, the one that includes toml++, is included
  # by .cpp files only and not installed): private to the build, nothing for
  # an outside project to find.
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:paraload_toml>
                                          $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
  # Position-independent code assumes every global function may be replaced
  # by another shared object at load (ELF interposition) and so calls it
  # without inlining; nothing replaces ours, so GCC may inline as it did in
  # the position-dependent build.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  endif()
  # Each function in its own section, for the command's --gc-sections.
  if(PARALOAD_FAST_START AND NOT PARALOAD_ANY_SANITIZER)
    target_compile_options(${target} PRIVATE -ffunction-sections -fdata-sections)
  endif()
endforeach()

# The lowest layer carries the include root and the header-only libraries
# that installed headers include (Eigen in tether/, Boost.Odeint and
# Boost.Math in integrate/), so every layer and every user gets them.
target_include_directories(paraload_input PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(paraload_input PUBLIC Eigen3::Eigen Boost::headers)

# The study store is the only user of SQLite.
if(TARGET paraload_study)
  find_package(SQLite3 REQUIRED)
  target_link_libraries(paraload_study PRIVATE SQLite::SQLite3)
endif()

# MPI (OpenMPI's C interface: its C++ bindings, gone from MPI 3, are not
# linked) for the mpi layer alone.
if(TARGET paraload_mpi)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_link_libraries(paraload_mpi PUBLIC MPI::MPI_CXX)
endif()

# Everything: paraload::paraload in the build and once installed.
# paraload_core is its old name (bench/, fuzz/ and scripts still use it).
add_library(paraload_library INTERFACE)
set_target_properties(paraload_library PROPERTIES EXPORT_NAME paraload)
target_link_libraries(paraload_library INTERFACE paraload_io)
if(TARGET paraload_study)
  target_link_libraries(paraload_library INTERFACE paraload_study)
endif()
add_library(paraload::paraload ALIAS paraload_library)
add_library(paraload_core ALIAS paraload_library)
