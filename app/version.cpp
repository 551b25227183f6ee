// `stride --version`: this program's version and those of the libraries it
// runs on (Simbody and NLopt as loaded at run time, yaml-cpp as built with:
// it has no run-time version call).
#include <cstdio>
#include <string>

#include <nlopt.hpp>
#include <simbody/internal/common.h>

#include "app/commands.h"

int versionCommand(const std::vector<std::string>&) {
    int sMajor = 0, sMinor = 0, sBuild = 0;
    SimTK_version_simbody(&sMajor, &sMinor, &sBuild);
    int nMajor = 0, nMinor = 0, nBugfix = 0;
    nlopt::version(nMajor, nMinor, nBugfix);
    std::printf("stride %s\n", STRIDE_VERSION);
    std::printf("Simbody %d.%d.%d\n", sMajor, sMinor, sBuild);
    std::printf("NLopt %d.%d.%d\n", nMajor, nMinor, nBugfix);
    std::printf("yaml-cpp %s\n", STRIDE_YAML_CPP_VERSION);
    return 0;
}
