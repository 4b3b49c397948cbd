# One Qt Test executable per test_<class>.cpp, named after the file.
set(KINEMA_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(kinema_add_tests module)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
    foreach(source ${sources})
        get_filename_component(name ${source} NAME_WE)
        set(target ${module}_${name})
        add_executable(${target} ${source})
        set_target_properties(${target} PROPERTIES AUTOMOC ON)
        target_link_libraries(${target} PRIVATE ${ARGN} Qt6::Test kinema_testsupport)
        add_test(NAME ${module}.${name} COMMAND ${target})
        set_tests_properties(${module}.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    endforeach()
endfunction()

add_library(kinema_testsupport INTERFACE)
target_include_directories(kinema_testsupport INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(kinema_testsupport INTERFACE KINEMA_TEST_DATA="${KINEMA_TEST_DATA}"
    KINEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(motion)
add_subdirectory(formats)
add_subdirectory(analysis)
add_subdirectory(cli)
add_subdirectory(fuzz)
if(KINEMA_BUILD_BENCH)
    add_subdirectory(bench)
endif()
