// The editor's "New" library (library_io.hpp). Its own file: it needs the default head.
#include "articula/library/library_io.hpp"

namespace articula {

PoseLibrary makeStarterLibrary() {
    PoseLibrary lib;
    lib.head = makeDefaultHead();
    lib.language = "";
    lib.defaultDuration = 0.2;
    Pose rest;
    rest.key = kRestPoseKey;
    rest.label = "rest";
    lib.poses.push_back(rest);
    return lib;
}

}  // namespace articula
