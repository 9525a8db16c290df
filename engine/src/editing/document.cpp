#include "articula/editing/document.hpp"

#include <exception>
#include <filesystem>

#include "articula/io/atomic_file.hpp"

namespace articula {

LibraryLoadError::LibraryLoadError(LoadResult result)
    : std::runtime_error(result.formatted()), result_(std::move(result)) {}

Document::Document() : Document(makeStarterLibrary()) {}

Document::Document(PoseLibrary library, std::string path)
    : library_(std::move(library)), path_(std::move(path)) {}

Document Document::open(const std::string& path) {
    LoadResult loaded = loadLibrary(path);
    if (!loaded.ok()) throw LibraryLoadError(std::move(loaded));
    Document doc(std::move(*loaded.library), path);
    doc.loadWarnings_ = std::move(loaded.issues);  // only warnings are left when ok()
    return doc;
}

std::string Document::displayName() const {
    if (path_.empty()) return "untitled";
    const std::string name = std::filesystem::path(path_).filename().string();
    return name.empty() ? path_ : name;
}

std::string Document::title() const {
    return (isDirty() ? "\u2022 " : "") + displayName() + " \u2014 articula";
}

bool Document::canRun(const Command& command, std::string* whyNot) const {
    return command.canRun(library_, whyNot);
}

bool Document::push(std::unique_ptr<Command> command, std::string* whyNot) {
    return history_.push(library_, std::move(command), whyNot);
}

std::string Document::save() {
    if (path_.empty()) return "The library has no file yet: use Save As.";
    return saveAs(path_);
}

std::string Document::saveAs(const std::string& path) {
    if (path.empty()) return "Choose a file name to save the library to.";
    if (history_.inGroup()) return "Finish the current edit before saving.";
    try {
        const std::string text = serializeLibrary(library_);
        const LoadResult check = parseLibrary(text, path);
        if (!check.ok()) return "Not saved: the library would not load back:\n" + check.formatted();
        writeFileAtomically(path, text);
    } catch (const std::exception& e) {
        return e.what();
    }
    path_ = path;
    history_.markSaved();
    return {};
}

std::string Document::saveWith(
    const std::string& path,
    const std::function<std::string(const PoseLibrary&, const std::string&)>& write) {
    if (path.empty()) return "Choose a file name to save to.";
    if (history_.inGroup()) return "Finish the current edit before saving.";
    if (std::string err = write(library_, path); !err.empty()) return err;
    path_ = path;
    history_.markSaved();
    return {};
}

}  // namespace articula
