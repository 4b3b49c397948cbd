// tinygltf is header-only: its implementation is compiled here, once. The
// exporter writes no images, so stb (image decoding and encoding) is left out;
// the TINYGLTF_NO_* switches are target-wide so every file sees the same header.
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
