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
# The fuzz build compiles only what the BVH reader needs: std, Eigen, runtime, motion.
if(NOT KINEMA_FUZZ)
    find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test LinguistTools)
    find_package(assimp 5 REQUIRED CONFIG)
    find_package(OpenGL REQUIRED)
    find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgViewer osgGA osgDB osgText osgUtil)
    # OpenSceneGraph's find module gives variables, not targets.
    add_library(kinema_osg INTERFACE)
    target_include_directories(kinema_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
    target_link_libraries(kinema_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)
endif()

include(GNUInstallDirs)
# Plugins land in one folder of the build tree, which the loader searches, and
# in lib/kinema/plugins when installed.
set(KINEMA_PLUGIN_BUILD_DIR ${PROJECT_BINARY_DIR}/plugins)
set(KINEMA_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/kinema/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

set(CMAKE_AUTOMOC OFF)

# Public headers live at each module's root and are included as <module/header.h>.
# Shared, so the application and its plugins share one copy of every module
# (one Document meta-object, one set of statics); static in the fuzz build.
#
# Each library exports only its public API: hidden visibility by default, and
# the declarations of its public headers marked with KINEMA_<LIB>_EXPORT from
# <module/<lib>export.h>, generated into the build tree (exports/) and
# installed beside the module's headers. A library's name drops "kinema_":
# kinema_bvh in modules/formats gives <formats/bvhexport.h> and
# KINEMA_BVH_EXPORT. The fuzz build's static libraries define
# KINEMA_<LIB>_STATIC_DEFINE, which empties the macros.
include(GenerateExportHeader)
function(kinema_module target alias)
    if(KINEMA_FUZZ)
        add_library(${target} STATIC ${ARGN})
    else()
        add_library(${target} SHARED ${ARGN})
        install(TARGETS ${target} EXPORT KinemaTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    endif()
    add_library(${alias} ALIAS ${target})
    string(REPLACE "Kinema::" "" export_name ${alias})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name}
        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

    get_filename_component(module ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    string(REGEX REPLACE "^kinema_" "" library ${target})
    set(export_header ${PROJECT_BINARY_DIR}/exports/${module}/${library}export.h)
    generate_export_header(${target} BASE_NAME kinema_${library} EXPORT_FILE_NAME ${export_header})
    if(KINEMA_FUZZ)
        string(TOUPPER kinema_${library}_STATIC_DEFINE static_define)
        target_compile_definitions(${target} PUBLIC ${static_define})
    else()
        install(FILES ${export_header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/kinema/${module})
    endif()
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/modules>
        $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/exports> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/kinema>)
endfunction()

add_subdirectory(modules/runtime)
add_subdirectory(modules/motion)
add_subdirectory(modules/formats)
if(NOT KINEMA_FUZZ)
    add_subdirectory(modules/analysis)
    add_subdirectory(modules/synthesis)
    add_subdirectory(modules/posetree)
    add_subdirectory(modules/document)
    add_subdirectory(modules/editing)
    add_subdirectory(modules/views)
    add_subdirectory(plugins)
    add_subdirectory(app/kinema-cli)
    add_subdirectory(app/kinema)
endif()

if(NOT KINEMA_FUZZ)
    include(cmake/KinemaPackage.cmake)
    include(cmake/KinemaDesktop.cmake)
    include(cmake/KinemaCPack.cmake)
endif()

if(KINEMA_FUZZ)
    add_subdirectory(tests/fuzz)
elseif(KINEMA_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
