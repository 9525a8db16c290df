// Export: a PNG of the view (rendered offscreen at the viewport's size), the parameter track of
// the phrase (JSON or CSV, sampled by the engine's writeTrack, as `articula say` writes it), and
// a video of the phrase through the articula CLI (`articula render TEXT -o out.mp4`) when the
// CLI next to the editor can render video; the CLI runs in the background.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/framebuffer.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/image.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/track_export.hpp"
#include "articula/speech/track_writer.hpp"
#include "editor.hpp"

extern char** environ;

namespace articula::editor {
namespace fs = std::filesystem;
namespace {

constexpr double kTrackFps = 30.0;

std::string executableDirectory() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : self.parent_path().string();
}

bool executable(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string tail(const std::string& path, std::size_t maxBytes = 2000) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    return s.size() > maxBytes ? "…" + s.substr(s.size() - maxBytes) : s;
}

}  // namespace

bool Editor::exportPng(const std::string& path) {
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = std::max(16, int((viewMax_.x - viewMin_.x) * scale.x));
    const int h = std::max(16, int((viewMax_.y - viewMin_.y) * scale.y));
    try {
        render::Framebuffer fb(w, h);
        fb.bind();
        updateMarkers();
        render::DrawOptions o;
        o.controlNet = showNet_ || tool_ == Tool::Grid;
        o.overlay = showHeat_ && selectedMuscle_ >= 0;
        o.markers = showMarkers_;
        scene_->draw(camera_, w, h, o);
        const render::Image image = fb.read();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        render::writePng(path, image);
    } catch (const std::exception& e) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        dialog_.error = e.what();
        return false;
    }
    setStatus("Wrote " + path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return true;
}

bool Editor::exportTrack(const std::string& path, bool csv) {
    try {
        const PoseLibrary& lib = doc_.library();
        const std::string& text = spokenText_.empty() ? text_ : spokenText_;
        const Speech speech = articula::speak(text, lib, speechOptions());
        const PoseField field(lib);
        const TrackHeader header =
            makeTrackHeader(lib, speech.timeline, kTrackFps, doc_.displayName());
        std::ostringstream out;
        const auto writer = makeTrackWriter(csv ? TrackFormat::Csv : TrackFormat::Json, out);
        const std::size_t frames = writeTrack(speech.timeline, field, header, *writer);
        writeFileAtomically(path, out.str());
        setStatus("Wrote " + path + " (" + std::to_string(frames) + " frames)");
        return true;
    } catch (const std::exception& e) {
        dialog_.error = e.what();
        return false;
    }
}

std::string Editor::cliPath() const {
    if (!options_.cli.empty()) return options_.cli;
    const fs::path dir = executableDirectory();
    for (const fs::path& p : {dir / "articula", dir / ".." / "cli" / "articula"})
        if (executable(p)) return fs::weakly_canonical(p).string();
    if (const char* envPath = std::getenv("PATH")) {
        std::stringstream ss(envPath);
        std::string item;
        while (std::getline(ss, item, ':'))
            if (!item.empty() && executable(fs::path(item) / "articula"))
                return (fs::path(item) / "articula").string();
    }
    return {};
}

bool Editor::cliSupportsVideo() {
    if (cliVideo_) return *cliVideo_;
    cliVideo_ = false;
    const std::string cli = cliPath();
    if (cli.empty()) return false;
    FILE* p = ::popen((shellQuote(cli) + " render --help 2>&1").c_str(), "r");
    if (!p) return false;
    std::string help;
    char buf[512];
    while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) help.append(buf, n);
    ::pclose(p);
    cliVideo_ = help.find("TEXT") != std::string::npos;
    return *cliVideo_;
}

bool Editor::exportVideo(const std::string& path) {
    const std::string cli = cliPath();
    if (cli.empty() || !cliSupportsVideo()) {
        dialog_.error = "The articula CLI next to the editor cannot render video.";
        return false;
    }
    const std::string text = spokenText_.empty() ? text_ : spokenText_;
    // The CLI reads the library as it is now (unsaved edits included) from a temporary copy.
    std::error_code ec;
    const fs::path tmpDir = fs::temp_directory_path(ec);
    const std::string stamp = std::to_string(::getpid()) + "-" + std::to_string(jobs_.size()) +
                              "-" + std::to_string(long(now_ * 1000));
    BackgroundJob job;
    job.what = "video " + path;
    job.tempLibrary = (tmpDir / ("articula-editor-" + stamp + ".json")).string();
    job.logPath = (tmpDir / ("articula-editor-" + stamp + ".log")).string();
    try {
        writeFileAtomically(job.tempLibrary, serializeLibrary(doc_.library()));
    } catch (const std::exception& e) {
        dialog_.error = e.what();
        return false;
    }
    std::vector<std::string> args = {cli,
                                     "render",
                                     text,
                                     "--library",
                                     job.tempLibrary,
                                     "--blend",
                                     std::string(blendModeName(blend_)),
                                     "-o",
                                     path};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, job.logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    const int rc = posix_spawn(&job.pid, cli.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        std::remove(job.tempLibrary.c_str());
        dialog_.error = "cannot start " + cli + ": " + std::strerror(rc);
        return false;
    }
    setStatus("Rendering " + path + " in the background…");
    jobs_.push_back(std::move(job));
    return true;
}

void Editor::pollJobs() {
    for (auto it = jobs_.begin(); it != jobs_.end();) {
        int status = 0;
        const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
        if (r == 0) {
            ++it;
            continue;
        }
        if (r == it->pid && WIFEXITED(status) && WEXITSTATUS(status) == 0)
            setStatus("Wrote " + it->what.substr(it->what.find(' ') + 1));
        else
            showError("Export of the " + it->what + " failed", tail(it->logPath));
        std::remove(it->tempLibrary.c_str());
        std::remove(it->logPath.c_str());
        it = jobs_.erase(it);
    }
}

}  // namespace articula::editor
