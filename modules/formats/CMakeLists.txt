# The BVH reader and writer know only std and the motion module, so the fuzz
# build (clang, libFuzzer) compiles them without Qt or Assimp.
kinema_module(kinema_bvh Kinema::Bvh
    formaterror.h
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
        rolemapfile.h rolemapfile.cpp
        motionio.h motionio.cpp
        intern/fileextension.h
    )
    target_link_libraries(kinema_formats PUBLIC Kinema::Bvh Qt6::Core PRIVATE assimp::assimp)
endif()
