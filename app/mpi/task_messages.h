// SPDX-License-Identifier: Apache-2.0
#pragma once

// The payloads of calligraphy-mpi's messages (mpi_channel.h), encoded with the engine's byte
// streams. Each decoder throws InputError for bytes its encoder did not make.

#include <string>

#include "core/file_bundle.h"
#include "learning/differential_evolution.h"
#include "pipeline/main_job_tasks.h"

namespace calligraphy::mpi {

struct TaskOrder {
    std::string configJson;  ///< runConfigJson of the run
    MainJobTask task;
    FileBundle inputs;
};

std::string encodeTaskOrder(const TaskOrder& order);
TaskOrder decodeTaskOrder(const std::string& bytes);

std::string encodeGeneration(const DeLogLine& line);
DeLogLine decodeGeneration(const std::string& bytes);

std::string encodeTaskResult(const MainJobTaskResult& result);
MainJobTaskResult decodeTaskResult(const std::string& bytes);

std::string encodeBundle(const FileBundle& files);
FileBundle decodeBundle(const std::string& bytes, const std::string& source);

}  // namespace calligraphy::mpi
