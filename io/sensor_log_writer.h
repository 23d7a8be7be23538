// Records a sensor log (io/sensor_log_format.h) as the samples come, so that a recording cut
// short by a crash or a kill keeps every record that reached the disk, and the reader can tell
// it from a finished one (which ends with the end record).
#pragma once

#include <cstdio>
#include <string>

#include "io/sensor_log_format.h"

namespace nodlab::io {

class SensorLogWriter {
 public:
  // Creates path (replacing a file there) and writes the magic and the header record. Throws
  // std::runtime_error naming the path when it cannot be written.
  SensorLogWriter(const std::string& path, const SensorLogHeader& header);
  // Without Finish the log stays without its end record: a recording that stopped early.
  ~SensorLogWriter();
  SensorLogWriter(const SensorLogWriter&) = delete;
  SensorLogWriter& operator=(const SensorLogWriter&) = delete;

  // The samples in the order the SLAM core takes them: IMU, encoder, scans.
  void Add(const sensors::SensorStreams& streams);
  // Writes the end record and closes the file; throws as the constructor.
  void Finish();

 private:
  void Record(SensorRecordKind kind, const std::string& payload);

  std::string path_;
  std::FILE* file_ = nullptr;
};

}  // namespace nodlab::io
