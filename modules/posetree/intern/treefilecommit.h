#pragma once

#include <string>
#include <vector>

namespace kinema::intern {

// One file of a tree being saved.
struct StagedFile {
    std::string path;       // clean and absolute, as the tree names it
    std::string writePath;  // where its bytes go: `path`, or the target of a link there
    std::string name;       // for messages
    std::string text;
};

// Writes every file or none. Each text goes to a temporary beside its file
// first (made with the permissions the file has, or a new file's); only
// when all are written and synced are they renamed over the files, in the
// order given (subtree files before the files that refer to them, so no
// reader meets a reference to a file not yet there). On any failure before
// that the temporaries and the folders this save made are removed, and the
// files that were there are untouched. Throws FormatError (Io) naming the
// file. A rename that fails once others have been made (a disk pulled out
// mid-save) can leave the earlier files new and the later ones old.
void commitFiles(const std::vector<StagedFile>& files);

}  // namespace kinema::intern
