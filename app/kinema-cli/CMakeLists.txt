add_executable(kinema-cli main.cpp)
target_link_libraries(kinema-cli PRIVATE Kinema::Formats Kinema::Analysis)
