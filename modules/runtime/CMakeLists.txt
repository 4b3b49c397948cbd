# The bottom layer: the process's parallel runtime (parallel.h) and its heap
# policy (processmemory.h). Everything above may use it; it uses only std.
# The scheduler stays behind parallel.cpp, so the installed headers name no
# oneTBB type and code built against them needs no oneTBB headers.
set(KINEMA_RUNTIME_SCHEDULER tbb CACHE STRING "The scheduler behind runtime/parallel.h: tbb or pool")
set_property(CACHE KINEMA_RUNTIME_SCHEDULER PROPERTY STRINGS tbb pool)
kinema_module(kinema_runtime Kinema::Runtime
    parallel.h parallel.cpp
    processmemory.h processmemory.cpp
    intern/backend.h intern/scheduler${KINEMA_RUNTIME_SCHEDULER}.cpp
)
target_link_libraries(kinema_runtime PUBLIC Threads::Threads)
if(KINEMA_RUNTIME_SCHEDULER STREQUAL "tbb")
    find_package(TBB 2021 REQUIRED CONFIG)
    target_link_libraries(kinema_runtime PRIVATE TBB::tbb)
endif()
