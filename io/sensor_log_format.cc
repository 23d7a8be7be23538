#include "io/sensor_log_format.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace nodlab::io {
namespace {

using sensors::Ax18a;
using sensors::Utm30lx;

// Little-endian fields appended to a payload.
class Bytes {
 public:
  void U8(uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void F32(float v) {
    uint32_t bits;
    std::memcpy(&bits, &v, 4);
    Le(bits, 4);
  }
  void F64(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    Le(bits, 8);
  }
  std::string Take() { return std::move(out_); }

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  std::string out_;
};

// Reads the same fields back; a payload too short for them throws.
class Fields {
 public:
  Fields(const std::string& payload, const char* what) : p_(payload), what_(what) {}
  uint8_t U8() { return static_cast<uint8_t>(Le(1)); }
  uint16_t U16() { return static_cast<uint16_t>(Le(2)); }
  uint32_t U32() { return static_cast<uint32_t>(Le(4)); }
  float F32() {
    const uint32_t bits = U32();
    float v;
    std::memcpy(&v, &bits, 4);
    return v;
  }
  double F64() {
    const uint64_t bits = Le(8);
    double v;
    std::memcpy(&v, &bits, 8);
    return v;
  }
  // The payload must end exactly here.
  void End() const {
    if (at_ != p_.size()) Fail(std::to_string(p_.size() - at_) + " bytes too many");
  }
  [[noreturn]] void Fail(const std::string& why) const {
    throw std::runtime_error(std::string(what_) + " payload of " + std::to_string(p_.size()) +
                             " bytes: " + why);
  }

 private:
  uint64_t Le(int n) {
    if (at_ + n > p_.size()) Fail("too short");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(static_cast<uint8_t>(p_[at_ + i])) << (8 * i);
    at_ += n;
    return v;
  }
  const std::string& p_;
  const char* what_;
  size_t at_ = 0;
};

void Require(bool ok, const char* what, const std::string& why) {
  if (!ok) throw std::runtime_error(std::string(what) + ": " + why);
}

// A pose as its 3x4 matrix, row by row: a quaternion would round the rotation on the way back.
nlohmann::json PoseJson(const Eigen::Isometry3d& T) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) rows.push_back(T.matrix()(r, c));
  return rows;
}

Eigen::Isometry3d PoseFrom(const nlohmann::json& j, const char* key) {
  Require(j.is_array() && j.size() == 12, key, "expected the 12 numbers of a 3x4 matrix");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      Require(j[r * 4 + c].is_number(), key, "expected numbers");
      T.matrix()(r, c) = j[r * 4 + c].get<double>();
    }
  const double orthogonality =
      (T.linear() * T.linear().transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  Require(std::isfinite(T.translation().norm()) && orthogonality < 1e-6, key,
          "not a rigid transform");
  return T;
}

bool Finite(const Eigen::Vector3d& v) { return std::isfinite(v.x() + v.y() + v.z()); }

}  // namespace

std::string SensorLogHeaderJson(const SensorLogHeader& h) {
  const Eigen::Vector3d& a = h.mount.axis_hinge;
  const nlohmann::json j = {
      {"format", "nodlab sensor log"},
      {"version", kSensorLogVersion},
      {"scenario_yaml", h.scenario_yaml},
      {"lidar_mount",
       {{"T_body_hinge", PoseJson(h.mount.T_body_hinge)},
        {"axis_hinge", {a.x(), a.y(), a.z()}},
        {"T_hinge_lidar", PoseJson(h.mount.T_hinge_lidar)}}},
      {"start", {{"t_s", h.t_start_s}, {"T_world_body", PoseJson(h.T_world_body_start)}}}};
  return j.dump();
}

SensorLogHeader ParseSensorLogHeader(const std::string& json_text) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  Require(j.is_object(), "header", "not a JSON object");
  Require(j.value("format", "") == "nodlab sensor log", "header",
          "format is not 'nodlab sensor log'");
  Require(j.value("version", 0) == kSensorLogVersion, "header",
          "version " + (j.contains("version") ? j["version"].dump() : std::string("missing")) +
              ", this nodlab reads version " + std::to_string(kSensorLogVersion));
  SensorLogHeader h;
  Require(j.contains("scenario_yaml") && j["scenario_yaml"].is_string(), "scenario_yaml",
          "missing");
  h.scenario_yaml = j["scenario_yaml"].get<std::string>();
  Require(j.contains("lidar_mount") && j.contains("start"), "header",
          "lidar_mount or start missing");
  const nlohmann::json& m = j["lidar_mount"];
  h.mount.T_body_hinge = PoseFrom(m.value("T_body_hinge", nlohmann::json()), "T_body_hinge");
  h.mount.T_hinge_lidar = PoseFrom(m.value("T_hinge_lidar", nlohmann::json()), "T_hinge_lidar");
  const nlohmann::json axis = m.value("axis_hinge", nlohmann::json());
  Require(axis.is_array() && axis.size() == 3 && axis[0].is_number() && axis[1].is_number() &&
              axis[2].is_number(),
          "axis_hinge", "expected [x, y, z]");
  h.mount.axis_hinge = {axis[0].get<double>(), axis[1].get<double>(), axis[2].get<double>()};
  Require(std::abs(h.mount.axis_hinge.norm() - 1.0) < 1e-6, "axis_hinge", "not a unit vector");
  const nlohmann::json& start = j["start"];
  Require(start.contains("t_s") && start["t_s"].is_number() &&
              std::isfinite(start["t_s"].get<double>()),
          "start.t_s", "expected a finite number");
  h.t_start_s = start["t_s"].get<double>();
  h.T_world_body_start =
      PoseFrom(start.value("T_world_body", nlohmann::json()), "start.T_world_body");
  return h;
}

