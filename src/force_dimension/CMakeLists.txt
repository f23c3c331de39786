# robossis::force_dimension: ForceDimensionDevice (include/robossis/device/force_dimension.hpp) over the
# Force Dimension SDK. Off by default; the SDK is not redistributable, point FD_SDK_DIR at your copy
# (the directory holding include/dhdc.h and lib/). docs/real_sigma7.md walks through it.
option(ROBOSSIS_WITH_FORCE_DIMENSION "Build the Force Dimension (Sigma.7) device adapter; needs the SDK in FD_SDK_DIR" OFF)
set(FD_SDK_DIR "$ENV{FD_SDK_DIR}" CACHE PATH "Force Dimension SDK root (holds include/dhdc.h)")
if(NOT ROBOSSIS_WITH_FORCE_DIMENSION)
  return()
endif()

find_path(ROBOSSIS_DHD_INCLUDE_DIR dhdc.h HINTS "${FD_SDK_DIR}/include" NO_DEFAULT_PATH)
find_library(ROBOSSIS_DHD_LIBRARY NAMES dhd dhdms64 dhdms
  HINTS "${FD_SDK_DIR}/lib" "${FD_SDK_DIR}/lib/release"
  PATH_SUFFIXES lin-x86_64-gcc lin-aarch64-gcc mac-x86_64-clang mac-arm64-clang win64 NO_DEFAULT_PATH)
if(NOT ROBOSSIS_DHD_INCLUDE_DIR OR NOT ROBOSSIS_DHD_LIBRARY)
  message(WARNING "robossis: ROBOSSIS_WITH_FORCE_DIMENSION=ON but the SDK was not found under FD_SDK_DIR='${FD_SDK_DIR}' "
    "(need include/dhdc.h and the dhd library): the Force Dimension adapter is not built")
  return()
endif()
message(STATUS "robossis: Force Dimension adapter with ${ROBOSSIS_DHD_LIBRARY}")

add_library(robossis_force_dimension force_dimension_device.cpp)
add_library(robossis::force_dimension ALIAS robossis_force_dimension)
set_target_properties(robossis_force_dimension PROPERTIES EXPORT_NAME force_dimension POSITION_INDEPENDENT_CODE ON)
target_include_directories(robossis_force_dimension PRIVATE "${ROBOSSIS_DHD_INCLUDE_DIR}")
target_link_libraries(robossis_force_dimension PUBLIC robossis::core PRIVATE "${ROBOSSIS_DHD_LIBRARY}")
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  # The static Linux SDK needs libusb-1.0, pthreads, rt and dl.
  find_library(ROBOSSIS_USB_LIBRARY usb-1.0)
  find_package(Threads REQUIRED)
  target_link_libraries(robossis_force_dimension PRIVATE $<$<BOOL:${ROBOSSIS_USB_LIBRARY}>:${ROBOSSIS_USB_LIBRARY}>
    Threads::Threads rt ${CMAKE_DL_LIBS})
endif()
robossis_target_warnings(robossis_force_dimension)
robossis_install_component(robossis_force_dimension)
