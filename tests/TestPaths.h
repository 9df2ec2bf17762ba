#pragma once
// Where tests find the shared reference data (the NASA frames are never copied into the repo).
// FLUTTERLAB_SHARED_DIR in the environment overrides the configure-time default (../shared).
#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace testpaths {

inline std::string sharedDir() {
    const char* e = std::getenv("FLUTTERLAB_SHARED_DIR");
    return (e && *e) ? e : FLUTTERLAB_SHARED_DIR;
}

inline std::string framesDir() { return sharedDir() + "/data/mcalister"; }

inline std::string framePath(const std::string& name) {
    return framesDir() + "/frame_" + name + ".csv";
}

inline bool haveFrames() {
    struct stat st {};
    return stat(framePath("8019").c_str(), &st) == 0;
}

}  // namespace testpaths

// Skips the current test (visibly) when the shared NASA frames are not beside the checkout.
#define REQUIRE_FRAMES()                                                                           \
    do {                                                                                           \
        if (!testpaths::haveFrames())                                                              \
            GTEST_SKIP() << "NASA frames not found in " << testpaths::framesDir();                 \
    } while (0)
