cmake_minimum_required(VERSION 3.25)
project(Kinema VERSION 0.1.0 DESCRIPTION "Motion capture editing suite" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(KINEMA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KINEMA_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(KINEMA_BUILD_TESTS "Build the tests" ON)
option(KINEMA_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(KINEMA_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# The fuzz build compiles only what the BVH reader needs: std, Eigen, motion.
if(NOT KINEMA_FUZZ)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Test)
    find_package(assimp 5 REQUIRED CONFIG)
endif()

set(CMAKE_AUTOMOC OFF)

# Public headers live at each module's root and are included as <module/header.h>.
function(kinema_module target alias)
    add_library(${target} ${ARGN})
    add_library(${alias} ALIAS ${target})
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/modules)
endfunction()

add_subdirectory(modules/motion)
add_subdirectory(modules/formats)
if(NOT KINEMA_FUZZ)
    add_subdirectory(modules/analysis)
    add_subdirectory(app/kinema-cli)
endif()

if(KINEMA_FUZZ)
    add_subdirectory(tests/fuzz)
elseif(KINEMA_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
