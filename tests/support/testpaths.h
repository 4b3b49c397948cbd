#pragma once

// Where the tests find the checkout, the build and the programs they run.
// The paths live in one generated source of kinema_testsupport, not in
// compile definitions: a definition that names a folder differs between two
// clones, so every file that saw it would miss ccache in the second clone.

#include <QString>

#include <string>

namespace kinema::test {

// tests/data of the checkout.
std::string dataDir();
// The checkout's root and the build folder.
QString sourceDir();
QString binaryDir();
// `relative` inside those.
QString dataFile(const char* relative);
QString sourceFile(const char* relative);
QString binaryFile(const char* relative);

// Where tests write screenshots and other things to look at:
// $KINEMA_TEST_ARTIFACTS, else the build's test-artifacts folder. Made if
// missing.
QString artifactsDir();

// The programs and plugin folders of this build.
QString kinemaExecutable();
QString cliExecutable();
QString lupdateExecutable();
QString pluginBuildDir();
QString incompatiblePluginDir();

}  // namespace kinema::test
