// Writes a PCL cloud of any point type as binary PCD, whole or not at all; QuietPcl silences PCL's
// own messages while nodlab reads or writes a cloud. It includes PCL's headers, so only .cc files
// include it (point_cloud_file.cc, the sensor export's own point type).
#pragma once

#include <stdexcept>
#include <string>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>

#include "io/atomic_file.h"

namespace nodlab::io {

// PCL reports its own errors and warnings on stderr; ours name the file in one line instead.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

// Throws std::runtime_error naming the file on failure; nothing half-written is left.
template <typename PointT>
void WritePclCloud(const std::string& path, const pcl::PointCloud<PointT>& cloud) {
  WriteFileAtomically(path, [&](const std::string& temporary) {
    const QuietPcl quiet;  // an empty cloud draws a warning, though it is written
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
