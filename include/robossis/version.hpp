/// @file
/// Library version. The single source of the version number: the top-level CMakeLists.txt reads it from
/// here for project(VERSION), the CMake package and the pkg-config files.
#pragma once

#define ROBOSSIS_VERSION_MAJOR 0
#define ROBOSSIS_VERSION_MINOR 1
#define ROBOSSIS_VERSION_PATCH 0
#define ROBOSSIS_VERSION "0.1.0"
