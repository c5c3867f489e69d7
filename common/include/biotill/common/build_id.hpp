#pragma once
// Identity of the code that computes results, compiled in at build time
// (cmake/BuildId.cmake): "<version>+src-<hash of every library and CLI
// source file, the compiler and its flags>". Cached results (prepared beds,
// study jobs) store it and are not reused by another build unless asked.
#include <string>

namespace biotill {

const std::string& build_id();
/// "g<commit>" of the source tree it was built from ("no-git" outside a clone);
/// for information: not part of build_id (a docs-only commit keeps the caches).
const char* git_commit();

namespace detail {
const char* compiled_build_id();   // generated build_id.cpp
const char* compiled_git_commit();
/// Replaces the identity for this process (tests of the cache checks); empty:
/// back to the compiled-in one.
void override_build_id(const std::string& id);
}  // namespace detail

}  // namespace biotill
