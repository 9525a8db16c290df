// The file dialog (Open, Save As and the exports): a path field and a list of the directory's
// files. Errors (an invalid library, a write failure) are the engine's messages, shown in the
// dialog; nothing changes until an operation succeeds.
#define GLFW_INCLUDE_NONE
#include <imgui.h>
// imgui_stdlib.h needs imgui.h first.
#include <GLFW/glfw3.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "articula/character/character.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace fs = std::filesystem;
namespace {

const char* titleOf(FileDialogMode mode) {
    switch (mode) {
        case FileDialogMode::Open:
            return "Open library###file dialog";
        case FileDialogMode::SaveAs:
            return "Save library as###file dialog";
        case FileDialogMode::ExportPng:
            return "Export PNG of the view###file dialog";
        case FileDialogMode::ExportVideo:
            return "Export video of the phrase###file dialog";
        case FileDialogMode::ExportJson:
            return "Export track (JSON)###file dialog";
        case FileDialogMode::ExportCsv:
            return "Export track (CSV)###file dialog";
        case FileDialogMode::ExportGltf:
            return "Export glTF of the phrase###file dialog";
        case FileDialogMode::ExportObj:
            return "Export OBJ of the face###file dialog";
        case FileDialogMode::ExportCharacter:
            return "Export the character with visemes###file dialog";
        case FileDialogMode::NewCharacter:
            return "New character from mesh###file dialog";
        case FileDialogMode::ExportCues:
            return "Export cues###file dialog";
        case FileDialogMode::ImportCues:
            return "Import cues###file dialog";
        case FileDialogMode::OpenAudio:
            return "Open audio###file dialog";
        case FileDialogMode::OpenTake:
            return "Open take###file dialog";
        case FileDialogMode::SaveTake:
            return "Save take as###file dialog";
        case FileDialogMode::None:
            break;
    }
    return "###file dialog";
}

const char* extensionOf(FileDialogMode mode, CueFormat cues) {
    switch (mode) {
        case FileDialogMode::ExportCues:
            return cues == CueFormat::MohoDat       ? ".dat"
                   : cues == CueFormat::RhubarbTsv  ? ".tsv"
                   : cues == CueFormat::RhubarbJson ? ".json"
                                                    : ".xml";
        case FileDialogMode::ExportPng:
            return ".png";
        case FileDialogMode::ExportVideo:
            return ".mp4";
        case FileDialogMode::ExportCsv:
            return ".csv";
        case FileDialogMode::ExportGltf:
            return ".glb";  // the list shows .gltf too
        case FileDialogMode::ExportObj:
            return ".obj";
        case FileDialogMode::OpenAudio:
            return ".wav";
        default:
            return ".json";
    }
}

std::string stem(const Document& doc) {
    if (doc.isUntitled()) return "untitled";
    return fs::path(doc.path()).stem().string();
}

bool isExport(FileDialogMode mode) {
    switch (mode) {
        case FileDialogMode::ExportPng:
        case FileDialogMode::ExportVideo:
        case FileDialogMode::ExportJson:
        case FileDialogMode::ExportCsv:
        case FileDialogMode::ExportGltf:
        case FileDialogMode::ExportObj:
        case FileDialogMode::ExportCues:
        case FileDialogMode::ExportCharacter:
            return true;
        default:
            return false;
    }
}

// What an export's default name adds to the library's stem ("en" -> "en-cues.json"): never
// the library's own name, whatever the extension.
const char* exportSuffix(FileDialogMode mode) {
    switch (mode) {
        case FileDialogMode::ExportPng:
            return "-view";
        case FileDialogMode::ExportVideo:
            return "-video";
        case FileDialogMode::ExportJson:
        case FileDialogMode::ExportCsv:
            return "-track";
        case FileDialogMode::ExportGltf:
            return "-phrase";
        case FileDialogMode::ExportObj:
            return "-face";
        case FileDialogMode::ExportCharacter:
            return "-visemes";
        case FileDialogMode::ExportCues:
            return "-cues";
        default:
            return "";
    }
}

// Whether a and b name the same file (through links and "..", also when b does not exist).
bool sameFile(const std::string& a, const std::string& b) {
    if (a.empty() || b.empty()) return false;
    std::error_code ec;
    if (fs::equivalent(a, b, ec)) return true;
    const fs::path ca = fs::weakly_canonical(fs::absolute(a, ec), ec);
    const fs::path cb = fs::weakly_canonical(fs::absolute(b, ec), ec);
    return !ca.empty() && ca == cb;
}

}  // namespace

