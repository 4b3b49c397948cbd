kinema_add_tests(motion Kinema::Motion Kinema::Bvh)
