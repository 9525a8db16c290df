// The editor's "New" library is a valid library on the default head.
#include <gtest/gtest.h>

#include "articula/library/library_io.hpp"

namespace articula {
namespace {

TEST(StarterLibrary, IsValidAndMinimal) {
    const PoseLibrary lib = makeStarterLibrary();
    EXPECT_TRUE(lib.muscles.empty());
    ASSERT_EQ(lib.poses.size(), 1u);
    EXPECT_EQ(lib.poses[0].key, kRestPoseKey);
    EXPECT_EQ(lib.language, "");
    EXPECT_EQ(lib.defaultDuration, 0.2);
    EXPECT_EQ(lib.head.spec.nu, default_head::kColumns);
    EXPECT_EQ(lib.head.spec.nv, default_head::kRows);
    const std::string saved = serializeLibrary(lib);
    const LoadResult r = parseLibrary(saved, "new.json");
    ASSERT_TRUE(r.ok()) << r.formatted();
    EXPECT_TRUE(r.issues.empty()) << r.formatted();
    EXPECT_EQ(serializeLibrary(*r.library), saved);
}

}  // namespace
}  // namespace articula
