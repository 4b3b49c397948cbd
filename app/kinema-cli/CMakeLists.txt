add_executable(kinema-cli
    main.cpp
    cliargs.h cliargs.cpp
    commands.h commands.cpp
    analysiscommands.cpp
    applycommands.cpp
    posetreecommands.cpp
)
target_link_libraries(kinema-cli PRIVATE Kinema::Formats Kinema::Analysis Kinema::Editing Kinema::PoseTree Qt6::Core)
install(TARGETS kinema-cli)
