# The Pose Tree dock's node graph with 1,000 nodes at 1280 x 800: pan and
# zoom paint, automatic layout. A real window: tools/dev bench runs it on a
# private Xvfb when there is no display.
add_executable(kinema-treegraph-bench treegraphbench.cpp)
target_link_libraries(kinema-treegraph-bench PRIVATE kinema_benchrow Kinema::Views Kinema::Formats)
target_compile_definitions(kinema-treegraph-bench PRIVATE KINEMA_TEST_DATA="${KINEMA_TEST_DATA}")
