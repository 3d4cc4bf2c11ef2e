# `cmake --install build --prefix P`: the headers, the libraries, the command
# and a CMake package, so that an outside project does
#   find_package(paraload REQUIRED)
#   target_link_libraries(app PRIVATE paraload::paraload)
# (examples/embedding/). Targets: paraload::input, ::physics, ::integrate,
# ::run, ::io, ::study (when built) and the umbrella paraload::paraload.
include(CMakePackageConfigHelpers)

set(PARALOAD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/paraload)
install(TARGETS ${PARALOAD_LIBRARY_TARGETS} paraload_library EXPORT paraloadTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS paraload RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every header, whatever folder it is in; toml_library.hpp is the reader's
# private wrapper of toml++ (its only includers are .cpp files), and mpi/
# is the command's (its layer is not installed).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/paraload DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h"
        PATTERN "toml_library.hpp" EXCLUDE PATTERN "mpi" EXCLUDE)
install(EXPORT paraloadTargets NAMESPACE paraload:: DESTINATION ${PARALOAD_CMAKE_DIR})

if(TARGET paraload_study)
  set(PARALOAD_NEEDS_SQLITE ON)
else()
  set(PARALOAD_NEEDS_SQLITE OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/paraloadConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/paraloadConfig.cmake
                              INSTALL_DESTINATION ${PARALOAD_CMAKE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/paraloadConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/paraloadConfig.cmake
              ${PROJECT_BINARY_DIR}/paraloadConfigVersion.cmake
        DESTINATION ${PARALOAD_CMAKE_DIR})
