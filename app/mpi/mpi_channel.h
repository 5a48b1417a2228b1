// SPDX-License-Identifier: Apache-2.0
#pragma once

// calligraphy-mpi's messages between rank 0 (the scheduler, which alone touches the run
// folder) and the other ranks (which run tasks in scratch folders of their own). Every payload
// is bytes of the engine's own encodings (core/byte_stream.h); MPI only carries them.

#include <optional>
#include <string>

namespace calligraphy::mpi {

enum Tag : int {
    kTagHello = 1,       ///< rank → 0 at start: "pid host"
    kTagTask = 2,        ///< 0 → rank: configuration, task, input files
    kTagProgress = 3,    ///< rank → 0: a learning generation (number, best, mean)
    kTagCheckpoint = 4,  ///< rank → 0: the class folder after a checkpoint
    kTagDone = 5,        ///< rank → 0: the task's result and files
    kTagStop = 6,        ///< 0 → rank: stop the task at the next boundary (Ctrl-C)
    kTagQuit = 7,        ///< 0 → rank: no more tasks
};

struct Message {
    int source = 0;
    int tag = 0;
    std::string bytes;
};

int worldRank();
int worldSize();

/// Sends and waits until the buffer may be reused.
void send(int destination, Tag tag, const std::string& bytes);
/// The next message from `source` (any rank with std::nullopt) with `tag` (any with 0), if one
/// has arrived; never waits for one.
std::optional<Message> poll(std::optional<int> source = std::nullopt, int tag = 0);
/// Waits for the next message from `source`.
Message receive(int source);

}  // namespace calligraphy::mpi
