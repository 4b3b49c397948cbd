# The bottom layer: the process's parallel runtime (parallel.h) and its heap
# policy (processmemory.h). Everything above may use it. Its scheduler,
# oneTBB, stays behind parallel.cpp: the installed headers name no oneTBB
# type, so code built against them needs no oneTBB headers.
find_package(TBB 2021 REQUIRED CONFIG)
kinema_module(kinema_runtime Kinema::Runtime
    parallel.h parallel.cpp
    processmemory.h processmemory.cpp
)
target_link_libraries(kinema_runtime PUBLIC Threads::Threads PRIVATE TBB::tbb)
