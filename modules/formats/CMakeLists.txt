# The BVH reader and writer know only std and the motion module, so the fuzz
# build (clang, libFuzzer) compiles them without Qt or Assimp. The rule for
# reading a file someone else may have made (regularfile.h) lives here for
# the same reason: every reader above can link it.
kinema_module(kinema_bvh Kinema::Bvh
    formaterror.h
    regularfile.h regularfile.cpp
    bvhreader.h bvhreader.cpp
    bvhwriter.h bvhwriter.cpp
    intern/decimal.h
    intern/mappedfile.h intern/mappedfile.cpp
    intern/bvhlexer.h intern/bvhlexer.cpp
    intern/bvhframes.h intern/bvhframes.cpp
)
target_link_libraries(kinema_bvh PUBLIC Kinema::Motion)

if(NOT KINEMA_FUZZ)
    kinema_module(kinema_formats Kinema::Formats
        assimpimporter.h assimpimporter.cpp
        gltfexporter.h gltfexporter.cpp
        intern/boneproxy.h intern/boneproxy.cpp
        intern/tinygltfimpl.cpp intern/wholefile.h
        rolemapfile.h rolemapfile.cpp
        motionio.h motionio.cpp
        intern/fileextension.h
    )
    target_link_libraries(kinema_formats PUBLIC Kinema::Bvh Qt6::Core PRIVATE assimp::assimp)
    # glTF export: tinygltf's header (Debian's libtinygltf-dev), compiled into
    # this library without its image code, on nlohmann's JSON.
    find_path(KINEMA_TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
    find_package(nlohmann_json 3.9 REQUIRED)
    target_include_directories(kinema_formats SYSTEM PRIVATE ${KINEMA_TINYGLTF_INCLUDE_DIR})
    target_compile_definitions(kinema_formats PRIVATE TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE
        TINYGLTF_NO_EXTERNAL_IMAGE)
    target_link_libraries(kinema_formats PRIVATE nlohmann_json::nlohmann_json)
endif()
