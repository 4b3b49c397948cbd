# The 3D timeline's frame time: 500 key pose figures and their labels at
# 1280 x 800. A real window: run it on an X display (xvfb-run); tools/dev bench
# does.
add_executable(kinema-timeline-bench timelinebench.cpp)
target_link_libraries(kinema-timeline-bench PRIVATE kinema_benchrow Kinema::Views Kinema::Formats kinema_testsupport)
