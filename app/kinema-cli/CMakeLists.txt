add_executable(kinema-cli
    main.cpp
    cliargs.h cliargs.cpp
    commands.h commands.cpp
    analysiscommands.cpp
)
target_link_libraries(kinema-cli PRIVATE Kinema::Formats Kinema::Analysis Qt6::Core)
install(TARGETS kinema-cli)
