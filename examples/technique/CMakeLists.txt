# An edit technique built outside Kinema's tree, against an installed Kinema
# (plugins/README.md walks through it):
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/kinema/is/installed
#   cmake --build build && ctest --test-dir build
#   KINEMA_PLUGIN_PATH=$PWD/build/plugins kinema-cli plugins
# `cmake --install build` puts the plugin where that Kinema looks for plugins.
cmake_minimum_required(VERSION 3.25)
project(KinemaSmooth VERSION 1.0.0 LANGUAGES CXX)

find_package(Kinema 0.1 REQUIRED CONFIG)
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)

kinema_plugin(kinema_smooth smoothtechnique.cpp plugin.json)
# A folder of its own, which KINEMA_PLUGIN_PATH can name before it is installed.
set_target_properties(kinema_smooth PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)

# The test loads the plugin from that folder, as Kinema does, and runs it on
# the CMU walk every installed Kinema ships (its SOURCES.md credits it).
set(SMOOTH_TEST_CLIP "${KINEMA_SAMPLE_DIR}/walk.bvh" CACHE FILEPATH "The BVH clip the test smooths")
enable_testing()
add_executable(test_smooth test_smooth.cpp)
set_target_properties(test_smooth PROPERTIES AUTOMOC ON)
target_link_libraries(test_smooth PRIVATE Kinema::Editing Kinema::Formats Qt6::Test)
target_compile_definitions(test_smooth PRIVATE
    SMOOTH_PLUGIN_DIR="$<TARGET_FILE_DIR:kinema_smooth>" SMOOTH_TEST_CLIP="${SMOOTH_TEST_CLIP}")
add_dependencies(test_smooth kinema_smooth)
add_test(NAME smooth COMMAND test_smooth)
