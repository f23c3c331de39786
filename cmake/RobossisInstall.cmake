# Install and export logic: `cmake --install <build> [--prefix <dir>]` installs the headers, the compiled
# components, the bundled URDFs, the CMake package (robossis::<component> targets) and robossis.pc.
#
# Area libraries call, from their own CMakeLists.txt:
#   robossis_install_component(<target> [FIND_DEPENDENCY "<find_package args>" ...])
# which installs <target> into the export set robossisTargets (consumers see robossis::<EXPORT_NAME>) and
# records the find_dependency() calls robossisConfig.cmake must make before loading the targets (needed for
# every imported target a static library links, even PRIVATE ones: CMake exports them as $<LINK_ONLY:>).
# The top-level CMakeLists.txt calls robossis_finalize_install() once, after every area is added.

include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ROBOSSIS_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/robossis" CACHE STRING
  "Where robossisConfig.cmake is installed (relative to the prefix)")
set(ROBOSSIS_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/robossis" CACHE STRING
  "Where the bundled data (urdf/) is installed (relative to the prefix)")

# Paths from an installed library or program to the installed URDF directory; compiled into robossis_urdf
# so that a relocated install (cmake --install --prefix <anywhere>) still finds its data.
file(RELATIVE_PATH ROBOSSIS_URDF_DIR_FROM_LIBDIR "/_p/${CMAKE_INSTALL_LIBDIR}" "/_p/${ROBOSSIS_INSTALL_DATADIR}/urdf")
file(RELATIVE_PATH ROBOSSIS_URDF_DIR_FROM_BINDIR "/_p/${CMAKE_INSTALL_BINDIR}" "/_p/${ROBOSSIS_INSTALL_DATADIR}/urdf")
if(IS_ABSOLUTE "${ROBOSSIS_INSTALL_DATADIR}")
  set(ROBOSSIS_INSTALLED_URDF_DIR "${ROBOSSIS_INSTALL_DATADIR}/urdf")
else()
  set(ROBOSSIS_INSTALLED_URDF_DIR "${CMAKE_INSTALL_PREFIX}/${ROBOSSIS_INSTALL_DATADIR}/urdf")
endif()

