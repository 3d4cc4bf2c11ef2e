# The library's layers: which folders of src/paraload/ make each library, and
# which layer each links (and so may include). The top-level CMakeLists builds
# the targets from this table and cmake/check_layering.cmake checks every
# #include "paraload/..." against it (the `layering` test), so the two cannot
# drift. A new folder goes into one layer here; docs/architecture.md has the
# picture.
#
# "." is the files directly in src/paraload/ (case.hpp, model_options.*).
# A layer may include its own folders and those of every layer it links,
# directly or through another layer.
set(PARALOAD_LAYERS input physics integrate run io study mpi)

set(PARALOAD_LAYER_input_FOLDERS . input)
set(PARALOAD_LAYER_input_LINKS "")

set(PARALOAD_LAYER_physics_FOLDERS math atmosphere aero control dynamics inflation tether wind)
set(PARALOAD_LAYER_physics_LINKS input)

set(PARALOAD_LAYER_integrate_FOLDERS integrate)
set(PARALOAD_LAYER_integrate_LINKS physics)

set(PARALOAD_LAYER_run_FOLDERS run)
set(PARALOAD_LAYER_run_LINKS integrate)

set(PARALOAD_LAYER_io_FOLDERS io)
set(PARALOAD_LAYER_io_LINKS run)

# Dispersion studies (and the only user of SQLite): built only when
# src/paraload/study/ has sources.
set(PARALOAD_LAYER_study_FOLDERS study)
set(PARALOAD_LAYER_study_LINKS io)

# A study over MPI ranks (OpenMPI): built only with PARALOAD_MPI (a layer's
# OPTION), for the command alone, so the library stays free of MPI and is
# installed without it.
set(PARALOAD_LAYER_mpi_FOLDERS mpi)
set(PARALOAD_LAYER_mpi_LINKS study)
set(PARALOAD_LAYER_mpi_OPTION PARALOAD_MPI)

# Not libraries, but checked the same way: the command (app/) links io and,
# when they are built, study and mpi.
set(PARALOAD_CHECKED_PROGRAMS app)
set(PARALOAD_PROGRAM_app_LINKS io study mpi)

# Every layer a layer may include: itself and everything it links, closed
# transitively. Sets ${out}.
function(paraload_layer_closure layer out)
  set(seen "")
  set(todo ${layer})
  while(todo)
    list(POP_FRONT todo l)
    if(NOT l IN_LIST seen)
      list(APPEND seen ${l})
      list(APPEND todo ${PARALOAD_LAYER_${l}_LINKS})
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

# The layer that owns a folder of src/paraload/ ("." for the top-level files),
# or "" if none does. Sets ${out}.
function(paraload_folder_layer folder out)
  set(found "")
  foreach(l ${PARALOAD_LAYERS})
    if(folder IN_LIST PARALOAD_LAYER_${l}_FOLDERS)
      set(found ${l})
    endif()
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()
