# One Qt Test executable per test_<class>.cpp, named after the file.
#
# Qt Test puts the test's source and build folders on every compile line, for
# QFINDTESTDATA, which no test here uses (they find their data through
# support/testpaths.h). Those absolute paths would make every test file of a
# second clone miss ccache, so only the library's own definition stays.
set_property(TARGET Qt6::Test PROPERTY INTERFACE_COMPILE_DEFINITIONS QT_TESTLIB_LIB)
set(KINEMA_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# kinema_add_tests(module libs...) for tests without a window (offscreen);
# kinema_add_gui_tests(module libs...) for tests that open real windows with
# OpenGL: they run on an X display, a private Xvfb when there is none.
function(kinema_add_test_executables module gui)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
    foreach(source ${sources})
        get_filename_component(name ${source} NAME_WE)
        set(target ${module}_${name})
        add_executable(${target} ${source})
        set_target_properties(${target} PROPERTIES AUTOMOC ON)
        target_link_libraries(${target} PRIVATE ${ARGN} Qt6::Test kinema_testsupport)
        if(gui)
            add_test(NAME ${module}.${name} COMMAND ${KINEMA_RUN_WITH_DISPLAY} $<TARGET_FILE:${target}>)
            set_tests_properties(${module}.${name} PROPERTIES TIMEOUT 600
                ENVIRONMENT "KINEMA_TEST_ARTIFACTS=${KINEMA_TEST_ARTIFACTS}")
        else()
            add_test(NAME ${module}.${name} COMMAND ${target})
            set_tests_properties(${module}.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
        endif()
    endforeach()
endfunction()
function(kinema_add_tests module)
    kinema_add_test_executables(${module} OFF ${ARGN})
endfunction()
function(kinema_add_gui_tests module)
    kinema_add_test_executables(${module} ON ${ARGN})
endfunction()
set(KINEMA_RUN_WITH_DISPLAY ${CMAKE_CURRENT_SOURCE_DIR}/support/run-with-display)
# Screenshots GUI tests write, to be looked at.
set(KINEMA_TEST_ARTIFACTS ${PROJECT_BINARY_DIR}/test-artifacts)

# The folders and programs the tests use, in one generated source
# (support/testpaths.h says why not as compile definitions).
configure_file(support/testpaths.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/testpaths.cpp.configured @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/testpaths.cpp INPUT ${CMAKE_CURRENT_BINARY_DIR}/testpaths.cpp.configured)
add_library(kinema_testsupport STATIC support/testpaths.h ${CMAKE_CURRENT_BINARY_DIR}/testpaths.cpp)
target_include_directories(kinema_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(kinema_testsupport PUBLIC Qt6::Core)

add_subdirectory(runtime)
add_subdirectory(motion)
add_subdirectory(formats)
add_subdirectory(analysis)
add_subdirectory(synthesis)
add_subdirectory(posetree)
add_subdirectory(cli)
add_subdirectory(document)
add_subdirectory(editing)
add_subdirectory(plugins)
add_subdirectory(views)
add_subdirectory(app)
add_subdirectory(install)
add_subdirectory(fuzz)
if(KINEMA_BUILD_BENCH)
    add_subdirectory(bench)
endif()
