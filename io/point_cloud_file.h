// The run's point clouds as PCD files (PCL's format; `pcl_viewer map.pcd`): written whole or not
// at all, read back with one error naming the file. PCL stays in the .cc (pcl_cloud_writer.h
// for a .cc that has its own PCL point type).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace nodlab::io {

// Binary PCD with fields x y z (float32); an empty cloud is a valid empty (ASCII) PCD. Throws
// std::runtime_error naming the file on failure, leaving nothing half-written.
void WritePcd(const std::string& path, const std::vector<Eigen::Vector3d>& points);

// The x y z of every finite point of a PCD file (binary, ASCII or compressed; other fields
// ignored; NaN is PCL's mark of an invalid point). PCL's own messages are silenced. Throws
// std::runtime_error "PATH: not a readable PCD point cloud" for a missing, unreadable or corrupt
// file.
std::vector<Eigen::Vector3d> ReadPcd(const std::string& path);

}  // namespace nodlab::io
