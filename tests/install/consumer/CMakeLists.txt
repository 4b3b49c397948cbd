# A project outside Kinema's tree, configured by tests/install against an
# installed prefix: find_package(Kinema) must come from KINEMA_EXPECTED_PREFIX
# (not another Kinema on the machine), give kinema_plugin() and the module
# targets, and generating checks that each imported target's library and
# include folder exist in that prefix. It is configured, not built: the test
# build's libraries are sanitizer-instrumented, which a plain consumer cannot
# link.
cmake_minimum_required(VERSION 3.25)
project(KinemaConsumer LANGUAGES CXX)

find_package(Kinema 0.1 REQUIRED CONFIG)
message(STATUS "Kinema ${Kinema_VERSION} from ${Kinema_DIR}")

if(KINEMA_EXPECTED_PREFIX)
    file(REAL_PATH "${KINEMA_EXPECTED_PREFIX}" expected)
    file(REAL_PATH "${Kinema_DIR}" found)
    string(FIND "${found}" "${expected}/" at)
    if(NOT at EQUAL 0)
        message(FATAL_ERROR "find_package(Kinema) found ${found}, not the package in ${expected}")
    endif()
    file(REAL_PATH "${KINEMA_PLUGIN_DIR}" plugin_dir)
    string(FIND "${plugin_dir}" "${expected}/" at)
    if(NOT at EQUAL 0 OR NOT IS_DIRECTORY "${plugin_dir}")
        message(FATAL_ERROR "KINEMA_PLUGIN_DIR is ${KINEMA_PLUGIN_DIR}, not a folder in ${expected}")
    endif()
endif()
if(NOT COMMAND kinema_plugin)
    message(FATAL_ERROR "the Kinema package does not define kinema_plugin()")
endif()
foreach(target Motion Formats Analysis Document Editing Views)
    if(NOT TARGET Kinema::${target})
        message(FATAL_ERROR "the Kinema package has no target Kinema::${target}")
    endif()
endforeach()

add_executable(consumer_clipinfo clipinfo.cpp)
target_link_libraries(consumer_clipinfo PRIVATE Kinema::Formats Kinema::Views)
