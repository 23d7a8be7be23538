// A sensor log's records grouped back into the batches the SLAM core was given them in: each
// run of IMU, then encoder, then scan records is one physics step's samples (SlamFeed::Add, in
// that order). Feeding the batches gives the core the recorded calls in the recorded order.
#pragma once

#include <utility>

#include "io/sensor_log_reader.h"

namespace nodlab::cli {

class LogBatcher {
 public:
  // Adds the next record. When it begins a new batch, the finished one is moved to *done and
  // the call returns true.
  bool Add(const io::SensorRecord& record, sensors::SensorStreams* done) {
    const bool starts_new = record.index() < last_kind_;
    if (starts_new) *done = Flush();
    last_kind_ = record.index();
    if (const auto* s = std::get_if<sensors::ImuSample>(&record)) batch_.imu.push_back(*s);
    if (const auto* s = std::get_if<sensors::ServoSample>(&record)) batch_.servo.push_back(*s);
    if (const auto* s = std::get_if<sensors::LidarScan>(&record)) batch_.scans.push_back(*s);
    return starts_new;
  }
  // The batch in progress, moved out.
  sensors::SensorStreams Flush() {
    last_kind_ = 0;
    return std::exchange(batch_, {});
  }

 private:
  sensors::SensorStreams batch_;
  size_t last_kind_ = 0;
};

}  // namespace nodlab::cli
