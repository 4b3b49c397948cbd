kinema_add_tests(formats Kinema::Formats assimp::assimp)

# The glTF export as other programs read it, through kinema-cli convert: the
# web's clients (Khronos validator, three.js; npm packages that tools/dev
# installs into gltf/node_modules) and Blender where it is installed. Exit 77
# is a skip: a missing client outside CI (CI=true makes the web one a failure).
set(gltf_clients ${CMAKE_CURRENT_SOURCE_DIR}/gltf/run-clients.sh)
set(gltf_out ${CMAKE_CURRENT_BINARY_DIR}/gltf-clients)
add_test(NAME formats.gltf_web_clients COMMAND bash ${gltf_clients} web $<TARGET_FILE:kinema-cli> ${gltf_out}/web
    ${KINEMA_TEST_DATA}/mocap/walk_cmu_05_01.bvh ${KINEMA_TEST_DATA}/mocap/punch_cmu_02_05_iclone.bvh
    ${KINEMA_TEST_DATA}/mocap/runleap_cmu_49_04_makehuman.bvh ${KINEMA_TEST_DATA}/mocap/long_basketball_cmu_06_13.bvh)
add_test(NAME formats.gltf_blender COMMAND bash ${gltf_clients} blender $<TARGET_FILE:kinema-cli> ${gltf_out}/blender
    ${KINEMA_TEST_DATA}/mocap/walk_cmu_05_01.bvh ${KINEMA_TEST_DATA}/mocap/punch_cmu_02_05_iclone.bvh)
set_tests_properties(formats.gltf_web_clients formats.gltf_blender PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
