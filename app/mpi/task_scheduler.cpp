// SPDX-License-Identifier: Apache-2.0
#include "task_scheduler.h"

#include <chrono>
#include <map>
#include <ostream>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/parallel.h"
#include "learning/learning_run_folder.h"
#include "local_worker.h"
#include "mpi_channel.h"
#include "pipeline/main_job_tasks.h"
#include "pipeline/progress_reporter.h"
#include "task_messages.h"
#include "task_worker.h"

namespace calligraphy::mpi {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fixed(double value, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

struct RunningTask {
    MainJobTask task;
    Clock::time_point start;
    int generation = 0;
};

class Scheduler {
  public:
    Scheduler(const RunConfig& config, const MainJobOptions& options, std::ostream& out)
        : config_(config),
          options_(options),
          configJson_(runConfigJson(config)),
          plan_(planMainJobTasks(config, options)),
          progress_(out),
          local_(prepareScratchFolder()),
          ranks_(worldSize()),
          names_(static_cast<std::size_t>(ranks_)) {
        pending_ = plan_.tasks;
        for (int rank = 0; rank < ranks_; ++rank) {
            names_[static_cast<std::size_t>(rank)] = "rank " + std::to_string(rank);
        }
        for (const MainJobTask& task : pending_) {
            totalUnits_ += task.expectedSeconds;
        }
    }

    /// The classes whose evaluator a rank trained.
    const std::vector<StrokeClass>& trainedEvaluators() const { return trainedEvaluators_; }
    /// The classes whose render a rank made.
    const std::vector<StrokeClass>& madeRenders() const { return madeRenders_; }
    /// Per text, the characters the ranks refined.
    const std::map<CharacterText, RefinedCharacters>& refinedCharacters() const { return refined_; }

    /// Runs every task; false when stopped.
    bool run() {
        progress_.beginStep(1, 2, "tasks",
                            std::to_string(pending_.size()) + " on " + std::to_string(ranks_) +
                                " rank" + (ranks_ == 1 ? "" : "s"),
                            totalUnits_);
        bool stopping = false;
        for (;;) {
            if (!stopping && options_.stop != nullptr && options_.stop->load()) {
                stopping = true;
                beginStopping();
            }
            if (!stopping) {
                assignReadyTasks();
            }
            if (running_.empty() && (stopping || pending_.empty())) {
                break;
            }
            if (!handleArrivals()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            }
        }
        writeTaskLog();
        return !stopping;
    }

  private:
    bool idle(int rank) const { return running_.count(rank) == 0; }

    bool ready(const MainJobTask& task) const {
        for (const MainJobTask& other : pending_) {
            if (task.needs(other)) {
                return false;
            }
        }
        for (const auto& [rank, running] : running_) {
            if (task.needs(running.task)) {
                return false;
            }
        }
        return true;
    }

    void assignReadyTasks() {
        // The other ranks first: rank 0 also schedules, so it takes a task last.
        for (int step = 1; step <= ranks_; ++step) {
            const int rank = step % ranks_;
            if (!idle(rank)) {
                continue;
            }
            for (auto it = pending_.begin(); it != pending_.end(); ++it) {
                if (ready(*it)) {
                    start(rank, *it);
                    pending_.erase(it);
                    break;
                }
            }
        }
    }

    void start(int rank, const MainJobTask& task) {
        FileBundle inputs = mainJobTaskInputs(plan_, task);
        int resumedAt = 0;
        if (task.kind == MainJobTaskKind::Learning) {
            if (const auto saved =
                    readLearningCheckpoint(learningClassFolder(plan_.runFolder, task.stroke))) {
                resumedAt = saved->population.generation;
            }
        }
        running_[rank] = {task, Clock::now(), resumedAt};
        progress_.note(
            names_[static_cast<std::size_t>(rank)] + ": " + task.name() +
            (resumedAt > 0 ? " (from generation " + std::to_string(resumedAt) + ")" : ""));
        if (rank == 0) {
            local_.start(config_, task, std::move(inputs));
        } else {
            send(rank, kTagTask, encodeTaskOrder({configJson_, task, std::move(inputs)}));
        }
    }

    void beginStopping() {
        std::string line =
            "stopping (interrupted, or mpirun is ending the job because a rank died):";
        for (const auto& [rank, running] : running_) {
            line += " " + names_[static_cast<std::size_t>(rank)] + " was running " +
                    running.task.name() + ";";
            if (rank == 0) {
                local_.stop();
            } else {
                send(rank, kTagStop, "");
            }
        }
        progress_.note(line + " finished tasks are kept, --resume reruns the rest");
    }

    // Every message and local event that has arrived; false when there was none.
    bool handleArrivals() {
        bool any = false;
        while (const std::optional<Message> message = poll()) {
            any = true;
            handleMessage(*message);
        }
        while (std::optional<LocalWorker::Event> event = local_.poll()) {
            any = true;
            switch (event->kind) {
                case LocalWorker::Event::Generation:
                    onGeneration(0, event->line);
                    break;
                case LocalWorker::Event::Checkpoint:
                    placeMainJobTaskFiles(plan_, event->files);
                    break;
                case LocalWorker::Event::Done:
                    onDone(0, event->result);
                    break;
            }
        }
        return any;
    }

    void handleMessage(const Message& message) {
        const std::string from = "rank " + std::to_string(message.source);
        switch (message.tag) {
            case kTagHello:
                names_[static_cast<std::size_t>(message.source)] =
                    from + " (pid " + message.bytes.substr(0, message.bytes.find(' ')) + " on " +
                    message.bytes.substr(message.bytes.find(' ') + 1) + ")";
                break;
            case kTagProgress:
                onGeneration(message.source, decodeGeneration(message.bytes));
                break;
            case kTagCheckpoint:
                placeMainJobTaskFiles(plan_, decodeBundle(message.bytes, from + "'s checkpoint"));
                break;
            case kTagDone:
                onDone(message.source, decodeTaskResult(message.bytes));
                break;
            default:
                break;
        }
    }

    double unitsDone() const {
        double done = finishedUnits_;
        for (const auto& [rank, running] : running_) {
            if (running.task.kind == MainJobTaskKind::Learning) {
                done += running.task.expectedSeconds * running.generation /
                        std::max(1, config_.learning.generations);
            }
        }
        return done;
    }

    void onGeneration(int rank, const DeLogLine& line) {
        RunningTask& running = running_.at(rank);
        running.generation = line.generation;
        progress_.update(unitsDone(), names_[static_cast<std::size_t>(rank)] + ": " +
                                          running.task.name() + " generation " +
                                          std::to_string(line.generation) + "/" +
                                          std::to_string(config_.learning.generations) + ": best " +
                                          fixed(line.best, 4));
        ++generations_;
        if (options_.onGeneration) {
            options_.onGeneration(generations_);
        }
    }

    void onDone(int rank, const MainJobTaskResult& result) {
        const RunningTask running = running_.at(rank);
        running_.erase(rank);
        const std::string who = names_[static_cast<std::size_t>(rank)] + ": " + running.task.name();
        placeMainJobTaskResult(plan_, options_, running.task, result);
        const double seconds = secondsSince(running.start);
        if (result.finished) {
            keepResult(running.task, result, who);
            finishedUnits_ += running.task.expectedSeconds;
            log_.push_back({{"task", running.task.name()},
                            {"kind", mainJobTaskKindName(running.task.kind)},
                            {"rank", rank},
                            {"seconds", seconds},
                            {"expected_seconds", running.task.expectedSeconds}});
            progress_.note(who + " finished in " + ProgressReporter::formatDuration(seconds));
        } else if (!result.failure.empty()) {
            progress_.note(who + " failed (" + result.failure +
                           "); the job's own step runs it again and reports it");
            dropTasksNeeding(running.task);
        } else {
            progress_.note(who + " stopped" +
                           (running.task.kind == MainJobTaskKind::Learning
                                ? " after generation " + std::to_string(running.generation) +
                                      " with a checkpoint"
                                : ""));
        }
    }

    // What the job's own steps take from a finished task beyond its files.
    void keepResult(const MainJobTask& task, const MainJobTaskResult& result,
                    const std::string& who) {
        switch (task.kind) {
            case MainJobTaskKind::Evaluator:
                trainedEvaluators_.push_back(task.stroke);
                break;
            case MainJobTaskKind::Render:
                madeRenders_.push_back(task.stroke);
                break;
            case MainJobTaskKind::Refinement:
                for (auto& [character, refined] :
                     decodeRefinedCharacters(result.refinedCharacters, who + "'s refinement")) {
                    refined_[task.text][character] = std::move(refined);
                }
                break;
            default:
                break;
        }
    }

    void dropTasksNeeding(const MainJobTask& failed) {
        for (auto it = pending_.begin(); it != pending_.end();) {
            it = it->needs(failed) ? pending_.erase(it) : it + 1;
        }
    }

    void writeTaskLog() const {
        if (log_.empty()) {
            return;
        }
        nlohmann::ordered_json json;
        json["ranks"] = ranks_;
        json["threads_on_rank_0"] = workerThreadCount();
        json["task_phase_seconds"] = secondsSince(started_);
        json["tasks"] = log_;
        writeFileAtomically(options_.out / "tasks.json", json.dump(2) + "\n");
    }

    const RunConfig& config_;
    const MainJobOptions& options_;
    std::string configJson_;
    MainJobTaskPlan plan_;
    ProgressReporter progress_;
    LocalWorker local_;
    int ranks_;
    std::vector<std::string> names_;
    std::vector<MainJobTask> pending_;
    std::map<int, RunningTask> running_;
    std::vector<nlohmann::ordered_json> log_;
    std::vector<StrokeClass> trainedEvaluators_, madeRenders_;
    std::map<CharacterText, RefinedCharacters> refined_;
    Clock::time_point started_ = Clock::now();
    double totalUnits_ = 0, finishedUnits_ = 0;
    int generations_ = 0;
};

}  // namespace

MainJobResult runMainJobOnRanks(const RunConfig& config, const MainJobOptions& options) {
    prepareMainJobFolder(config, options);
    MainJobOptions rest = options;
    {
        Scheduler scheduler(config, options,
                            options.progress != nullptr ? *options.progress : discardedOutput());
        if (!scheduler.run()) {
            return {};  // Interrupted
        }
        rest.evaluatorsTrainedElsewhere = scheduler.trainedEvaluators();
        rest.rendersMadeElsewhere = scheduler.madeRenders();
        rest.charactersRefinedElsewhere = scheduler.refinedCharacters();
    }
    rest.resume = true;  // the tasks' results are in DIR: the job keeps them
    rest.onGeneration = nullptr;
    return runMainJob(config, rest);
}

}  // namespace calligraphy::mpi
