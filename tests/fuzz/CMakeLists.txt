# The readers' fuzz targets. Each is one LLVMFuzzerTestOneInput, built two ways:
# - as a libFuzzer binary that `tools/dev fuzz SECONDS READER` runs;
# - in the normal test build, as a replay driver (replay.cpp) that feeds every
#   file of the reader's seeds/ and regressions/ to the same target once, as
#   a ctest fuzz.<reader>_replay.
#
# The BVH reader knows only std and the motion module: KINEMA_FUZZ=ON (the
# `fuzz` preset, clang) builds it and nothing else. The other readers need Qt
# and the modules above: their libFuzzer binaries come from a normal tree
# configured with clang, KINEMA_SANITIZE and KINEMA_FUZZ_READERS
# (build/fuzz-readers, which `tools/dev fuzz` configures), where only these
# targets are built.
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

function(kinema_fuzzer name)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

function(kinema_fuzz_replay name folder)
    add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay.cpp)
    add_test(NAME fuzz.${name}_replay COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/${folder}seeds
                                              ${CMAKE_CURRENT_SOURCE_DIR}/${folder}regressions)
    set_tests_properties(fuzz.${name}_replay PROPERTIES TIMEOUT 300)
endfunction()

if(KINEMA_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "KINEMA_FUZZ needs clang++ (libFuzzer); use the fuzz preset")
    endif()
    # Coverage feedback and the sanitizers must reach the code under test, not
    # only the target's own file.
    foreach(library kinema_bvh kinema_motion)
        target_compile_options(${library} PRIVATE ${fuzz_flags})
    endforeach()
    kinema_fuzzer(bvhreader)
    target_link_libraries(fuzz_bvhreader PRIVATE Kinema::Bvh)
    return()
endif()

kinema_fuzz_replay(bvhreader "")
target_link_libraries(fuzz_bvhreader_replay PRIVATE Kinema::Bvh)

option(KINEMA_FUZZ_READERS "Build libFuzzer binaries of the tree, project and edit-script readers (clang)" OFF)
if(KINEMA_FUZZ_READERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "KINEMA_FUZZ_READERS needs clang++ (libFuzzer)")
    endif()
    foreach(library kinema_runtime kinema_motion kinema_bvh kinema_formats kinema_analysis kinema_synthesis
                    kinema_posetree kinema_document kinema_editing kinema_posepropagation_core)
        target_compile_options(${library} PRIVATE ${fuzz_flags})
    endforeach()
endif()

# The target of reader `name`, its corpus in `folder`, linked to the libraries after it.
function(kinema_reader_fuzz name folder)
    if(KINEMA_FUZZ_READERS)
        kinema_fuzzer(${name})
        set(target fuzz_${name})
    else()
        kinema_fuzz_replay(${name} ${folder})
        set(target fuzz_${name}_replay)
    endif()
    # kinema_testsupport: the clips and trees the fixtures start from
    # (testpaths.h), in this tree and in build/fuzz-readers alike.
    target_link_libraries(${target} PRIVATE ${ARGN} kinema_testsupport)
endfunction()

kinema_reader_fuzz(treereader tree/ Kinema::PoseTree Kinema::Bvh Qt6::Core)
kinema_reader_fuzz(projectreader project/ Kinema::Document)
kinema_reader_fuzz(editscriptreader script/ Kinema::Editing kinema_posepropagation_core Kinema::Bvh)
