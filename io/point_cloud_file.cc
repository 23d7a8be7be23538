#include "io/point_cloud_file.h"

#include <cmath>
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "io/pcl_cloud_writer.h"

namespace nodlab::io {
namespace {

// False when the file is missing, not a PCD with x y z fields, or cut short. PCL's header reader
// accepts any text as a cloud of no fields and no points, hence the check for the fields; and it
// refuses to read the points of an empty cloud (which WritePcd writes for an empty map), so the
// header alone decides that case.
bool ReadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>* cloud) {
  const QuietPcl quiet;
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  if (reader.readHeader(path, header) != 0) return false;
  for (const char* axis : {"x", "y", "z"}) {
    if (pcl::getFieldIndex(header, axis) < 0) return false;
  }
  return header.width * header.height == 0 || reader.read(path, *cloud) == 0;
}

}  // namespace

void WritePcd(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
  }
  WritePclCloud(path, cloud);
}

std::vector<Eigen::Vector3d> ReadPcd(const std::string& path) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  if (!ReadCloud(path, &cloud)) throw std::runtime_error(path + ": not a readable PCD point cloud");
  std::vector<Eigen::Vector3d> points;
  points.reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      points.emplace_back(p.x, p.y, p.z);
    }
  }
  return points;
}

}  // namespace nodlab::io
