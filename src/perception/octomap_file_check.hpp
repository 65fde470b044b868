#pragma once
// Checks the structure of an OctoMap file before OctoMap reads it. OctoMap's readers recurse
// once per inner node and never look at the stream's state: past the end of a truncated or
// crafted file they keep recursing on stale bytes until the stack overflows (found by
// fuzz_octomap; tests/regressions). Walking the same node stream iteratively first makes such
// a file an InputError instead of a crash.
#include <string>

namespace walkmate::perception {

/// Empty when the file's header is OctoMap's current one with id OcTree, and its node stream
/// (.bt: two bytes of child flags per inner node; .ot: a float and a child byte per node) ends
/// no earlier than its nodes say and nests at most 16 levels (OctoMap's tree depth). Otherwise
/// why not. binary: a .bt file, else a .ot file.
std::string check_octomap_file(const std::string& path, bool binary);

}  // namespace walkmate::perception
