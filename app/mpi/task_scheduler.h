// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "pipeline/main_job.h"
#include "pipeline/run_config.h"

namespace calligraphy::mpi {

/// Rank 0's main job: prepares DIR, hands the independent tasks (planMainJobTasks: the
/// classifier, each class's evaluator and learning) to every rank, itself included, one task
/// per rank at a time, longest expected first once what it needs is done; writes what comes
/// back into DIR (so the other ranks need no shared file system) with each learning checkpoint
/// as it arrives; then runs the rest of the job (runMainJob with resume), which finds those
/// tasks done. DIR/tasks.json records where and how long each task ran.
///
/// options.stop (Ctrl-C, or mpirun's SIGTERM when a rank died) stops handing out tasks, asks
/// the running ones to stop at their next boundary, keeps their checkpoints and returns
/// Interrupted after naming each rank's unfinished task; `--resume` then keeps every finished
/// task and reruns only the rest. A task that fails is reported and left to the job's own step,
/// which runs it again in this process and reports its failure as the single-process run would.
MainJobResult runMainJobOnRanks(const RunConfig& config, const MainJobOptions& options);

}  // namespace calligraphy::mpi
