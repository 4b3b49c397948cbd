# The runtime on its own (test_parallel), and every module's parallel loops
# on one thread and on all of them (test_threadcounts).
kinema_add_tests(runtime Kinema::Runtime Kinema::Bvh Kinema::Analysis Kinema::Synthesis)
