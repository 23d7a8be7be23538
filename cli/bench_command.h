// `nodlab bench ...`: figures of merit, as a table or one JSON object.
#pragma once

#include <string>

namespace nodlab::cli {

// Physics + controller real-time factor over the whole default mission, on the calling thread.
int BenchSim(const std::string& scenario_path, bool json);

}  // namespace nodlab::cli