void Editor::rememberExportDirectory(const std::string& written) {
    std::error_code ec;
    dialog_.exportDirectory = fs::absolute(written, ec).parent_path().string();
}

void Editor::openFileDialog(FileDialogMode mode) {
    dialog_.mode = mode;
    dialog_.error.clear();
    std::error_code ec;
    const fs::path docPath = doc_.isUntitled() ? fs::path() : fs::absolute(doc_.path(), ec);
    dialog_.directory =
        docPath.empty() ? fs::current_path(ec).string() : docPath.parent_path().string();
    // Exports go where the last one went (this session), else next to the library.
    if (isExport(mode) && !dialog_.exportDirectory.empty() &&
        fs::is_directory(dialog_.exportDirectory, ec))
        dialog_.directory = dialog_.exportDirectory;
    dialog_.replaceAsked.clear();
    dialog_.replaceConfirmed.clear();
    const fs::path dir(dialog_.directory);
    switch (mode) {
        case FileDialogMode::Open:
        case FileDialogMode::NewCharacter:
        case FileDialogMode::OpenAudio:
        case FileDialogMode::OpenTake:
            dialog_.path = (dir / "").string();
            break;
        case FileDialogMode::SaveTake:
            dialog_.path =
                !take_.path.empty()
                    ? take_.path
                    : (dir /
                       (fs::path(take_.take ? take_.take->recording : "line").stem().string() +
                        ".take.json"))
                          .string();
            break;
        case FileDialogMode::SaveAs:
            dialog_.path = docPath.empty() ? (dir / "untitled.json").string() : docPath.string();
            break;
        case FileDialogMode::ExportPng:
        case FileDialogMode::ExportVideo:
        case FileDialogMode::ExportJson:
        case FileDialogMode::ExportCsv:
        case FileDialogMode::ExportCues:
            dialog_.path =
                (dir / (stem(doc_) + exportSuffix(mode) + extensionOf(mode, dialog_.cueFormat)))
                    .string();
            break;
        case FileDialogMode::ImportCues:
            dialog_.path = (dir / "").string();
            break;
        case FileDialogMode::ExportCharacter:
            dialog_.path =
                (dir / (stem(doc_) + exportSuffix(mode) + characterExportExtension())).string();
            break;
        case FileDialogMode::ExportGltf:
        case FileDialogMode::ExportObj:
            prepareMeshExport(mode);
            dialog_.path =
                (dir / (stem(doc_) + exportSuffix(mode) + meshFormatExtension(meshExport_.format)))
                    .string();
            break;
        case FileDialogMode::None:
            return;
    }
    listDirectory();
    dialog_.opening = true;
}

