kinema_add_tests(analysis Kinema::Analysis Kinema::Bvh)
