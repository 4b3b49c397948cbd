kinema_add_tests(document Kinema::Document Kinema::Bvh)

# The autosave test kills this helper after it autosaved, as a crash would.
add_executable(document_autosave_child autosavechild.cpp)
target_link_libraries(document_autosave_child PRIVATE Kinema::Document Kinema::Bvh kinema_testsupport)
target_compile_definitions(document_test_autosave PRIVATE
    KINEMA_AUTOSAVE_CHILD="$<TARGET_FILE:document_autosave_child>")
add_dependencies(document_test_autosave document_autosave_child)
