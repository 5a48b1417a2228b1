#include "pipeline/main_job_tasks.h"

#include <algorithm>
#include <cstring>

#include "core/byte_stream.h"
#include "core/errors.h"
#include "evaluation/model_file.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_type_cache.h"
#include "pipeline/learning_timings.h"
#include "pipeline/main_job_steps.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// Rough costs on one core of this project's 2-core reference machine, measured on the quick
// preset's tasks (tasks.json of an MPI run): they only order the tasks and scale the ETA.
constexpr double kSecondsPerTrainingImageEpoch = 1.2e-3;
constexpr double kSecondsPerWrittenStroke = 2.6e-4;
constexpr double kSecondsPerClassifierImageEpoch = 1.0e-3;

constexpr std::uint32_t kTaskMagic = 0x4b544a4d;  // "MJTK"

// A job over a copy of the configuration reduced to one class, silent.
struct SingleClassJob {
    SingleClassJob(const RunConfig& full, StrokeClass stroke, const MainJobOptions& o)
        : config(full), options(o), progress(discardedOutput()), job(config, options, progress) {
        config.classes = {stroke};
        job.results.config = config;
        job.results.classes.emplace_back();
        job.results.classes.back().stroke = stroke;
    }
    RunConfig config;
    MainJobOptions options;
    ProgressReporter progress;
    MainJobContext job;
};

// Bundle paths "cache/X" and "run/X" under their folders.
void placeFiles(const FileBundle& files, const fs::path& cacheFolder, const fs::path& runFolder,
                const std::string& last = "") {
    FileBundle cache, run;
    for (const BundledFile& file : files) {
        if (file.path.rfind("cache/", 0) == 0) {
            cache.push_back({file.path.substr(6), file.bytes});
        } else if (file.path.rfind("run/", 0) == 0) {
            run.push_back({file.path.substr(4), file.bytes});
        } else {
            throw InputError("a task's file \"" + file.path +
                             "\" is neither under cache/ nor run/; nothing was written");
        }
    }
    writeBundle(cache, cacheFolder);
    writeBundle(run, runFolder, last);
}

FileBundle prefixed(FileBundle files, const std::string& prefix) {
    for (BundledFile& file : files) {
        file.path = prefix + file.path;
    }
    return files;
}

std::string relativeToCache(const MainJobContext& job, const fs::path& path) {
    return "cache/" + fs::relative(path, job.cache->folder()).generic_string();
}

double expectedSeconds(const MainJobContext& job, const MainJobTask& task) {
    const RunConfig& config = job.config;
    switch (task.kind) {
        case MainJobTaskKind::Classifier:
            return kSecondsPerClassifierImageEpoch * config.classifier.epochs *
                   (static_cast<double>(config.classifier.perType) * kStrokeTypeCount +
                    config.classifier.fakes);
        case MainJobTaskKind::Evaluator:
            return kSecondsPerTrainingImageEpoch * config.evaluator.epochs *
                   static_cast<double>(selectClassSamples(*job.dataset, task.stroke).train.size());
        case MainJobTaskKind::Learning:
            return kSecondsPerWrittenStroke * config.learning.generations *
                   config.learning.population * config.learning.samples;
    }
    return 0;
}

}  // namespace

const char* mainJobTaskKindName(MainJobTaskKind kind) {
    switch (kind) {
        case MainJobTaskKind::Classifier:
            return "classifier";
        case MainJobTaskKind::Evaluator:
            return "evaluator";
        case MainJobTaskKind::Learning:
            return "learning";
    }
    return "?";
}

std::string MainJobTask::name() const {
    return kind == MainJobTaskKind::Classifier
               ? std::string(mainJobTaskKindName(kind))
               : std::string(mainJobTaskKindName(kind)) + " " + strokeClassId(stroke);
}

bool MainJobTask::needs(const MainJobTask& other) const {
    return kind == MainJobTaskKind::Learning &&
           (other.kind == MainJobTaskKind::Classifier ||
            (other.kind == MainJobTaskKind::Evaluator && other.stroke == stroke));
}