function(robossis_install_component target)
  cmake_parse_arguments(ARG "" "" "FIND_DEPENDENCY" ${ARGN})
  get_property(_done GLOBAL PROPERTY ROBOSSIS_INSTALLED_COMPONENTS)
  if(target IN_LIST _done)
    return()
  endif()
  install(TARGETS ${target} EXPORT robossisTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT robossis
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT robossis
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT robossis
    INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  set_property(GLOBAL APPEND PROPERTY ROBOSSIS_INSTALLED_COMPONENTS ${target})
  foreach(_dep IN LISTS ARG_FIND_DEPENDENCY)
    set_property(GLOBAL APPEND PROPERTY ROBOSSIS_FIND_DEPENDENCIES "${_dep}")
  endforeach()
endfunction()

function(robossis_finalize_install)
  # Safety net: a compiled library linked into the umbrella without calling robossis_install_component()
  # would make install(EXPORT) fail at generate time for everyone; install it here and say so.
  get_target_property(_umbrella_libs robossis_robossis INTERFACE_LINK_LIBRARIES)
  get_property(_done GLOBAL PROPERTY ROBOSSIS_INSTALLED_COMPONENTS)
  set(_pc_libs "")
  foreach(_lib IN LISTS _umbrella_libs)
    if(NOT TARGET ${_lib})
      continue()
    endif()
    get_target_property(_aliased ${_lib} ALIASED_TARGET)
    if(_aliased)
      set(_lib ${_aliased})
    endif()
    get_target_property(_imported ${_lib} IMPORTED)
    get_target_property(_type ${_lib} TYPE)
    if(_imported OR _lib STREQUAL "robossis_core")
      continue()
    endif()
    if(NOT _lib IN_LIST _done)
      message(WARNING "robossis: ${_lib} is linked into robossis::robossis but did not call "
        "robossis_install_component(${_lib}); installing it here")
      robossis_install_component(${_lib})
    endif()
    if(NOT _type STREQUAL "INTERFACE_LIBRARY")
      string(APPEND _pc_libs " -l$<TARGET_FILE_BASE_NAME:${_lib}>")
    endif()
  endforeach()

  # Everything here is in the install component "robossis" (the Python package has its own, "python").
  install(TARGETS robossis_core robossis_robossis EXPORT robossisTargets
    INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/robossis" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
    COMPONENT robossis)
  install(DIRECTORY "${ROBOSSIS_URDF_DIR}/" DESTINATION "${ROBOSSIS_INSTALL_DATADIR}/urdf"
    COMPONENT robossis FILES_MATCHING PATTERN "*.urdf" PATTERN "*.json")

  install(EXPORT robossisTargets NAMESPACE robossis:: DESTINATION "${ROBOSSIS_INSTALL_CMAKEDIR}"
    COMPONENT robossis)

  # Component names (EXPORT_NAME of every installed target) for find_package(... COMPONENTS ...).
  get_property(_done GLOBAL PROPERTY ROBOSSIS_INSTALLED_COMPONENTS)
  set(ROBOSSIS_CONFIG_COMPONENTS core robossis)
  foreach(_t IN LISTS _done)
    get_target_property(_name ${_t} EXPORT_NAME)
    if(NOT _name)
      set(_name ${_t})
    endif()
    list(APPEND ROBOSSIS_CONFIG_COMPONENTS ${_name})
  endforeach()
  # A static component exports even its PRIVATE imported dependencies ($<LINK_ONLY:Pkg::lib>), so the
  # package must find them: deduce find_dependency(Pkg) from each imported Pkg::target it links.
  get_property(_deps GLOBAL PROPERTY ROBOSSIS_FIND_DEPENDENCIES)
  foreach(_t IN LISTS _done)
    get_target_property(_type ${_t} TYPE)
    get_target_property(_links ${_t} INTERFACE_LINK_LIBRARIES)
    if(_type STREQUAL "STATIC_LIBRARY")
      get_target_property(_private ${_t} LINK_LIBRARIES)
      list(APPEND _links ${_private})
    endif()
    # Imported targets are directory-scoped (find_package in the area's CMakeLists.txt), so judge by name.
    foreach(_dep IN LISTS _links)
      if(_dep MATCHES "^(\\$<LINK_ONLY:)?([A-Za-z0-9_]+)::")
        set(_pkg "${CMAKE_MATCH_2}")
        if(NOT _pkg STREQUAL "robossis" AND NOT _pkg STREQUAL "Eigen3")
          list(APPEND _deps "${_pkg}")
        endif()
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES _deps)
  set(ROBOSSIS_CONFIG_FIND_DEPENDENCIES "")
  foreach(_dep IN LISTS _deps)
    string(APPEND ROBOSSIS_CONFIG_FIND_DEPENDENCIES "find_dependency(${_dep})\n")
  endforeach()
  set(ROBOSSIS_CONFIG_DATADIR "${ROBOSSIS_INSTALL_DATADIR}/urdf")

  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/robossisConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/robossisConfig.cmake"
    INSTALL_DESTINATION "${ROBOSSIS_INSTALL_CMAKEDIR}" PATH_VARS ROBOSSIS_CONFIG_DATADIR)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/robossisConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/robossisConfig.cmake" "${PROJECT_BINARY_DIR}/robossisConfigVersion.cmake"
    DESTINATION "${ROBOSSIS_INSTALL_CMAKEDIR}" COMPONENT robossis)

  # pkg-config. The compiled components are static by default, so what they link (urdfdom) is a public
  # Requires, not Requires.private. ${pcfiledir} keeps the file relocatable like the CMake package.
  # pkg-config names of the CMake packages the components need (unknown ones are left to the user).
  set(ROBOSSIS_PC_REQUIRES "eigen3")
  set(_pc_name_urdfdom "urdfdom tinyxml")  # urdf_reader.cpp calls tinyxml itself; urdfdom.pc omits it
  set(_pc_name_PNG libpng)
  set(_pc_name_fcl fcl)
  foreach(_dep IN LISTS _deps)
    string(REGEX REPLACE " .*" "" _pkg "${_dep}")
    if(DEFINED _pc_name_${_pkg})
      string(APPEND ROBOSSIS_PC_REQUIRES " ${_pc_name_${_pkg}}")
    elseif(_pkg STREQUAL "Threads")
      string(APPEND _pc_libs " -pthread")
    endif()
  endforeach()
  if(TARGET robossis_urdf AND CMAKE_DL_LIBS)
    string(APPEND _pc_libs " -l${CMAKE_DL_LIBS}")  # dladdr() for the data directory lookup
  endif()
  set(ROBOSSIS_PC_LIBS "${_pc_libs}")
  file(RELATIVE_PATH ROBOSSIS_PC_TO_PREFIX "/_p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/_p")
  string(REGEX REPLACE "/$" "" ROBOSSIS_PC_TO_PREFIX "${ROBOSSIS_PC_TO_PREFIX}")
  set(ROBOSSIS_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
  set(ROBOSSIS_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
  set(ROBOSSIS_PC_DATADIR "${ROBOSSIS_INSTALL_DATADIR}")
  # Two versions of each file: the installed one (relocatable, in <build>/pkgconfig-install/, which
  # pkg-config never finds by itself) and the build tree's own in <build>/pkgconfig/, with absolute paths
  # to the source headers and the built libraries, so PKG_CONFIG_PATH=<build>/pkgconfig works before any
  # install.
  set(_pc_install_dir "${PROJECT_BINARY_DIR}/pkgconfig-install")
  set(_pc_build_dir "${PROJECT_BINARY_DIR}/pkgconfig")
  set(_pc_build_libdirs "")
  foreach(_lib IN LISTS _done)
    get_target_property(_type ${_lib} TYPE)
    if(NOT _type STREQUAL "INTERFACE_LIBRARY")
      string(APPEND _pc_build_libdirs " -L$<TARGET_FILE_DIR:${_lib}>")
    endif()
  endforeach()
  foreach(_pc IN ITEMS robossis robossis_c)
    if(_pc STREQUAL "robossis_c" AND NOT TARGET robossis_c)
      continue()
    endif()
    configure_file("${PROJECT_SOURCE_DIR}/cmake/${_pc}.pc.in" "${_pc_install_dir}/${_pc}.pc.configured" @ONLY)
    file(GENERATE OUTPUT "${_pc_install_dir}/${_pc}.pc" INPUT "${_pc_install_dir}/${_pc}.pc.configured")
    install(FILES "${_pc_install_dir}/${_pc}.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig" COMPONENT robossis)
    # The build tree's: same file, with the prefix lines replaced by the build and source tree's paths.
    file(READ "${_pc_install_dir}/${_pc}.pc.configured" _text)
    string(REGEX REPLACE "prefix=[^\n]*\nincludedir=[^\n]*\nlibdir=[^\n]*\n(datadir=[^\n]*\n)?"
      "# robossis build tree (not relocatable; the installed file is in <prefix>/${CMAKE_INSTALL_LIBDIR}/pkgconfig)\nincludedir=${PROJECT_SOURCE_DIR}/include\ndatadir=${PROJECT_SOURCE_DIR}\n"
      _text "${_text}")
    string(REPLACE "-L\${libdir}" "${_pc_build_libdirs}" _text "${_text}")
    file(GENERATE OUTPUT "${_pc_build_dir}/${_pc}.pc" CONTENT "${_text}")
  endforeach()
endfunction()
