kinema_add_tests(synthesis Kinema::Synthesis Kinema::Bvh)
