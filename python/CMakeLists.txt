# The Python module `paraload` (docs/python.md): the bindings in src/ built
# as paraload/_paraload, beside the package's Python files, so that
# build/python is importable as it is (PYTHONPATH=build/python) and the same
# folder is what `cmake --install` puts into site-packages.
set(PARALOAD_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/paraload)

file(GLOB PARALOAD_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no -flto of its own (the libraries decide, PARALOAD_LTO) and no strip.
pybind11_add_module(paraload_python MODULE NO_EXTRAS ${PARALOAD_PYTHON_SOURCES})
set_target_properties(paraload_python PROPERTIES
  OUTPUT_NAME _paraload
  LIBRARY_OUTPUT_DIRECTORY ${PARALOAD_PYTHON_PACKAGE})
target_link_libraries(paraload_python PRIVATE paraload_io paraload_study)
# The libraries' symbols kept inside the module: calls among them bind
# directly, as in the command, instead of through the PLT a shared
# object's exported (interposable) functions need (docs/python.md, "Speed").
target_link_options(paraload_python PRIVATE -Wl,--exclude-libs,ALL)

# The package's Python files, copied (again whenever one changes).
file(GLOB PARALOAD_PYTHON_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/paraload/*.py ${CMAKE_CURRENT_SOURCE_DIR}/paraload/*.pyi
  ${CMAKE_CURRENT_SOURCE_DIR}/paraload/py.typed)
foreach(f ${PARALOAD_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PARALOAD_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# Into the interpreter's site-packages when that lies under the install
# prefix (/usr/local/lib/python3.11/dist-packages for the default prefix on
# Debian), else into PREFIX/lib/python3.N/site-packages.
set(site_packages "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${platlib}" NORMALIZE under_prefix)
if(platlib AND under_prefix)
  cmake_path(RELATIVE_PATH platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
             OUTPUT_VARIABLE site_packages)
endif()
set(PARALOAD_PYTHON_INSTALL_DIR ${site_packages} CACHE STRING
    "Where `cmake --install` puts the paraload Python package (relative: under the prefix)")
install(TARGETS paraload_python LIBRARY DESTINATION ${PARALOAD_PYTHON_INSTALL_DIR}/paraload)
install(FILES ${PARALOAD_PYTHON_FILES} DESTINATION ${PARALOAD_PYTHON_INSTALL_DIR}/paraload)

# The tests (pytest) and the examples, each a ctest test, on the build tree.
set(python_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1"
    "PARALOAD_COMMAND=$<TARGET_FILE:paraload>" "PARALOAD_SOURCE=${PROJECT_SOURCE_DIR}")
add_test(NAME python_module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_env}" LABELS python)
foreach(example run_sample sweep_stiffness dispersion_study)
  add_test(NAME python_example_${example}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/${example}.py
            ${CMAKE_CURRENT_BINARY_DIR}/example_output)
  set_tests_properties(python_example_${example} PROPERTIES ENVIRONMENT "${python_env}"
                       LABELS python)
endforeach()

# `cmake --install` into a scratch prefix, then the package imported from
# there alone and run.
set(install_test ${CMAKE_CURRENT_BINARY_DIR}/install_test)
add_test(NAME python_installed
  COMMAND sh -c "rm -rf \"$0\" && \"$1\" --install \"$2\" --prefix \"$0\" >/dev/null && cd / && PYTHONPATH=\"$0/$3\" \"$4\" -c \"import paraload, sys; assert paraload.__file__.startswith(sys.argv[1]), paraload.__file__; print(paraload.run(paraload.load(sys.argv[2])))\" \"$0\" \"$5\""
          ${install_test} ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PARALOAD_PYTHON_INSTALL_DIR}
          ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/sample.deck)
set_tests_properties(python_installed PROPERTIES LABELS python)

# The speed target's C++ side (bench/run_bench.cpp; docs/python.md).
add_executable(python_run_bench bench/run_bench.cpp)
set_target_properties(python_run_bench PROPERTIES OUTPUT_NAME run_bench)
target_link_libraries(python_run_bench PRIVATE paraload_io)
