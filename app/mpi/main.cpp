// SPDX-License-Identifier: Apache-2.0
// calligraphy-mpi: the main job (`--batch run`) across the processes of an MPI job, on one
// machine or several:
//
//   mpirun -np 4 calligraphy-mpi run --preset characters --out DIR
//
// Rank 0 parses the command line, holds DIR and schedules; every rank, rank 0 included, runs
// one task at a time (CALLIGRAPHY_THREADS threads each). A separate executable keeps MPI out of
// the studio: the desktop program and its .deb do not need an MPI library to start.

#include <iostream>
#include <string>
#include <vector>

#include <mpi.h>

#include "batch/batch_main.h"
#include "batch/run_command.h"
#include "batch/stop_on_signals.h"
#include "core/errors.h"
#include "mpi_channel.h"
#include "nn/gemm.h"
#include "task_scheduler.h"
#include "task_worker.h"
#include "version.h"

namespace {

using namespace calligraphy;

const char* const kUsage =
    "Usage: mpirun [-np N] calligraphy-mpi run [--config FILE | --preset NAME] --out DIR "
    "[--resume] [--cache DIR]\n"
    "       calligraphy-mpi --version\n"
    "The options of `calligraphy-studio --batch run` (calligraphy-mpi run --help). The\n"
    "classifier, each class's evaluator and each class's learning run on the ranks, one task\n"
    "a rank at a time; rank 0 writes DIR. CALLIGRAPHY_THREADS sets each rank's threads.\n";

int runRankZero(const std::vector<std::string>& arguments) {
    try {
        if (!arguments.empty() && arguments[0] == "--version") {
            std::cout << "calligraphy-mpi " << kVersion << "\n";
            return batch::kExitSuccess;
        }
        if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h") {
            std::cout << kUsage;
            return batch::kExitSuccess;
        }
        if (arguments[0] != "run") {
            throw InputError("unknown command '" + arguments[0] + "' (the one command is run)\n" +
                             kUsage);
        }
        return batch::runMainJobCommand({arguments.begin() + 1, arguments.end()},
                                        {"mpirun … calligraphy-mpi run", mpi::runMainJobOnRanks});
    } catch (const InputError& error) {
        std::cerr << "calligraphy-mpi: error: " << error.what() << "\n";
        return batch::kExitBadInput;
    } catch (const std::exception& error) {
        std::cerr << "calligraphy-mpi: internal error: " << error.what() << "\n";
        return batch::kExitInternalFailure;
    }
}

}  // namespace

int main(int argc, char** argv) {
    int provided = 0;
    // Only each process's main thread calls MPI (rank 0's own tasks run beside it).
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    nn::initialiseBlas();
    int status = 0;
    if (mpi::worldRank() == 0) {
        status = runRankZero({argv + 1, argv + argc});
        for (int rank = 1; rank < mpi::worldSize(); ++rank) {
            mpi::send(rank, mpi::kTagQuit, "");
        }
    } else {
        const batch::StopOnSignals handlers;
        try {
            status = mpi::runWorkerRank(batch::stopRequestedBySignal());
        } catch (const std::exception& error) {
            std::cerr << "calligraphy-mpi: rank " << mpi::worldRank() << ": " << error.what()
                      << "\n";
            MPI_Abort(MPI_COMM_WORLD, batch::kExitInternalFailure);
        }
    }
    MPI_Finalize();
    return status;
}
