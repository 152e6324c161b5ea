// Version and git commit of the build (generated at build time by cmake/build_info.cmake).
#pragma once
namespace granular {
extern const char* const kVersion;
extern const char* const kGitCommit;
}  // namespace granular
