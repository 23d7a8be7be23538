// Reads a sensor log (io/sensor_log_format.h) record by record, checking each one whole: its
// length against its kind, its checksum, its values, and each stream's time order. Whatever is
// wrong is reported with the byte offset of the record that carries it.
#pragma once

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

#include "io/sensor_log_format.h"

namespace nodlab::io {

// "PATH: byte N: what". truncated(): the file stops early, inside a record or before the end
// record, so that every record before offset() is whole: a recording cut short, not corrupt.
class SensorLogError : public std::runtime_error {
 public:
  SensorLogError(const std::string& message, uint64_t offset, bool truncated)
      : std::runtime_error(message), offset_(offset), truncated_(truncated) {}
  uint64_t offset() const { return offset_; }
  bool truncated() const { return truncated_; }

 private:
  uint64_t offset_;
  bool truncated_;
};

using SensorRecord = std::variant<sensors::ImuSample, sensors::ServoSample, sensors::LidarScan>;

// The host time of a record's sample [s].
inline double SampleTime(const SensorRecord& record) {
  return std::visit([](const auto& sample) { return sample.t_s; }, record);
}

class SensorLogReader {
 public:
  // Opens the log and reads its magic and header; throws SensorLogError.
  explicit SensorLogReader(const std::string& path);
  ~SensorLogReader();
  SensorLogReader(const SensorLogReader&) = delete;
  SensorLogReader& operator=(const SensorLogReader&) = delete;

  const SensorLogHeader& header() const { return header_; }
  // The next sample, or nothing once the end record is read; throws SensorLogError.
  std::optional<SensorRecord> Next();
  // Where the next record starts [bytes into the file].
  uint64_t offset() const { return offset_; }

 private:
  [[noreturn]] void Fail(uint64_t at, const std::string& what, bool truncated = false) const;
  // Reads n bytes, or fewer where the file ends.
  std::string Read(size_t n);
  SensorRecordKind ReadRecord(std::string* payload);
  void CheckOrder(double t_s, double* last_t_s, const char* stream, uint64_t at) const;

  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t offset_ = 0;
  bool ended_ = false;
  SensorLogHeader header_;
  double last_imu_t_s_ = -INFINITY, last_servo_t_s_ = -INFINITY, last_scan_t_s_ = -INFINITY;
};

}  // namespace nodlab::io
