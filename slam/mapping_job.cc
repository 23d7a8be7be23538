#include "slam/mapping_job.h"

namespace nodlab::slam {

void RunMappingJob(LidarMapping& mapping, MappingJob* job) {
  job->ex = mapping.Register(job->deskewed, job->t0_s, job->t1_s, job->T_world_start, job->guess,
                             job->prior, &job->report);
  const Vector6d x = job->ex.tail<6>();
  job->T_world_end = job->T_world_start * MotionToPose(job->ex.head<6>()) * MotionToPose(x);
  job->projected = ProjectToEnd(job->deskewed, job->t0_s, job->t1_s, x);
  mapping.Insert(job->projected, job->T_world_end);
}

}  // namespace nodlab::slam
