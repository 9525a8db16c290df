#pragma once
// Command-line options of articula-editor (parsed in main.cpp).
#include <optional>
#include <string>

namespace articula::editor {

struct EditorOptions {
    std::string library;             // LIBRARY to open; "" = a new library (makeStarterLibrary)
    std::string uiMap;               // --ui-map FILE
    int benchFrames = 0;             // --bench N: play the demo phrase for N frames, print timings
    std::string screenshot;          // --screenshot PATH: window contents as PNG (see main.cpp)
    int quitAfterFrames = 0;         // --quit-after-frames N (0 = run until closed)
    int width = 1280, height = 720;  // initial window size unless settings say otherwise
    bool sizeGiven = false;          // --size given: it wins over the remembered size
    std::optional<double> uiScale;   // --scale S: overrides the settings and the monitor
    int samplesU = 160, samplesV = 120;  // --tessellation UxV: the viewport's sampling
    bool noRecovery = false;             // --no-recovery: do not offer a recovery file
};

// With --ui-map (a test's driver): the map is written at most this often (seconds), and an
// idle editor waits at most this long for input between frames (else 0.25 s), so a driver
// sees the effect of its input within a frame or two instead of up to ~0.45 s later.
inline constexpr double kUiMapInterval = 0.05;
inline constexpr double kUiMapIdleWait = 0.05;

inline constexpr const char* kDemoPhrase = "Мама мыла раму";

}  // namespace articula::editor
