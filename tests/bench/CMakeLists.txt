# tools/dev bench: Kinema's figures measured beside their peers in one run.
# Both bench programs print their targets through one row type (benchrow.h).
add_library(kinema_benchrow STATIC benchrow.h benchrow.cpp)
target_include_directories(kinema_benchrow PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(kinema-bench
    main.cpp
    benchsupport.h benchsupport.cpp
    readbench.cpp
    analysisbench.cpp
    editbench.cpp
    rbfbench.cpp
    projectionbench.cpp
    posetreebench.cpp
    layoutbench.cpp
)
target_link_libraries(kinema-bench PRIVATE kinema_benchrow Kinema::Formats Kinema::Analysis Kinema::Document
    kinema_posepropagation_core Kinema::Synthesis Kinema::PoseTree Kinema::Views assimp::assimp kinema_testsupport)
add_subdirectory(timeline)
add_subdirectory(treegraph)
