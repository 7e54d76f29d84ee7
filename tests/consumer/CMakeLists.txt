# A firmware or host project that takes in the Upright library the way CMake
# projects take in others (tests/consumer/check.sh builds it every way):
#   UPRIGHT_CONSUME=subdirectory  add_subdirectory(lib)
#   UPRIGHT_CONSUME=fetchcontent  FetchContent from a local source directory
#   UPRIGHT_CONSUME=package       find_package(upright) from `make install`
cmake_minimum_required(VERSION 3.14)
project(upright_consumer LANGUAGES C)

set(UPRIGHT_CONSUME "subdirectory" CACHE STRING "subdirectory, fetchcontent or package")
set(UPRIGHT_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../../lib" CACHE PATH "the library's lib/ directory")

if(UPRIGHT_CONSUME STREQUAL "subdirectory")
  add_subdirectory(${UPRIGHT_SOURCE_DIR} upright)
elseif(UPRIGHT_CONSUME STREQUAL "fetchcontent")
  include(FetchContent)
  FetchContent_Declare(upright SOURCE_DIR ${UPRIGHT_SOURCE_DIR})
  FetchContent_MakeAvailable(upright)
elseif(UPRIGHT_CONSUME STREQUAL "package")
  find_package(upright 0.1 REQUIRED CONFIG)
else()
  message(FATAL_ERROR "UPRIGHT_CONSUME must be subdirectory, fetchcontent or package, not '${UPRIGHT_CONSUME}'")
endif()

if(CMAKE_CROSSCOMPILING)
  # a bare-metal image: the controller's step in a main loop, linked for the core
  add_executable(consumer_fw fw_main.c)
  target_link_libraries(consumer_fw PRIVATE upright::upright)
  target_link_options(consumer_fw PRIVATE --specs=nosys.specs --specs=nano.specs)
else()
  add_executable(consumer main.c)
  target_link_libraries(consumer PRIVATE upright::upright)
endif()
