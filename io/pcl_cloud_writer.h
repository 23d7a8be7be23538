// Writes a PCL cloud of any point type as binary PCD, whole or not at all. It includes PCL's
// headers, so only .cc files include it (point_cloud_file.cc, the sensor export's own points).
#pragma once

#include <stdexcept>
#include <string>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>

#include "io/atomic_file.h"

namespace nodlab::io {

// Throws std::runtime_error naming the file on failure; nothing half-written is left.
template <typename PointT>
void WritePclCloud(const std::string& path, const pcl::PointCloud<PointT>& cloud) {
  WriteFileAtomically(path, [&](const std::string& temporary) {
    pcl::PCDWriter writer;
    int result = 0;
    if (cloud.empty()) {
      // PCL writes no empty binary cloud; an empty ASCII one is still a valid (empty) file.
      pcl::PointCloud<PointT> empty;
      empty.width = 0;
      empty.height = 1;
      result = writer.writeASCII(temporary, empty);
    } else {
      result = writer.writeBinary(temporary, cloud);
    }
    if (result != 0) throw std::runtime_error(path + ": cannot write the point cloud");
  });
}

}  // namespace nodlab::io
