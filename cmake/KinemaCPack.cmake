# `cpack` in a build tree makes a .deb of what `cmake --install` puts in
# /usr (tools/dev package runs it on the release build). The tests, benches
# and test plugins have no install rules, so they never reach the package.
set(KINEMA_PACKAGE_CONTACT "The Kinema developers" CACHE STRING
    "The Maintainer of the .deb (a packager sets \"Name <address>\")")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME kinema)
set(CPACK_PACKAGE_VENDOR "The Kinema developers")
set(CPACK_PACKAGE_CONTACT "${KINEMA_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "motion capture editing suite")
set(CPACK_PACKAGE_DESCRIPTION
    "Kinema edits motion capture (BVH, FBX, glTF, Collada) by its key poses: \
an edit on one key pose propagates to every similar one, and spatial pose \
trees of RBF control spaces give branches and spatial keyframes. It holds \
the desktop application kinema, the command line kinema-cli, the pose \
propagation plugin, and the headers and CMake package for building edit \
technique plugins against it.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends from the libraries the binaries link (dpkg-shlibdeps); Kinema's own
# libraries are in the package and found through the $ORIGIN run path.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt's own catalogues, so Save, Discard and Cancel are translated too;
# Kinema runs without them.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS qt6-translations-l10n)

include(CPack)
