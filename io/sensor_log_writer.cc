#include "io/sensor_log_writer.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace nodlab::io {
namespace {

std::string Le32(uint32_t v) {
  std::string out(4, '\0');
  for (int i = 0; i < 4; ++i) out[i] = static_cast<char>((v >> (8 * i)) & 0xff);
  return out;
}

}  // namespace

SensorLogWriter::SensorLogWriter(const std::string& path, const SensorLogHeader& header)
    : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (!file_) throw std::runtime_error(path + ": cannot create file: " + std::strerror(errno));
  if (std::fwrite(kSensorLogMagic, 1, sizeof(kSensorLogMagic), file_) != sizeof(kSensorLogMagic))
    throw std::runtime_error(path + ": write failed");
  Record(SensorRecordKind::kHeader, SensorLogHeaderJson(header));
}

SensorLogWriter::~SensorLogWriter() {
  if (file_) std::fclose(file_);
}

void SensorLogWriter::Add(const sensors::SensorStreams& streams) {
  for (const sensors::ImuSample& s : streams.imu) Record(SensorRecordKind::kImu, EncodeImu(s));
  for (const sensors::ServoSample& s : streams.servo)
    Record(SensorRecordKind::kServo, EncodeServo(s));
  for (const sensors::LidarScan& s : streams.scans) Record(SensorRecordKind::kScan, EncodeScan(s));
}

void SensorLogWriter::Finish() {
  Record(SensorRecordKind::kEnd, "");
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

void SensorLogWriter::Record(SensorRecordKind kind, const std::string& payload) {
  if (!file_) throw std::logic_error(path_ + ": a record after Finish");
  std::string record = Le32(static_cast<uint32_t>(payload.size()));
  record.push_back(static_cast<char>(kind));
  record += payload;
  record += Le32(RecordCrc(kind, payload));
  if (std::fwrite(record.data(), 1, record.size(), file_) != record.size())
    throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace nodlab::io
