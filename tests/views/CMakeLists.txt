kinema_add_gui_tests(views Kinema::Views Kinema::Formats)