MainJobTaskPlan planMainJobTasks(const RunConfig& config, const MainJobOptions& options) {
    MainJobOptions quiet = options;
    quiet.progress = nullptr;
    ProgressReporter progress(discardedOutput());
    MainJobContext job(config, quiet, progress);
    job.results.config = config;
    loadDatasetStep(job);
    openEvaluatorCache(job);
    MainJobTaskPlan plan;
    plan.cacheFolder = job.cache->folder();
    plan.runFolder = options.out / "run";
    if (!findCachedStrokeTypeClassifier(plan.cacheFolder, classifierTrainingOptions(config))) {
        plan.tasks.push_back({MainJobTaskKind::Classifier, StrokeClass::Heng, 0});
    }
    for (const StrokeClass stroke : config.classes) {
        if (!job.cache->find(stroke)) {
            plan.tasks.push_back({MainJobTaskKind::Evaluator, stroke, 0});
        }
        const fs::path folder = learningClassFolder(plan.runFolder, stroke);
        if (!(options.resume && isFinishedLearningFolder(folder))) {
            plan.tasks.push_back({MainJobTaskKind::Learning, stroke, 0});
        }
    }
    for (MainJobTask& task : plan.tasks) {
        task.expectedSeconds = expectedSeconds(job, task);
    }
    // Longest first along the dependencies: a task's priority is its cost and that of the
    // longest task waiting on it, so an evaluator whose class learns long starts early.
    const auto priority = [&plan](const MainJobTask& task) {
        double waiting = 0;
        for (const MainJobTask& other : plan.tasks) {
            if (other.needs(task)) {
                waiting = std::max(waiting, other.expectedSeconds);
            }
        }
        return task.expectedSeconds + waiting;
    };
    std::stable_sort(
        plan.tasks.begin(), plan.tasks.end(),
        [&](const MainJobTask& a, const MainJobTask& b) { return priority(a) > priority(b); });
    return plan;
}

FileBundle mainJobTaskInputs(const MainJobTaskPlan& plan, const MainJobTask& task) {
    FileBundle inputs;
    if (task.kind != MainJobTaskKind::Learning) {
        return inputs;
    }
    const std::string names[] = {
        fs::relative(evaluatorPath(plan.cacheFolder, task.stroke), plan.cacheFolder)
            .generic_string(),
        "key.txt",
        fs::relative(strokeTypeClassifierPath(plan.cacheFolder), plan.cacheFolder).generic_string(),
        "stroke-types.key"};
    for (const std::string& name : names) {
        if (fs::exists(plan.cacheFolder / name)) {
            bundleFile(inputs, plan.cacheFolder, name);
            inputs.back().path = "cache/" + name;
        }
    }
    const std::string classFolder =
        fs::relative(learningClassFolder(plan.runFolder, task.stroke), plan.runFolder)
            .generic_string();
    for (BundledFile& file : prefixed(bundleFolder(plan.runFolder, classFolder), "run/")) {
        inputs.push_back(std::move(file));
    }
    return inputs;
}

