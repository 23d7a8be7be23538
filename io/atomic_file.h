// Writes a file so that it is either wholly there or not changed at all: the content goes to a
// temporary file beside the target, which is renamed over it once complete (rename(2) is atomic
// within one file system). The one way nodlab writes a file whole: reports, metrics.json, point
// clouds, the export's files.
#pragma once

#include <functional>
#include <string>

namespace nodlab::io {

// Throws std::runtime_error naming the path on failure; no temporary file is left behind.
void WriteFileAtomically(const std::string& path, const std::string& text);

// For files another library writes (PCL's point clouds): write_whole_file(temporary_path) writes
// the complete file at the path it is given (it exists, empty) and throws on failure. The file is
// then made readable by all (0644), flushed to disk and renamed to path. On any failure, the
// callback's exception included, the temporary file is removed, path is untouched and the error
// is rethrown (std::runtime_error naming path when the write itself failed).
void WriteFileAtomically(
    const std::string& path,
    const std::function<void(const std::string& temporary_path)>& write_whole_file);

}  // namespace nodlab::io
