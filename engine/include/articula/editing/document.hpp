#pragma once
// An open pose library in the editor: the library, the file it belongs to and its undo
// history. The library is read-only from outside; every change goes through push() (a
// Command, library_commands.hpp), so it can be undone and marks the document unsaved.
//
//     Document doc = Document::open("poses/ru.json");      // throws LibraryLoadError
//     doc.beginGroup("Change jaw beta0");                   // slider grabbed
//     doc.push(makeSetActivation("а", "jaw", value));       // each frame of the drag
//     doc.endGroup();                                       // slider released: one step
//     doc.undo();
//     if (std::string err = doc.save(); !err.empty()) showError(err);
//     window.setTitle(doc.title());                         // "• ru.json — articula"
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "articula/editing/command.hpp"
#include "articula/editing/undo_stack.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/library/library_io.hpp"

namespace articula {

// A library file that could not be opened. what() is LoadResult::formatted() (one line per
// issue, naming the file and the JSON pointer or line:column); result() has the issues
// themselves, unchanged, for a UI list.
class LibraryLoadError : public std::runtime_error {
  public:
    explicit LibraryLoadError(LoadResult result);
    const LoadResult& result() const { return result_; }

  private:
    LoadResult result_;
};

class Document {
  public:
    // "New": makeStarterLibrary(), untitled, clean.
    Document();
    // A document holding `library`; path "" means untitled. Clean (nothing to lose yet).
    explicit Document(PoseLibrary library, std::string path = {});

    // Loads and validates the file. Throws LibraryLoadError when it has any error (warnings
    // alone do not stop it; they are in loadWarnings()). Nothing else is affected, so
    // `doc = Document::open(p)` leaves doc as it was when it throws.
    static Document open(const std::string& path);

    const PoseLibrary& library() const { return library_; }
    const std::string& path() const { return path_; }
    bool isUntitled() const { return path_.empty(); }
    // The file name without its directory, or "untitled".
    std::string displayName() const;
    // "ru.json — articula", with "• " in front while there are unsaved changes.
    std::string title() const;
    // The warnings the file had when it was opened (empty for other documents).
    const std::vector<LibraryIssue>& loadWarnings() const { return loadWarnings_; }

    // Editing (see undo_stack.hpp for the group and dirty rules).
    bool canRun(const Command& command, std::string* whyNot = nullptr) const;
    bool push(std::unique_ptr<Command> command, std::string* whyNot = nullptr);
    bool undo() { return history_.undo(library_); }
    bool redo() { return history_.redo(library_); }
    bool canUndo() const { return history_.canUndo(); }
    bool canRedo() const { return history_.canRedo(); }
    std::string undoName() const { return history_.undoName(); }
    std::string redoName() const { return history_.redoName(); }
    void beginGroup(std::string name) { history_.beginGroup(std::move(name)); }
    bool endGroup() { return history_.endGroup(); }
    void cancelGroup() { history_.cancelGroup(library_); }
    bool inGroup() const { return history_.inGroup(); }
    const UndoStack& history() const { return history_; }

    bool isDirty() const { return history_.isDirty(); }
    // Changes whenever the library changes; unique across documents (undo_stack.hpp).
    std::uint64_t revision() const { return history_.revision(); }
    // Marks the document as holding unsaved changes (a restored recovery file).
    void markUnsaved() { history_.markUnsaved(); }

    // Save writes serializeLibrary(library()) atomically to path(), after checking that the
    // text loads back without errors (a file the editor writes always opens again). They
    // return "" on success (the document is then clean, and saveAs adopts the new path), or
    // the error message (e.g. "cannot write /ro/x.json: creating a temporary file in /ro:
    // Read-only file system"), in which case nothing changed: the old file is intact, the
    // document keeps its path and stays dirty. Refused while a group is open, and save() on
    // an untitled document (use saveAs).
    std::string save();
    std::string saveAs(const std::string& path);
    // Saving through another writer (a character file holding the library): `write(library,
    // path)` writes atomically and returns "" or the error; the same rules as save() (refused
    // while a group is open; on success the document adopts `path` and is clean).
    std::string saveWith(
        const std::string& path,
        const std::function<std::string(const PoseLibrary&, const std::string&)>& write);

  private:
    PoseLibrary library_;
    std::string path_;
    UndoStack history_;
    std::vector<LibraryIssue> loadWarnings_;
};

}  // namespace articula