MainJobTaskResult runMainJobTask(const RunConfig& config, const MainJobTask& task,
                                 const fs::path& scratch, const FileBundle& inputs,
                                 const MainJobTaskHooks& hooks) {
    MainJobTaskResult result;
    try {
        fs::remove_all(scratch);
        MainJobOptions options;
        options.out = scratch / "out";
        options.cache = scratch / "cache";
        options.resume = true;  // a class folder among the inputs is continued, not replaced
        options.stop = hooks.stop;
        const fs::path runFolder = options.out / "run";
        const std::string classFolder =
            "run/" +
            fs::relative(learningClassFolder(runFolder, task.stroke), runFolder).generic_string();
        const int every = std::max(1, config.learning.checkpointEvery);
        options.onLearningGeneration = [&](StrokeClass, const DeLogLine& line) {
            if (hooks.onGeneration) {
                hooks.onGeneration(line);
            }
            if (hooks.onCheckpoint && line.generation % every == 0 &&
                line.generation < config.learning.generations) {
                hooks.onCheckpoint(bundleFolder(options.out, classFolder));
            }
        };
        fs::create_directories(options.out);
        SingleClassJob single(config, task.stroke, options);
        MainJobContext& job = single.job;
        loadDatasetStep(job);
        openEvaluatorCache(job);
        placeFiles(inputs, job.cache->folder(), runFolder);
        const std::string& failure = job.results.classes.front().failure;
        switch (task.kind) {
            case MainJobTaskKind::Classifier:
                if (!trainClassifierStep(job)) {
                    return result;
                }
                for (const fs::path& file : {strokeTypeClassifierPath(job.cache->folder()),
                                             job.cache->folder() / "stroke-types.key"}) {
                    bundleFile(result.files, job.cache->folder(), file.filename().string());
                    result.files.back().path = relativeToCache(job, file);
                }
                break;
            case MainJobTaskKind::Evaluator:
                if (!trainEvaluatorsStep(job)) {
                    return result;
                }
                if (failure.empty()) {
                    for (const fs::path& file :
                         {job.cache->modelPath(task.stroke), job.cache->folder() / "key.txt"}) {
                        bundleFile(result.files, job.cache->folder(),
                                   fs::relative(file, job.cache->folder()).generic_string());
                        result.files.back().path = relativeToCache(job, file);
                    }
                }
                break;
            case MainJobTaskKind::Learning: {
                if (!trainClassifierStep(job)) {
                    return result;
                }
                const bool completed = learnClassesStep(job);
                result.files = bundleFolder(options.out, classFolder);
                LearningTimings timings(options.out / "timings.json");
                timings.load();
                result.learningSeconds = timings.get(strokeClassId(task.stroke));
                if (!completed) {
                    return result;  // stopped: the files are its checkpoint
                }
                break;
            }
        }
        result.failure = failure;
        result.finished = failure.empty();
    } catch (const std::exception& error) {
        result.failure = error.what();
        result.finished = false;
    }
    return result;
}

void placeMainJobTaskFiles(const MainJobTaskPlan& plan, const FileBundle& files) {
    placeFiles(files, plan.cacheFolder, plan.runFolder);
}

void placeMainJobTaskResult(const MainJobTaskPlan& plan, const MainJobOptions& options,
                            const MainJobTask& task, const MainJobTaskResult& result) {
    // quality.json marks a finished class folder: it lands after everything it vouches for.
    placeFiles(result.files, plan.cacheFolder, plan.runFolder, "quality.json");
    if (task.kind == MainJobTaskKind::Learning && result.learningSeconds > 0) {
        LearningTimings timings(options.out / "timings.json");
        timings.load();
        timings.add(strokeClassId(task.stroke), result.learningSeconds);
    }
}

std::string encodeMainJobTask(const MainJobTask& task) {
    ByteWriter out;
    out.u32(kTaskMagic);
    out.u8(static_cast<std::uint8_t>(task.kind));
    out.varint(static_cast<std::uint64_t>(task.stroke));
    out.raw(&task.expectedSeconds, sizeof task.expectedSeconds);
    const std::vector<std::uint8_t>& bytes = out.bytes();
    return {bytes.begin(), bytes.end()};
}

MainJobTask decodeMainJobTask(const std::string& bytes) {
    ByteReader in(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "a task");
    if (in.u32() != kTaskMagic) {
        throw InputError("a task message does not start with the task magic number");
    }
    MainJobTask task;
    const std::uint8_t kind = in.u8();
    if (kind > static_cast<std::uint8_t>(MainJobTaskKind::Learning)) {
        throw InputError("a task message names the unknown kind " + std::to_string(kind));
    }
    task.kind = static_cast<MainJobTaskKind>(kind);
    task.stroke = static_cast<StrokeClass>(
        in.bounded(static_cast<std::uint64_t>(kStrokeTypeCount - 1), "stroke type"));
    std::memcpy(&task.expectedSeconds, in.take(sizeof task.expectedSeconds),
                sizeof task.expectedSeconds);
    if (in.remaining() != 0) {
        throw InputError("a task message has bytes after its end");
    }
    return task;
}

}  // namespace calligraphy
