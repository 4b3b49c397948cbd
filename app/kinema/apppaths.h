#pragma once

#include <QString>

namespace kinema {

// Where the shell finds what ships beside it. Each lookup tries the install
// tree (relative to the executable) before the build tree (compile-time
// paths), so an installed kinema never reads a source checkout by accident.
namespace apppaths {

// resources/samples/walk.bvh: share/kinema/samples/ when installed, the source
// tree's resources/samples/ when run from the build tree. Empty when missing.
QString sampleClip();

// The kinema-cli that imports Assimp formats in a child process: $KINEMA_CLI
// when set (documented, so a packager or a test can point at another one),
// else next to the kinema executable (install tree: bin/), else the build
// tree's app/kinema-cli/. Empty when none exists.
QString kinemaCli();

}  // namespace apppaths

}  // namespace kinema
