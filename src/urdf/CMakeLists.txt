# robossis::urdf: the URDF loaders (Robossis, Sigma.7, ...). urdfdom (and the tinyxml it is built on) stay
# PRIVATE to this library, so the public headers need only Eigen. Every src/urdf/*.cpp is compiled in.
find_package(urdfdom REQUIRED)

file(GLOB _robossis_urdf_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(robossis_urdf ${_robossis_urdf_sources})
add_library(robossis::urdf ALIAS robossis_urdf)
set_target_properties(robossis_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)
target_include_directories(robossis_urdf PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(robossis_urdf PUBLIC robossis::core PRIVATE urdfdom::urdfdom_model)
# Compiled-in default data directory (overridable at run time by the ROBOSSIS_DATA_DIR environment variable).
target_compile_definitions(robossis_urdf PRIVATE ROBOSSIS_DEFAULT_DATA_DIR="${ROBOSSIS_URDF_DIR}")
robossis_target_warnings(robossis_urdf)

target_link_libraries(robossis_robossis INTERFACE robossis_urdf)
