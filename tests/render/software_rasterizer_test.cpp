// Mesa's llvmpipe must rasterize on the thread that draws (render/software_rasterizer.hpp):
// with worker threads, it frees fences they are still signalling (a heap corruption ThreadSanitizer
// showed in every editor run). After a real frame, the process has no llvmpipe thread.
#include "articula/render/software_rasterizer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "articula/render/offscreen_context.hpp"
#include "articula/render/offscreen_renderer.hpp"

namespace articula::render {
namespace {

// The names of this process's threads that llvmpipe made ("llvmpipe-0", ...).
std::vector<std::string> rasterizerThreads() {
    std::vector<std::string> names;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream comm(task.path() / "comm");
        std::string name;
        std::getline(comm, name);
        if (name.rfind("llvmpipe", 0) == 0) names.push_back(name);
    }
    return names;
}

class SoftwareRasterizer : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { unsetenv("DISPLAY"); }
};

TEST_F(SoftwareRasterizer, AFrameDrawnOnLlvmpipeLeavesNoRasterizerThreads) {
    std::string renderer;
    {
        const auto context = OffscreenContext::create();
        renderer = context->renderer();
    }
    if (renderer.find("llvmpipe") == std::string::npos)
        GTEST_SKIP() << "not llvmpipe: " << renderer;
    EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
    const HeadModel head = makeDefaultHead();
    OffscreenRenderer r(head, 160, 120, 40, 30);
    const Image frame = r.render(toCartesian(head.rest), Camera::preset(ViewPreset::Front));
    EXPECT_EQ(frame.width, 160);
    EXPECT_EQ(rasterizerThreads(), std::vector<std::string>{});
}

TEST_F(SoftwareRasterizer, AValueTheUserSetIsKept) {
    const std::string before = std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS") : "";
    setenv("LP_NUM_THREADS", "3", 1);
    EXPECT_FALSE(useSingleThreadedSoftwareRasterizer());
    EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
    unsetenv("LP_NUM_THREADS");
    EXPECT_TRUE(useSingleThreadedSoftwareRasterizer());
    EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
    if (!before.empty()) setenv("LP_NUM_THREADS", before.c_str(), 1);
}

}  // namespace
}  // namespace articula::render
