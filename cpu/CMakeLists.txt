# Host modules and the OpenMP backend, one folder each; the program last, since it links them all.
add_subdirectory(backend)
foreach(module particles panel beam acoustics coupling)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(app)
