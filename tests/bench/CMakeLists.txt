# tools/dev bench: Kinema's figures measured beside their peers in one run.
add_executable(kinema-bench
    main.cpp
    benchsupport.h benchsupport.cpp
    readbench.cpp
    analysisbench.cpp
    editbench.cpp
    rbfbench.cpp
    projectionbench.cpp
    posetreebench.cpp
)
target_link_libraries(kinema-bench PRIVATE Kinema::Formats Kinema::Analysis Kinema::Document
    kinema_posepropagation_core Kinema::Synthesis Kinema::PoseTree assimp::assimp)
target_compile_definitions(kinema-bench PRIVATE KINEMA_TEST_DATA="${KINEMA_TEST_DATA}")
add_subdirectory(timeline)
