# The BVH reader's fuzz target, in two builds:
# - KINEMA_FUZZ=ON (the `fuzz` preset, clang): the libFuzzer binary
#   fuzz_bvhreader that `tools/dev fuzz SECONDS` runs;
# - the normal test build: a replay driver that feeds every file of seeds/
#   and regressions/ to the same target once, as the ctest fuzz.bvhreader_replay.
if(KINEMA_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "KINEMA_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
    endif()
    set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    # Coverage feedback and the sanitizers must reach the code under test, not
    # only the target's own file.
    foreach(library kinema_bvh kinema_motion)
        target_compile_options(${library} PRIVATE ${fuzz_flags})
    endforeach()
    add_executable(fuzz_bvhreader fuzz_bvhreader.cpp)
    target_compile_options(fuzz_bvhreader PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(fuzz_bvhreader PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_bvhreader PRIVATE Kinema::Bvh)
else()
    add_executable(fuzz_bvhreader_replay fuzz_bvhreader.cpp replay.cpp)
    target_link_libraries(fuzz_bvhreader_replay PRIVATE Kinema::Bvh)
    add_test(NAME fuzz.bvhreader_replay
             COMMAND fuzz_bvhreader_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
    set_tests_properties(fuzz.bvhreader_replay PROPERTIES TIMEOUT 300)
endif()
