#pragma once
// Never lose work: while a document is dirty the editor writes it every few seconds to a
// recovery file; after a crash the next start finds it and offers to restore it.
//
// Where: recoveryDirectory() =
//   $ARTICULA_STATE_DIR/recovery          when ARTICULA_STATE_DIR is set and non-empty (tests
//                                         point it at a temporary directory),
//   $XDG_STATE_HOME/articula/recovery     when XDG_STATE_HOME is an absolute path,
//   $HOME/.local/state/articula/recovery  otherwise.
// One file per document: <16 hex digits of a 64-bit FNV-1a hash of the document's absolute,
// normalised path>.json, or untitled.json for a document without a file.
//
// A recovery file is JSON: {"articula_recovery": 1, "original_path": "/abs/ru.json" (or ""),
// "written_at_ms": <Unix time in ms>, "character_setup": {...} (optional),
// "library": <the library as library_io writes it>}.
//
// Editor flow: every few seconds, if doc.isDirty() and doc.revision() changed since the last
// write, writeRecovery(doc). After a successful save, and on a clean quit, discardRecovery
// (for the path the document had before a Save As too). At start, findRecovery(); on "restore"
// restoreRecovery(), on "discard" discardRecoveryFile().
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "articula/editing/document.hpp"

namespace articula {

inline constexpr int kRecoveryFormatVersion = 1;

// The state directory (see above, without "/recovery"). Throws std::runtime_error when
// neither variable is usable and HOME is unset.
std::string stateDirectory();
std::string recoveryDirectory();

// The recovery file of the document at documentPath ("" = untitled). The path need not exist.
std::string recoveryPathFor(const std::string& documentPath);

// Writes the document's library, with its original path, to recoveryPathFor(doc.path())
// atomically (atomic_file.hpp), creating the directory (mode 0700) as needed. Does not change
// the document (it stays dirty). Throws std::runtime_error naming the file on failure.
// `characterSetup`, when not empty, is a JSON object kept with the library as
// "character_setup" (the editor's unsaved parts and landmarks of a character); it is not read
// here. Throws std::runtime_error when it is not a JSON object.
void writeRecovery(const Document& doc, const std::string& characterSetup = {});

struct RecoveryFile {
    std::string path;          // the recovery file
    std::string originalPath;  // the document's file (absolute), "" for an untitled document
    std::int64_t writtenAtMs = 0;
};

// Every readable recovery file, newest first. Files that are not recovery files (other
// names, unparsable JSON, another format) are skipped. Empty when the directory is missing.
std::vector<RecoveryFile> listRecoveries();
// The newest of listRecoveries(), if any.
std::optional<RecoveryFile> findRecovery();

// The recovered document: the library from the file, path() = originalPath, dirty (its file
// does not have these changes). Throws LibraryLoadError (issues reported under the recovery
// file's path) when the file is not a valid recovery file or its library has errors.
Document restoreRecovery(const RecoveryFile& file);
// The "character_setup" object of a recovery file as JSON text ("" when there is none).
std::string recoveredCharacterSetup(const RecoveryFile& file);

// Removes the recovery file of the document at documentPath / of doc / the given file. A
// missing file is not an error; a file that cannot be removed throws std::runtime_error.
void discardRecovery(const std::string& documentPath);
void discardRecovery(const Document& doc);
void discardRecoveryFile(const RecoveryFile& file);

}  // namespace articula
