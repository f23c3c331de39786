# robossis::contact: the double-precision paths of the SAT contact solver (include/robossis/contact/sat.hpp):
# the SSE2 core and the AVX2 / AVX-512 builds of the SIMD core with the CPU dispatch that picks one at run
# time. Compiled once so that code including sat.hpp sees neither intrinsics nor the cores' macros; the
# portable core (any scalar type) stays in the headers. Linked into robossis::core, so every user of the
# contact headers gets it. Default flags only (no -m flags): the SIMD builds use function target attributes.
add_library(robossis_contact
  sat_dispatch.cpp
  sat_simd_avx2.cpp
  sat_simd_avx512.cpp
  sat_sse2.cpp)
add_library(robossis::contact ALIAS robossis_contact)
set_target_properties(robossis_contact PROPERTIES EXPORT_NAME contact POSITION_INDEPENDENT_CODE ON)
target_compile_features(robossis_contact PUBLIC cxx_std_17)
target_include_directories(robossis_contact PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(robossis_contact PUBLIC Eigen3::Eigen)
robossis_target_warnings(robossis_contact)

target_link_libraries(robossis_core INTERFACE robossis_contact)
# Also on the umbrella, so that robossis.pc lists -lrobossis_contact.
target_link_libraries(robossis_robossis INTERFACE robossis_contact)
robossis_install_component(robossis_contact)
