#pragma once
// `rotorlab batch --slurm`: the same entries as a Slurm job array, one task per entry running
// `rotorlab batch MANIFEST -o DIR --entry K` (K = SLURM_ARRAY_TASK_ID), then a job that depends on the whole
// array (afterany: failed tasks too) running `rotorlab batch MANIFEST -o DIR --collect` for the summary and
// gallery. DIR, the manifest and its files must be on a filesystem every node sees, at the same path.
#include <string>

#include "core/stop_request.h"

namespace rotorlab {

struct SlurmOptions {
  std::string partition;      // sbatch --partition ("" = the cluster's default)
  std::string time;           // sbatch --time per task ("" = the partition's default)
  int cpus_per_task = 0;      // sbatch --cpus-per-task (0 = the cluster's default)
  bool wait = false;          // block until the collect job ended (sbatch --wait)
};

struct SlurmSubmission {
  std::string array_job_id, collect_job_id;
  int collect_exit_code = 0;  // with wait: the collect job's exit code (sbatch --wait's)
};

// Writes DIR/slurm/{array,collect}.sh and submits them with sbatch (from PATH). Throws std::runtime_error
// with sbatch's message when a submission fails.
SlurmSubmission submit_batch_to_slurm(const std::string& program, const std::string& manifest,
                                      const std::string& out_dir, int entries, const SlurmOptions& options,
                                      const StopRequest* stop);

}  // namespace rotorlab
