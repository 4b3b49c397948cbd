#pragma once

#include "clip.h"
#include "documenttree.h"

#include <document/documentexport.h>

#include <QByteArray>
#include <QCborMap>
#include <QString>

#include <vector>

namespace kinema {

class Document;

// Kinema project files (.kinema): CBOR, one map at the top with
// "format": "kinema-project" and "version": kVersion, then the clips (name,
// source path, skeleton with joints, channels, end sites and roles, frame time,
// every frame's rotations and translations as little-endian double arrays, the
// key pose set, joint limits and ground) and the views' state map. Doubles are
// stored bit for bit, so a saved and reopened clip equals the original exactly.
//
// Reading trusts nothing: a file from a newer Kinema is refused naming both
// versions; a damaged, truncated or wrongly typed one is refused with the file
// name and what is wrong. Sizes are checked against the bytes actually present
// before anything is allocated, parents must come before their children, every
// number must be finite and every rotation a unit quaternion (one within 1e-3
// of unit length is normalised, one within 1e-9 kept as it is, others refused).
//
// Pose trees are kept as the files their writer makes (the same texts and
// checks, read back by the tree reader, which reads them again on load with
// its every check), with the tree's own clips: a clip of the project where
// the motions agree bit for bit, else stored beside the texts. Reading a
// project opens no other file. A tree keeps its file path, where File ▸ Save
// writes it back.
//
// Clip ids are not stored: Document::reset() gives loaded clips new ids, in
// file order, so view state should name clips by their position in the list.
class KINEMA_DOCUMENT_EXPORT ProjectFile {
public:
    static constexpr int kVersion = 1;
    static constexpr const char* kFormatMarker = "kinema-project";
    static constexpr const char* kSuffix = "kinema";  // without the dot

    // Writes the document's clips and view state through QSaveFile: when any
    // step fails (a missing or read-only folder, a full disk) the file that
    // was there stays as it was and *error says why. On success the caller
    // marks the document saved: document.setFileName(path) and
    // document.undoStack().setClean() (save() takes a const document and
    // does neither, so an autosave does not mark the session clean).
    static bool save(const Document& document, const QString& path, QString* error);

    // Reads a project. On failure returns false, leaves *clips and
    // *viewState empty and sets *error (any out pointer may be null).
    static bool load(const QString& path, std::vector<Clip>* clips, QCborMap* viewState, QString* error);
    // The same with the project's pose trees.
    static bool load(const QString& path, std::vector<Clip>* clips, std::vector<DocumentTree>* trees,
                     QCborMap* viewState, QString* error);

    // The pieces of save() and load(), for autosave and tests.
    static QCborMap toCbor(const Document& document);
    static QCborMap toCbor(const std::vector<const Clip*>& clips, const QCborMap& viewState);
    static QByteArray encode(const Document& document);
    // `fileName` only names the file in messages.
    static bool decode(const QByteArray& data, const QString& fileName, std::vector<Clip>* clips, QCborMap* viewState,
                       QString* error);
    static bool decode(const QByteArray& data, const QString& fileName, std::vector<Clip>* clips,
                       std::vector<DocumentTree>* trees, QCborMap* viewState, QString* error);
    // Atomic write of `data` to `path` (QSaveFile), with a readable error.
    static bool writeFile(const QString& path, const QByteArray& data, QString* error);
};

}  // namespace kinema
