// The editor's derived-data cache (derived.hpp): computed once per key, again when any part of
// the key changes or after reset(), and not kept when the computation throws.
#include "session/derived.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace articula::editor {
namespace {

TEST(Derived, ComputesOncePerKey) {
    Derived<std::string, std::uint64_t, int> d;
    int calls = 0;
    auto make = [&] {
        ++calls;
        return std::string("value ") + std::to_string(calls);
    };
    EXPECT_EQ(d.value(), nullptr);
    EXPECT_EQ(d.get({7, 1}, make), "value 1");
    EXPECT_EQ(d.get({7, 1}, make), "value 1");
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(d.current({7, 1}));
    // Either part of the key.
    EXPECT_EQ(d.get({8, 1}, make), "value 2");
    EXPECT_EQ(d.get({8, 2}, make), "value 3");
    EXPECT_FALSE(d.current({8, 1}));
    // Back to an earlier key: computed again (only the last key is kept).
    EXPECT_EQ(d.get({7, 1}, make), "value 4");
    d.reset();
    EXPECT_EQ(d.value(), nullptr);
    EXPECT_EQ(d.get({7, 1}, make), "value 5");
    EXPECT_EQ(calls, 5);
}

TEST(Derived, AComputationThatThrowsKeepsNothing) {
    Derived<int, int> d;
    EXPECT_EQ(d.get({1}, [] { return 10; }), 10);
    EXPECT_THROW(d.get({2}, []() -> int { throw std::runtime_error("bad"); }), std::runtime_error);
    EXPECT_EQ(d.value(), nullptr);
    EXPECT_FALSE(d.current({1}));
    EXPECT_EQ(d.get({2}, [] { return 20; }), 20);
}

TEST(DerivedKey, SaysWhenTheKeyChanged) {
    DerivedKey<std::tuple<std::uint64_t, std::string, double>> k;
    EXPECT_TRUE(k.update({1, "а", 0.5}));
    EXPECT_FALSE(k.update({1, "а", 0.5}));
    EXPECT_TRUE(k.update({1, "а", 0.6}));
    EXPECT_TRUE(k.update({1, "о", 0.6}));
    EXPECT_TRUE(k.update({2, "о", 0.6}));
    k.reset();
    EXPECT_FALSE(k.current({2, "о", 0.6}));
    EXPECT_TRUE(k.update({2, "о", 0.6}));
}

}  // namespace
}  // namespace articula::editor
