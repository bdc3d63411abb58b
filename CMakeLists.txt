cmake_minimum_required(VERSION 3.25)
project(SkinScreenStudio VERSION 0.1.0
        DESCRIPTION "Design studio that predicts and fabricates colour tattoos on any skin"
        HOMEPAGE_URL "https://example.invalid/skinscreen"
        LANGUAGES CXX)

option(SKINSCREEN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SKINSCREEN_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(SKINSCREEN_BUILD_UI "Build the Qt studio (ui/ and the GUI application)" ON)
option(SKINSCREEN_BUILD_FUZZERS "Build the libFuzzer targets (clang; the fuzz preset). Without it they
       are built as replays of their corpora, run by the test suite" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(SKINSCREEN_CCACHE ccache)
if(SKINSCREEN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SKINSCREEN_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SkinScreenDependencies)
include(SkinScreenEmbed)

if(SKINSCREEN_BUILD_TESTS OR SKINSCREEN_BUILD_FUZZERS)
    enable_testing()
endif()

add_subdirectory(resources)
add_subdirectory(core)
if(SKINSCREEN_BUILD_UI)
    add_subdirectory(ui)
endif()
if(SKINSCREEN_BUILD_UI)
    add_subdirectory(app)
    add_subdirectory(translations)
endif()
if(SKINSCREEN_BUILD_TESTS OR SKINSCREEN_BUILD_BENCHMARKS OR SKINSCREEN_BUILD_FUZZERS)
    add_subdirectory(tests)
endif()
add_subdirectory(packaging)
