#pragma once
// Identity of the code that computes results, compiled in at build time
// (cmake/BuildId.cmake): "<version>+g<git commit>.src-<hash of every library
// and CLI source file, the compiler and its flags>". Cached results (prepared
// beds, study jobs) store it and are not reused by another build unless asked.
#include <string>

namespace biotill {

const std::string& build_id();

namespace detail {
const char* compiled_build_id();  // generated build_id.cpp
/// Replaces the identity for this process (tests of the cache checks); empty:
/// back to the compiled-in one.
void override_build_id(const std::string& id);
}  // namespace detail

}  // namespace biotill
