#pragma once
// Mesa's llvmpipe (Debian 12: Mesa 22.3) frees a scene's fence as soon as an unlocked read sees
// every rasterizer thread's count on it, while the last thread may still be inside
// cnd_broadcast and mtx_unlock on that fence: a use-after-free that corrupts a freshly reused
// 112-byte heap block now and then (ThreadSanitizer reports it in every editor run; in a Release
// editor it was a rare SIGSEGV in malloc). With LP_NUM_THREADS=0 llvmpipe rasterizes on the
// thread that flushes, so no other thread ever touches a fence.
//
// Call before the first GL context (GLX or EGL) is made: Mesa reads the variable when it
// creates its screen. A value the user set is kept (their choice, and their risk).
namespace articula::render {

// Returns true when it set LP_NUM_THREADS=0, false when the environment already had a value.
bool useSingleThreadedSoftwareRasterizer();

}  // namespace articula::render
