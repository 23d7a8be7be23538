// The nodlab sensor log (.nlog): every sample the SLAM core was given, in the order it was given
// them, so that `nodlab replay` feeds the core exactly the calls of the run that recorded it, and
// a flight's data can be run again under other SLAM settings.
//
//   file   = magic record...           magic: 89 'N' 'L' 'O' 'G' 0D 0A 1A (as PNG's: a transfer
//                                      that mangles bytes or line ends shows in the first 8)
//   record = length:u32 kind:u8 payload[length] crc:u32     crc: CRC-32 (zlib) of kind, payload
//
//   kind 1 header, the first record and only there: UTF-8 JSON (SensorLogHeader)
//   kind 2 IMU sample: t_s f64, gyro_radps 3 f64, accel_mps2 3 f64, q_world_body w x y z 4 f64
//   kind 3 encoder sample: t_s f64, position_tick u16
//   kind 4 scan: t_s f64, step_period_s f64, timestamp_ms u32, echo_count u8, values u32,
//          range_m f32[values], intensity u32[values]
//   kind 5 end, the last record: empty. A log without it is a recording that stopped early.
//
// Numbers are little-endian IEEE 754 and integers, whatever the host. Doubles are stored whole,
// so a replay is bit-for-bit the recorded run's input.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Geometry>

#include "sensors/sensor_types.h"

namespace nodlab::io {

constexpr char kSensorLogMagic[8] = {'\x89', 'N', 'L', 'O', 'G', '\r', '\n', '\x1a'};
constexpr int kSensorLogVersion = 1;

enum class SensorRecordKind : uint8_t { kHeader = 1, kImu = 2, kServo = 3, kScan = 4, kEnd = 5 };

// What a replay needs besides the samples.
struct SensorLogHeader {
  // The scenario the recording ran (`nodlab run`'s scenario.yaml): the SLAM's settings, the
  // IMU's rate and the nod's, the drift target's environment.
  std::string scenario_yaml;
  sensors::LidarMount mount;
  // Where the SLAM started: the first pose of estimate.tum.
  double t_start_s = 0.0;
  Eigen::Isometry3d T_world_body_start = Eigen::Isometry3d::Identity();
};

// The header record's JSON text, and back; the parse throws std::runtime_error saying which
// field is missing or wrong.
std::string SensorLogHeaderJson(const SensorLogHeader& header);
SensorLogHeader ParseSensorLogHeader(const std::string& json_text);

// Record payloads (the layout above).
std::string EncodeImu(const sensors::ImuSample& s);
std::string EncodeServo(const sensors::ServoSample& s);
std::string EncodeScan(const sensors::LidarScan& s);
// These throw std::runtime_error saying what is wrong with the payload (its size, a value out of
// range); the caller adds where it lies.
sensors::ImuSample DecodeImu(const std::string& payload);
sensors::ServoSample DecodeServo(const std::string& payload);
sensors::LidarScan DecodeScan(const std::string& payload);

// The largest payload of each kind a reader accepts, so that a corrupt length cannot ask for
// gigabytes: a header of 1 MiB, a three-echo scan of every step.
uint32_t MaxPayloadBytes(SensorRecordKind kind);
const char* SensorRecordName(SensorRecordKind kind);

// CRC-32 of the kind byte followed by the payload, as stored after each record.
uint32_t RecordCrc(SensorRecordKind kind, const std::string& payload);

}  // namespace nodlab::io
