// The threaded mode's mapping worker on synthetic sweeps of a box room: it maps each job exactly
// as the caller's thread would (same bits, same map), always on the one thread it owns, and its
// destructor lets a job in flight finish into the map before the thread ends.
#include <catch2/catch.hpp>

#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

#include "slam/mapping_worker.h"
#include "tests/test_support.h"

using namespace nodlab;
using Eigen::Vector3d;

namespace {

pid_t ThreadId() { return static_cast<pid_t>(syscall(SYS_gettid)); }

// A 6 m x 5 m x 3 m room seen from a vehicle standing `offset` from its centre (1.2 m above the
// floor): planar points on the six faces, edge points on the four vertical corners, spread in
// time over one second and numbered into scan lines of 50.
slam::SweepFeatures BoxRoomSweep(const Vector3d& offset) {
  std::vector<Vector3d> planes, edges;
  for (double a = -2.4; a <= 2.4; a += 0.2) {
    for (double b = -1.0; b <= 1.6; b += 0.2) {
      planes.emplace_back(3.0, a, b);
      planes.emplace_back(-3.0, a, b);
      planes.emplace_back(a, 2.5, b);
      planes.emplace_back(a, -2.5, b);
    }
    for (double b = -2.8; b <= 2.8; b += 0.2) {
      planes.emplace_back(b, a, -1.2);
      planes.emplace_back(b, a, 1.8);
    }
  }
  for (double z = -1.1; z <= 1.7; z += 0.04) {
    for (const double x : {-3.0, 3.0}) {
      for (const double y : {-2.5, 2.5}) edges.emplace_back(x, y, z);
    }
  }
  slam::SweepFeatures sweep;
  const auto add = [&](const std::vector<Vector3d>& points, std::vector<slam::FeaturePoint>* out) {
    for (size_t k = 0; k < points.size(); ++k) {
      const double t_s = static_cast<double>(k) / static_cast<double>(points.size());
      out->push_back({points[k] - offset, t_s, static_cast<int>(k / 50)});
    }
  };
  add(planes, &sweep.flat);
  add(planes, &sweep.less_flat);
  add(edges, &sweep.sharp);
  add(edges, &sweep.less_sharp);
  return sweep;
}

// The first sweep into an empty map; the second from 10 cm further along x, to register to it.
std::vector<slam::MappingJob> TwoJobs() {
  std::vector<slam::MappingJob> jobs(2);
  for (int k = 0; k < 2; ++k) {
    slam::MappingJob& job = jobs[k];
    const Vector3d offset(0.1 * k, 0.0, 0.0);
    job.deskewed = BoxRoomSweep(offset);
    job.t0_s = k;
    job.t1_s = k + 1.0;
    job.T_world_start = slam::Pose3::Identity();
    job.T_world_start.translation() = offset;
  }
  return jobs;
}

// Where each mapping job ran, and how many began and ended; optionally holding each job at its
// start so that it is surely in flight when the test acts.
class MappingStages : public slam::StageObserver {
 public:
  explicit MappingStages(std::chrono::milliseconds hold = std::chrono::milliseconds(0))
      : hold_(hold) {}
  void Begin(slam::SlamStage stage) override {
    if (stage != slam::SlamStage::kMapping) return;
    threads.insert(ThreadId());
    ++began;
    std::this_thread::sleep_for(hold_);
  }
  void End(slam::SlamStage stage) override {
    if (stage == slam::SlamStage::kMapping) ++ended;
  }
  std::set<pid_t> threads;
  std::atomic<int> began{0}, ended{0};

 private:
  std::chrono::milliseconds hold_;
};

void CheckSameResult(const slam::MappingJob& a, const slam::MappingJob& b) {
  CHECK(a.ex == b.ex);
  CHECK(a.T_world_end.matrix() == b.T_world_end.matrix());
  CHECK(a.report.registered == b.report.registered);
  CHECK(a.report.plane_matches == b.report.plane_matches);
  CHECK(a.projected.planes == b.projected.planes);
  CHECK(a.projected.edges == b.projected.edges);
}

}  // namespace

TEST_CASE("the mapping worker maps each job as the caller's thread would, on one own thread",
          "[slam][threaded]") {
  std::vector<slam::MappingJob> direct = TwoJobs();
  slam::LidarMapping direct_map{slam::MappingConfig{}};
  for (slam::MappingJob& job : direct) slam::RunMappingJob(direct_map, &job);
  REQUIRE(!direct[0].report.registered);  // nothing to register to yet
  REQUIRE(direct[1].report.registered);
  REQUIRE(direct_map.plane_map().size() > 500u);

  std::vector<slam::MappingJob> jobs = TwoJobs();
  slam::LidarMapping map{slam::MappingConfig{}};
  MappingStages stages;
  std::string thread_name;
  {
    slam::MappingWorker worker(map);
    CHECK(!worker.in_flight());
    CHECK(!worker.TakeIfDone());
    worker.Start(jobs[0], &stages);
    CHECK(worker.in_flight());
    const slam::MappingJob first = worker.Take();
    CHECK(!worker.in_flight());
    CheckSameResult(first, direct[0]);

    worker.Start(jobs[1], &stages);
    std::optional<slam::MappingJob> second;
    for (int k = 0; k < 10000 && !second; ++k) {
      second = worker.TakeIfDone();
      if (!second) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    REQUIRE(second);
    CHECK(!worker.in_flight());
    CheckSameResult(*second, direct[1]);
    REQUIRE(stages.threads.size() == 1u);
    thread_name =
        test::ReadFile("/proc/self/task/" + std::to_string(*stages.threads.begin()) + "/comm");
  }
  CHECK(map.plane_map().size() == direct_map.plane_map().size());
  CHECK(map.edge_map().size() == direct_map.edge_map().size());
  CHECK(stages.began == 2);
  CHECK(stages.ended == 2);
  CHECK(*stages.threads.begin() != ThreadId());
  CHECK(thread_name == "slam-mapping\n");
}

TEST_CASE("destroying the mapping worker with a job in flight lets the job finish into the map",
          "[slam][threaded]") {
  std::vector<slam::MappingJob> direct = TwoJobs();
  slam::LidarMapping direct_map{slam::MappingConfig{}};
  slam::RunMappingJob(direct_map, &direct[0]);

  slam::LidarMapping map{slam::MappingConfig{}};
  MappingStages stages(std::chrono::milliseconds(200));  // still in flight at the destructor
  {
    slam::MappingWorker worker(map);
    worker.Start(TwoJobs()[0], &stages);
    CHECK(worker.in_flight());
  }
  CHECK(stages.began == 1);
  CHECK(stages.ended == 1);
  CHECK(map.plane_map().size() == direct_map.plane_map().size());
  CHECK(map.edge_map().size() == direct_map.edge_map().size());
}

TEST_CASE("a mapping worker that never got a job ends at once", "[slam][threaded]") {
  slam::LidarMapping map{slam::MappingConfig{}};
  const auto start = std::chrono::steady_clock::now();
  { slam::MappingWorker worker(map); }
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(1));
  CHECK(map.plane_map().size() == 0u);
}
