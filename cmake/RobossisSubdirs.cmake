# robossis_add_area_subdirectories(): add every direct subdirectory that has a CMakeLists.txt, so an area
# (contact, robossis, sigma7, ...) owns its own build file and the parent never needs editing.
macro(robossis_add_area_subdirectories)
  file(GLOB _robossis_areas LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
  list(SORT _robossis_areas)
  foreach(_robossis_area IN LISTS _robossis_areas)
    if(IS_DIRECTORY "${_robossis_area}" AND EXISTS "${_robossis_area}/CMakeLists.txt")
      add_subdirectory("${_robossis_area}")
    endif()
  endforeach()
endmacro()
