// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pipeline/main_job.h"

namespace calligraphy::batch {

/// How a `run` command line runs the main job: `--batch run` in this process (runMainJob),
/// calligraphy-mpi's `run` across MPI ranks. `command` is how the user continues an
/// interrupted run ("--batch run", "mpirun … calligraphy-mpi run").
struct MainJobRunner {
    std::string command;
    std::function<MainJobResult(const RunConfig&, const MainJobOptions&)> run;
};

/// The `run` command: its options (--config, --preset, --out, --resume, --cache, …), the run
/// folder's checks and lock, Ctrl-C, the exit status; the job itself through `runner`.
int runMainJobCommand(const std::vector<std::string>& arguments, const MainJobRunner& runner);

}  // namespace calligraphy::batch
