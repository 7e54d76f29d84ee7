# Upright controller library: the way CMake firmware projects (Zephyr, ESP-IDF,
# the Pico SDK, STM32Cube) take in a library, by add_subdirectory() or
# FetchContent, and an installed package (find_package, pkg-config) for hosts.
#
#   add_subdirectory(path/to/upright/lib)         # or FetchContent_MakeAvailable(upright)
#   target_link_libraries(app PRIVATE upright::upright)
#
# UPRIGHT_VARIANT selects what is built: "both" (default), "fixed" (integer
# arithmetic only, for cores without an FPU such as the Cortex-M0+) or "float"
# (single precision, and the analysis helpers, which use math.h). The sources
# and flags are the ones the project's Makefile builds and tests.
cmake_minimum_required(VERSION 3.13)
project(upright VERSION 0.1.0 DESCRIPTION "PDF posture control: ground reaction force balance controller"
        LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(UPRIGHT_VARIANT "both" CACHE STRING "both, fixed or float")
set_property(CACHE UPRIGHT_VARIANT PROPERTY STRINGS both fixed float)
if(NOT UPRIGHT_VARIANT MATCHES "^(both|fixed|float)$")
  message(FATAL_ERROR "UPRIGHT_VARIANT must be both, fixed or float, not '${UPRIGHT_VARIANT}'")
endif()

# the sources by part, from their one list (sources.txt: "part path" a line)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/sources.txt _upr_lines REGEX "^[a-z]+[ \t]+[^ \t]+")
foreach(_upr_line IN LISTS _upr_lines)
  string(REGEX MATCH "^([a-z]+)[ \t]+([^ \t]+)" _upr_m "${_upr_line}")
  list(APPEND _upr_part_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
set(_upr_src ${_upr_part_common})
if(UPRIGHT_VARIANT STREQUAL "both" OR UPRIGHT_VARIANT STREQUAL "fixed")
  list(APPEND _upr_src ${_upr_part_fixed})
endif()
if(UPRIGHT_VARIANT STREQUAL "both" OR UPRIGHT_VARIANT STREQUAL "float")
  list(APPEND _upr_src ${_upr_part_float} ${_upr_part_analysis})
endif()

add_library(upright STATIC ${_upr_src})
add_library(upright::upright ALIAS upright)
target_include_directories(upright PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(upright PUBLIC c_std_99)
set_target_properties(upright PROPERTIES C_EXTENSIONS OFF)
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(upright PRIVATE -Wall -Wextra -pedantic -Wconversion -Wdouble-promotion -Wshadow)
endif()
# upr_analysis uses math.h; the fixed-point variant needs no libm.
set(_upr_libs "")
if(NOT UPRIGHT_VARIANT STREQUAL "fixed")
  find_library(UPRIGHT_LIBM m)
  if(UPRIGHT_LIBM)
    target_link_libraries(upright PUBLIC m)
    set(_upr_libs "-lm")
  endif()
endif()

install(TARGETS upright EXPORT uprightTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/upright DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT uprightTargets NAMESPACE upright:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/upright)
configure_package_config_file(uprightConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/uprightConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/upright)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/uprightConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uprightConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/uprightConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/upright)
set(UPRIGHT_PC_LIBS_PRIVATE "${_upr_libs}")
configure_file(upright.pc.in ${CMAKE_CURRENT_BINARY_DIR}/upright.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/upright.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
