// The folder a run writes into, made ready before anything is flown: created if missing, and
// cleared of the files an earlier run left under the names this run writes, so that no file of
// that run survives beside this one's (a report of this run drawn from that run's slam.json).
// Anything else in the folder is left alone.
#pragma once

#include <filesystem>

namespace nodlab::cli {

// Throws InputError, naming --out and the path, where the folder cannot be made or written, or
// where one of the run's names is taken by something of the other kind (a folder map.pcd).
void PrepareOutputFolder(const std::filesystem::path& out);

}  // namespace nodlab::cli