void Editor::listDirectory() {
    dialog_.entries.clear();
    std::error_code ec;
    const std::string ext = extensionOf(dialog_.mode, dialog_.cueFormat);
    // Cue files come in many extensions (the format is told by the content).
    auto listed = [&](const fs::path& file) {
        if (dialog_.mode != FileDialogMode::ImportCues) return file.extension() == ext;
        for (const char* e : {".tsv", ".txt", ".json", ".xml", ".dat", ".pgo"})
            if (file.extension() == e) return true;
        return false;
    };
    for (fs::directory_iterator it(dialog_.directory, ec), end; !ec && it != end;
         it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code typeError;
        const bool dir = it->is_directory(typeError);
        const std::string e = it->path().extension().string();
        const bool audio = e == ".wav" || e == ".flac" || e == ".ogg" || e == ".oga";
        const bool mesh =
            e == ".glb" || e == ".gltf" || e == ".vrm" || e == ".obj" || e == ".fbx" || e == ".dae";
        const bool gltf =
            dialog_.mode == FileDialogMode::ExportGltf && it->path().extension() == ".gltf";
        if (!dir && (dialog_.mode == FileDialogMode::OpenAudio      ? !audio
                     : dialog_.mode == FileDialogMode::NewCharacter ? !mesh
                                                                    : !listed(it->path()) && !gltf))
            continue;
        dialog_.entries.push_back({name, dir});
    }
    std::sort(dialog_.entries.begin(), dialog_.entries.end(), [](const auto& a, const auto& b) {
        return a.directory != b.directory ? a.directory : a.name < b.name;
    });
    if (ec) dialog_.error = "cannot list " + dialog_.directory + ": " + ec.message();
}

void Editor::drawFileDialog() {
    if (dialog_.mode == FileDialogMode::None) return;
    const char* title = titleOf(dialog_.mode);
    if (dialog_.opening && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup(title);
        dialog_.opening = false;
    }
    const float s = float(scale_);
    ImGui::SetNextWindowSize({640 * s, 460 * s}, ImGuiCond_Appearing);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            {0.5f, 0.5f});
    bool open = true;
    if (!ui::beginPopupModal(title, &open)) {
        // Closed (Esc, the window's ×) — unless it is still waiting to open.
        if (!dialog_.opening && !ImGui::IsPopupOpen(title)) dialog_.mode = FileDialogMode::None;
        return;
    }
    openModal_ = "file dialog";
    {  // the dialog's own rectangle (a test checks its buttons lie inside)
        const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        ui::recordRect("window", "", "window", pos, {pos.x + size.x, pos.y + size.y});
    }
    ImGui::TextUnformatted("Path");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    bool accept = ui::inputText("##path", &dialog_.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::TextDisabled("%s", dialog_.directory.c_str());

    // Room under the list for the (wrapped, possibly multi-line) error and the buttons.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float errorH = dialog_.error.empty()
                             ? 0.0f
                             : ImGui::CalcTextSize(dialog_.error.c_str(), nullptr, false,
                                                   ImGui::GetContentRegionAvail().x)
                                       .y +
                                   style.ItemSpacing.y;
    // The Export cues dialog's Shapes row is a line of its own above the buttons.
    const float shapesH =
        dialog_.mode == FileDialogMode::ExportCues ? ImGui::GetFrameHeightWithSpacing() : 0.0f;
    const float footer = ImGui::GetFrameHeightWithSpacing() + errorH + style.ItemSpacing.y +
                         meshExportOptionsHeight() + characterExportOptionsHeight() + shapesH;
    ui::beginChild("files", {0, -footer}, true);
    std::string navigate;
    if (ui::selectable("../", false)) navigate = fs::path(dialog_.directory).parent_path().string();
    for (const FileDialog::Entry& e : dialog_.entries) {
        const std::string label = e.directory ? e.name + "/" : e.name;
        const fs::path full = fs::path(dialog_.directory) / e.name;
        const bool selected = !e.directory && full.string() == dialog_.path;
        if (ui::selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.directory) {
                navigate = full.string();
            } else {
                dialog_.path = full.string();
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) accept = true;
            }
        }
    }
    ui::endChild();
    if (!navigate.empty()) {
        const std::string file = fs::path(dialog_.path).filename().string();
        dialog_.directory = navigate;
        dialog_.path = (fs::path(navigate) / file).string();
        listDirectory();
    }

    if (meshExportOptionsHeight() > 0.0f) drawMeshExportOptions();
    if (characterExportOptionsHeight() > 0.0f) drawCharacterExportOptions();
    if (!dialog_.error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", dialog_.error.c_str());
        ImGui::PopStyleColor();
    }
    if (dialog_.mode == FileDialogMode::ExportCues) {  // which shapes the file names
        ImGui::TextUnformatted("Shapes");
        ImGui::SameLine();
        if (ui::radioButton("Rhubarb A-H, X", dialog_.cueSet == MouthSet::Rhubarb))
            dialog_.cueSet = MouthSet::Rhubarb;
        ImGui::SameLine();
        if (ui::radioButton("Oculus visemes", dialog_.cueSet == MouthSet::Oculus))
            dialog_.cueSet = MouthSet::Oculus;
    }
    ui::record("error", "text", dialog_.error);
    const char* action = dialog_.mode == FileDialogMode::Open         ? "Open"
                         : dialog_.mode == FileDialogMode::SaveAs     ? "Save"
                         : dialog_.mode == FileDialogMode::ImportCues ? "Import"
                                                                      : "Export";
    if (ui::button(action, {120 * s, 0})) accept = true;
    ImGui::SameLine();
    // Esc belongs to the Replace question while it is asked.
    const bool asking = !dialog_.replaceAsked.empty();
    const bool cancel =
        ui::button("Cancel", {120 * s, 0}) || (!asking && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE));
    if (accept && !asking) acceptFileDialog();
    drawReplaceQuestion();
    if (cancel || !open) {
        dialog_.mode = FileDialogMode::None;
        modals_.runPendingAfterSave = false;
        modals_.pendingAction = nullptr;
    }
    if (dialog_.mode == FileDialogMode::None) ImGui::CloseCurrentPopup();
    ui::endPopup();
}

