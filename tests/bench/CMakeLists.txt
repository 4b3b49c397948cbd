# tools/dev bench: Kinema's figures measured beside their peers in one run.
add_executable(kinema-bench
    main.cpp
    benchsupport.h benchsupport.cpp
    readbench.cpp
    analysisbench.cpp
)
target_link_libraries(kinema-bench PRIVATE Kinema::Formats Kinema::Analysis assimp::assimp)
target_compile_definitions(kinema-bench PRIVATE KINEMA_TEST_DATA="${KINEMA_TEST_DATA}")
