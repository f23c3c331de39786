# robossis::urdf: the URDF loaders (Robossis, Sigma.7, ...). urdfdom (and the tinyxml it is built on) stay
# PRIVATE to this library, so the public headers need only Eigen.
find_package(urdfdom REQUIRED)

add_library(robossis_urdf
  load_robossis.cpp   # robot/load_robossis.hpp and scene/load_robossis_scene.hpp
  load_sigma7.cpp     # sigma7/load_sigma7.hpp
  urdf_reader.cpp     # the urdfdom document and the element checks both share
  urdf_reader.hpp)
add_library(robossis::urdf ALIAS robossis_urdf)
set_target_properties(robossis_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)
target_include_directories(robossis_urdf PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(robossis_urdf PUBLIC robossis::core PRIVATE urdfdom::urdfdom_model)
# Data directory lookup (urdf_reader.cpp data_dir()): $ROBOSSIS_DATA_DIR, then the installed urdf/ next to
# the binary holding this code (relocatable installs), then the configured install prefix's, then the source
# tree's urdf/ (a build tree).
target_compile_definitions(robossis_urdf PRIVATE
  ROBOSSIS_DEFAULT_DATA_DIR="${ROBOSSIS_URDF_DIR}"
  ROBOSSIS_INSTALLED_DATA_DIR="${ROBOSSIS_INSTALLED_URDF_DIR}"
  ROBOSSIS_DATA_DIR_FROM_LIBDIR="${ROBOSSIS_URDF_DIR_FROM_LIBDIR}"
  ROBOSSIS_DATA_DIR_FROM_BINDIR="${ROBOSSIS_URDF_DIR_FROM_BINDIR}")
target_link_libraries(robossis_urdf PRIVATE ${CMAKE_DL_LIBS})
robossis_target_warnings(robossis_urdf)

target_link_libraries(robossis_robossis INTERFACE robossis_urdf)
# Static by default: urdfdom is exported as $<LINK_ONLY:>, so the package must find it.
robossis_install_component(robossis_urdf FIND_DEPENDENCY urdfdom)
