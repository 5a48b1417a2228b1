// SPDX-License-Identifier: Apache-2.0
#include "mpi_channel.h"

#include <limits>
#include <stdexcept>

#include <mpi.h>

namespace calligraphy::mpi {

namespace {

void check(int status, const char* what) {
    if (status != MPI_SUCCESS) {
        throw std::runtime_error(std::string("MPI ") + what + " failed");
    }
}

Message take(const MPI_Status& status) {
    int count = 0;
    check(MPI_Get_count(&status, MPI_BYTE, &count), "Get_count");
    Message message;
    message.source = status.MPI_SOURCE;
    message.tag = status.MPI_TAG;
    message.bytes.resize(static_cast<std::size_t>(count));
    check(MPI_Recv(message.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG,
                   MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "Recv");
    return message;
}

}  // namespace

int worldRank() {
    int rank = 0;
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "Comm_rank");
    return rank;
}

int worldSize() {
    int size = 0;
    check(MPI_Comm_size(MPI_COMM_WORLD, &size), "Comm_size");
    return size;
}

void send(int destination, Tag tag, const std::string& bytes) {
    // A message's count is an int: a run's files (galleries, checkpoints) stay far below 2 GiB.
    if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
        throw std::runtime_error("a message of " + std::to_string(bytes.size()) +
                                 " bytes is too large for one MPI send");
    }
    check(MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
                   MPI_COMM_WORLD),
          "Send");
}

std::optional<Message> poll(std::optional<int> source, int tag) {
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(source ? *source : MPI_ANY_SOURCE, tag == 0 ? MPI_ANY_TAG : tag,
                     MPI_COMM_WORLD, &arrived, &status),
          "Iprobe");
    if (!arrived) {
        return std::nullopt;
    }
    return take(status);
}

Message receive(int source) {
    MPI_Status status;
    check(MPI_Probe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "Probe");
    return take(status);
}

}  // namespace calligraphy::mpi
