kinema_add_tests(posetree Kinema::PoseTree Kinema::Synthesis Kinema::Bvh)
