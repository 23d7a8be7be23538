#include "io/sensor_log_reader.h"

#include <cerrno>
#include <cmath>
#include <cstring>

namespace nodlab::io {
namespace {

uint32_t Le32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(static_cast<uint8_t>(bytes[at + i])) << (8 * i);
  return v;
}

bool KnownKind(uint8_t kind) {
  return kind >= static_cast<uint8_t>(SensorRecordKind::kHeader) &&
         kind <= static_cast<uint8_t>(SensorRecordKind::kEnd);
}

}  // namespace

SensorLogReader::SensorLogReader(const std::string& path)
    : path_(path), file_(std::fopen(path.c_str(), "rb")) {
  if (!file_) throw SensorLogError(path + ": cannot open: " + std::strerror(errno), 0, false);
  if (Read(sizeof(kSensorLogMagic)) !=
      std::string(kSensorLogMagic, kSensorLogMagic + sizeof(kSensorLogMagic))) {
    Fail(0, "not a nodlab sensor log (its first 8 bytes are not the .nlog magic)");
  }
  const uint64_t at = offset_;
  std::string payload;
  if (ReadRecord(&payload) != SensorRecordKind::kHeader)
    Fail(at, "the first record is not the header");
  try {
    header_ = ParseSensorLogHeader(payload);
  } catch (const std::exception& e) {
    Fail(at, std::string("header: ") + e.what());
  }
}

SensorLogReader::~SensorLogReader() {
  if (file_) std::fclose(file_);
}

void SensorLogReader::Fail(uint64_t at, const std::string& what, bool truncated) const {
  throw SensorLogError(path_ + ": byte " + std::to_string(at) + ": " + what, at, truncated);
}

std::string SensorLogReader::Read(size_t n) {
  std::string bytes(n, '\0');
  const size_t got = std::fread(bytes.data(), 1, n, file_);
  if (got < n && std::ferror(file_))
    Fail(offset_ + got, std::string("read failed: ") + std::strerror(errno));
  bytes.resize(got);
  offset_ += got;
  return bytes;
}

SensorRecordKind SensorLogReader::ReadRecord(std::string* payload) {
  const uint64_t at = offset_;
  const std::string head = Read(5);
  if (head.empty()) {
    Fail(at, "the file ends without its end record (the recording stopped early)", true);
  }
  if (head.size() < 5) Fail(at, "the file ends inside a record's length and kind", true);
  const uint32_t length = Le32(head, 0);
  const uint8_t kind_byte = static_cast<uint8_t>(head[4]);
  if (!KnownKind(kind_byte)) Fail(at, "unknown record kind " + std::to_string(kind_byte));
  const SensorRecordKind kind = static_cast<SensorRecordKind>(kind_byte);
  const char* name = SensorRecordName(kind);
  if (length > MaxPayloadBytes(kind)) {
    Fail(at, std::string(name) + " record of " + std::to_string(length) + " bytes, at most " +
                 std::to_string(MaxPayloadBytes(kind)));
  }
  *payload = Read(length);
  const std::string crc = Read(4);
  if (payload->size() < length || crc.size() < 4) {
    Fail(at,
         std::string("the file ends inside a ") + name + " record (the recording stopped early)",
         true);
  }
  if (Le32(crc, 0) != RecordCrc(kind, *payload)) {
    Fail(at, std::string(name) + " record's checksum does not match: the file is corrupt");
  }
  return kind;
}

void SensorLogReader::CheckOrder(double t_s, double* last_t_s, const char* stream,
                                 uint64_t at) const {
  if (t_s < *last_t_s) {
    char what[160];
    std::snprintf(what, sizeof(what), "%s sample at t=%.6f s comes after one at t=%.6f s", stream,
                  t_s, *last_t_s);
    Fail(at, what);
  }
  *last_t_s = t_s;
}

std::optional<SensorRecord> SensorLogReader::Next() {
  if (ended_) {
    if (std::fgetc(file_) != EOF) Fail(offset_, "bytes after the end record");
    return std::nullopt;
  }
  const uint64_t at = offset_;
  std::string payload;
  const SensorRecordKind kind = ReadRecord(&payload);
  try {
    switch (kind) {
      case SensorRecordKind::kHeader:
        Fail(at, "a second header record");
      case SensorRecordKind::kEnd:
        ended_ = true;
        return Next();
      case SensorRecordKind::kImu: {
        sensors::ImuSample s = DecodeImu(payload);
        CheckOrder(s.t_s, &last_imu_t_s_, "IMU", at);
        return s;
      }
      case SensorRecordKind::kServo: {
        sensors::ServoSample s = DecodeServo(payload);
        CheckOrder(s.t_s, &last_servo_t_s_, "encoder", at);
        return s;
      }
      case SensorRecordKind::kScan: {
        sensors::LidarScan s = DecodeScan(payload);
        CheckOrder(s.t_s, &last_scan_t_s_, "scan", at);
        return s;
      }
    }
  } catch (const SensorLogError&) {
    throw;
  } catch (const std::exception& e) {
    Fail(at, e.what());
  }
  Fail(at, "unknown record kind");
}

}  // namespace nodlab::io
