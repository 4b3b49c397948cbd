kinema_add_tests(formats Kinema::Formats assimp::assimp)