std::string Editor::refusedTarget(const std::string& path) const {
    const FileDialogMode mode = dialog_.mode;
    const bool writes =
        isExport(mode) || mode == FileDialogMode::SaveAs || mode == FileDialogMode::SaveTake;
    if (!writes) return "";
    const std::string name = fs::path(path).filename().string();
    if (mode != FileDialogMode::SaveAs && !doc_.isUntitled() && sameFile(path, doc_.path()))
        return name + " is the open library: " + (isExport(mode) ? "an export" : "the take") +
               " may not replace it. Choose another name.";
    if (take_.take && mode != FileDialogMode::SaveTake && sameFile(path, take_.path))
        return name + " is the open take: choose another name.";
    if (take_.take && sameFile(path, take_.take->recording))
        return name + " is the take's recording: choose another name.";
    return "";
}

void Editor::drawReplaceQuestion() {
    if (dialog_.replaceAsked.empty()) return;
    const char* title = "Replace file?";
    if (dialog_.replaceOpening) {
        ImGui::OpenPopup(title);
        dialog_.replaceOpening = false;
    }
    if (!ui::beginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    openModal_ = "Replace file";
    const std::string name = fs::path(dialog_.replaceAsked).filename().string();
    ImGui::Text("%s exists already. Replace it?", name.c_str());
    ImGui::TextDisabled("%s", dialog_.replaceAsked.c_str());
    const float s = float(scale_);
    const bool replace = ui::button("Replace", {120 * s, 0});
    ImGui::SameLine();
    const bool cancel = ui::button("Cancel", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE);
    if (replace || cancel) {
        ImGui::CloseCurrentPopup();
        if (replace) dialog_.replaceConfirmed = dialog_.replaceAsked;
        dialog_.replaceAsked.clear();
    }
    ui::endPopup();
    if (replace) acceptFileDialog();
}

void Editor::acceptFileDialog() {
    const std::string path = dialog_.path;
    std::error_code ec;
    if (path.empty() || fs::is_directory(path, ec)) {
        if (!path.empty()) {
            dialog_.directory = fs::absolute(path, ec).string();
            listDirectory();
        } else {
            dialog_.error = "Give a file name.";
        }
        return;
    }
    dialog_.error.clear();
    if (const std::string why = refusedTarget(path); !why.empty()) {
        dialog_.error = why;
        return;
    }
    if (isExport(dialog_.mode)) {
        // Replacing a file is a question, answered for this path only.
        if (fs::exists(path, ec) && !sameFile(dialog_.replaceConfirmed, path)) {
            dialog_.replaceAsked = path;
            dialog_.replaceOpening = true;
            return;
        }
        dialog_.replaceConfirmed.clear();
        // The folder is remembered once the export succeeded (rememberExportDirectory): by
        // the export itself below, or when its job finishes.
    }
    switch (dialog_.mode) {
        case FileDialogMode::Open: {
            if (character::isCharacterFile(path)) {  // the character: its library and mesh
                dialog_.mode = FileDialogMode::None;
                guardUnsaved("opening " + fs::path(path).filename().string(),
                             [this, path] { openCharacter(path); });
                return;
            }
            // Load first: an invalid library is reported here and nothing else changes.
            try {
                auto opened = std::make_shared<Document>(Document::open(path));
                dialog_.mode = FileDialogMode::None;
                guardUnsaved("opening " + fs::path(path).filename().string(), [this, opened, path] {
                    const std::size_t warnings = opened->loadWarnings().size();
                    adoptDocument(std::move(*opened));
                    settings_.addRecentFile(path);
                    saveSettings();
                    setStatus("Opened " + path +
                              (warnings ? " (" + std::to_string(warnings) + " warnings)" : ""));
                });
            } catch (const std::exception& e) {
                dialog_.error = e.what();
            }
            return;
        }
        case FileDialogMode::SaveAs:
            if (saveDocumentAs(path)) {
                dialog_.mode = FileDialogMode::None;
                if (modals_.runPendingAfterSave && modals_.pendingAction) {
                    auto action = std::move(modals_.pendingAction);
                    modals_.pendingAction = nullptr;
                    modals_.runPendingAfterSave = false;
                    action();
                }
            }
            return;
        case FileDialogMode::ExportPng:
            if (exportPng(path)) {
                dialog_.mode = FileDialogMode::None;
                rememberExportDirectory(path);
            }
            return;
        case FileDialogMode::ExportVideo:
            if (exportVideo(path)) dialog_.mode = FileDialogMode::None;
            return;
        case FileDialogMode::ExportGltf:
        case FileDialogMode::ExportObj:
            if (exportMesh(path)) dialog_.mode = FileDialogMode::None;
            return;
        case FileDialogMode::ExportCharacter:
            if (exportCharacter(path)) dialog_.mode = FileDialogMode::None;
            return;
        case FileDialogMode::NewCharacter:
            if (startFit(path)) dialog_.mode = FileDialogMode::None;
            return;
        case FileDialogMode::ExportJson:
        case FileDialogMode::ExportCsv:
            if (exportTrack(path, dialog_.mode == FileDialogMode::ExportCsv)) {
                dialog_.mode = FileDialogMode::None;
                rememberExportDirectory(path);
            }
            return;
        case FileDialogMode::ExportCues:
            if (exportCues(path)) {
                dialog_.mode = FileDialogMode::None;
                rememberExportDirectory(path);
            }
            return;
        case FileDialogMode::ImportCues:
            if (importCues(path)) dialog_.mode = FileDialogMode::None;
            return;
        case FileDialogMode::OpenAudio:
            dialog_.mode = FileDialogMode::None;
            openAudio(path);
            return;
        case FileDialogMode::OpenTake: {
            std::string error;
            if (openTake(path, &error))
                dialog_.mode = FileDialogMode::None;
            else
                dialog_.error = error;
            return;
        }
        case FileDialogMode::SaveTake: {
            std::string error;
            if (saveTake(path, &error)) {
                dialog_.mode = FileDialogMode::None;
                if (modals_.runPendingAfterSave && modals_.pendingAction) {
                    auto action = std::move(modals_.pendingAction);  // the unsaved-take prompt's
                    modals_.pendingAction = nullptr;
                    modals_.runPendingAfterSave = false;
                    action();
                }
            } else {
                dialog_.error = error;
            }
            return;
        }
        case FileDialogMode::None:
            return;
    }
}

}  // namespace articula::editor
