// Writes a file so that it is either wholly there or not changed at all: the text goes to a
// temporary file beside the target, which is renamed over it once complete (rename(2) is atomic
// within one file system).
#pragma once

#include <string>

namespace nodlab::metrics::report {

// Throws std::runtime_error naming the path on failure; no temporary file is left behind.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace nodlab::metrics::report