std::string EncodeImu(const sensors::ImuSample& s) {
  Bytes b;
  b.F64(s.t_s);
  for (int i = 0; i < 3; ++i) b.F64(s.gyro_radps[i]);
  for (int i = 0; i < 3; ++i) b.F64(s.accel_mps2[i]);
  b.F64(s.q_world_body.w());
  b.F64(s.q_world_body.x());
  b.F64(s.q_world_body.y());
  b.F64(s.q_world_body.z());
  return b.Take();
}

std::string EncodeServo(const sensors::ServoSample& s) {
  Bytes b;
  b.F64(s.t_s);
  b.U16(s.position_tick);
  return b.Take();
}

std::string EncodeScan(const sensors::LidarScan& s) {
  Bytes b;
  b.F64(s.t_s);
  b.F64(s.step_period_s);
  b.U32(s.timestamp_ms);
  b.U8(static_cast<uint8_t>(s.echo_count));
  b.U32(static_cast<uint32_t>(s.range_m.size()));
  for (float r : s.range_m) b.F32(r);
  for (uint32_t v : s.intensity) b.U32(v);
  return b.Take();
}

sensors::ImuSample DecodeImu(const std::string& payload) {
  Fields f(payload, "IMU");
  sensors::ImuSample s;
  s.t_s = f.F64();
  for (int i = 0; i < 3; ++i) s.gyro_radps[i] = f.F64();
  for (int i = 0; i < 3; ++i) s.accel_mps2[i] = f.F64();
  const double w = f.F64(), x = f.F64(), y = f.F64(), z = f.F64();
  f.End();
  s.q_world_body = Eigen::Quaterniond(w, x, y, z);
  if (!std::isfinite(s.t_s) || !Finite(s.gyro_radps) || !Finite(s.accel_mps2))
    f.Fail("a value is not finite");
  if (!(std::abs(s.q_world_body.norm() - 1.0) < 1e-6))
    f.Fail("the attitude is not a unit quaternion");
  return s;
}

sensors::ServoSample DecodeServo(const std::string& payload) {
  Fields f(payload, "encoder");
  sensors::ServoSample s;
  s.t_s = f.F64();
  s.position_tick = f.U16();
  f.End();
  if (!std::isfinite(s.t_s)) f.Fail("the time is not finite");
  if (s.position_tick > Ax18a::kMaxTick) {
    f.Fail("position " + std::to_string(s.position_tick) + " beyond the AX-18A's " +
           std::to_string(Ax18a::kMaxTick));
  }
  return s;
}

sensors::LidarScan DecodeScan(const std::string& payload) {
  Fields f(payload, "scan");
  sensors::LidarScan s;
  s.t_s = f.F64();
  s.step_period_s = f.F64();
  s.timestamp_ms = f.U32();
  s.echo_count = f.U8();
  const uint32_t values = f.U32();
  if (s.echo_count != 1 && s.echo_count != Utm30lx::kMaxEchoes)
    f.Fail("echo count " + std::to_string(s.echo_count) + ", not 1 or 3");
  if (values == 0 || values % s.echo_count != 0 ||
      values / s.echo_count > static_cast<uint32_t>(Utm30lx::kSteps)) {
    f.Fail(std::to_string(values) + " values for " + std::to_string(s.echo_count) +
           " echoes a step, at most " + std::to_string(Utm30lx::kSteps) + " steps");
  }
  if (payload.size() != 25 + 8 * static_cast<size_t>(values)) f.Fail("not the size of its values");
  s.range_m.resize(values);
  s.intensity.resize(values);
  for (float& r : s.range_m) r = f.F32();
  for (uint32_t& v : s.intensity) v = f.U32();
  f.End();
  if (!std::isfinite(s.t_s) || !(s.step_period_s > 0.0 && s.step_period_s < 1.0))
    f.Fail("the time or the step period is not valid");
  for (float r : s.range_m) {
    if (!(r >= 0.0f && r <= Utm30lx::kMaxRangeM)) f.Fail("a range beyond 0-60 m or not finite");
  }
  for (uint32_t v : s.intensity) {
    if (v > Utm30lx::kMaxIntensity) f.Fail("an intensity beyond 18 bits");
  }
  return s;
}

uint32_t MaxPayloadBytes(SensorRecordKind kind) {
  switch (kind) {
    case SensorRecordKind::kHeader:
      return 1u << 20;
    case SensorRecordKind::kImu:
      return 88;
    case SensorRecordKind::kServo:
      return 10;
    case SensorRecordKind::kScan:
      return 25 + 8 * Utm30lx::kSteps * Utm30lx::kMaxEchoes;
    case SensorRecordKind::kEnd:
      return 0;
  }
  return 0;
}

const char* SensorRecordName(SensorRecordKind kind) {
  switch (kind) {
    case SensorRecordKind::kHeader:
      return "header";
    case SensorRecordKind::kImu:
      return "IMU";
    case SensorRecordKind::kServo:
      return "encoder";
    case SensorRecordKind::kScan:
      return "scan";
    case SensorRecordKind::kEnd:
      return "end";
  }
  return "unknown";
}

uint32_t RecordCrc(SensorRecordKind kind, const std::string& payload) {
  const Bytef kind_byte = static_cast<Bytef>(kind);
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, &kind_byte, 1);
  crc =
      crc32(crc, reinterpret_cast<const Bytef*>(payload.data()), static_cast<uInt>(payload.size()));
  return static_cast<uint32_t>(crc);
}

}  // namespace nodlab::io
