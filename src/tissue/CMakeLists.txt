# robossis::tissue: the muscle-set loader. nlohmann-json (header-only; Debian's nlohmann-json3-dev, in the
# quick start's package list) stays PRIVATE to it, so the public tissue headers need only Eigen.
find_package(nlohmann_json 3.9 REQUIRED)

add_library(robossis_tissue load_muscles.cpp)
add_library(robossis::tissue ALIAS robossis_tissue)
set_target_properties(robossis_tissue PROPERTIES EXPORT_NAME tissue POSITION_INDEPENDENT_CODE ON)
target_link_libraries(robossis_tissue PUBLIC robossis::core PRIVATE robossis_urdf nlohmann_json::nlohmann_json)
robossis_target_warnings(robossis_tissue)

target_link_libraries(robossis_robossis INTERFACE robossis_tissue)
robossis_install_component(robossis_tissue FIND_DEPENDENCY "nlohmann_json 3.9")
