// SPDX-License-Identifier: Apache-2.0
#include "pipeline/main_job_tasks.h"

#include <algorithm>

#include "characters/refined_character.h"
#include "characters/stroke_types.h"
#include "core/byte_stream.h"
#include "core/errors.h"
#include "core/run_folder_layout.h"
#include "evaluation/model_file.h"
#include "learning/learned_model.h"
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
constexpr double kSecondsPerRefinementEvaluation = 7.8e-5;  // at 128 pixels a side
constexpr double kSecondsPerRenderedPixel = 6.4e-7;

// Few enough that the benchmark set's 200 make work for many ranks, enough that a task's
// start-up (the dataset, the models) stays small beside its search.
constexpr std::uint32_t kCharactersPerRefinementTask = 4;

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

// Bundle paths "cache/X", "run/X" and "renders/X" under their folders.
struct TaskFolders {
    fs::path cache, run, renders;
};

void placeFiles(const FileBundle& files, const TaskFolders& folders, const std::string& last = "") {
    FileBundle cache, run, renders;
    for (const BundledFile& file : files) {
        if (file.path.rfind("cache/", 0) == 0) {
            cache.push_back({file.path.substr(6), file.bytes});
        } else if (file.path.rfind("run/", 0) == 0) {
            run.push_back({file.path.substr(4), file.bytes});
        } else if (file.path.rfind("renders/", 0) == 0) {
            renders.push_back({file.path.substr(8), file.bytes});
        } else {
            throw InputError("a task's file \"" + file.path +
                             "\" is under none of cache/, run/ and renders/; nothing was written");
        }
    }
    writeBundle(cache, folders.cache);
    writeBundle(renders, folders.renders);
    writeBundle(run, folders.run, last);
}

TaskFolders foldersOf(const MainJobTaskPlan& plan) {
    return {plan.cacheFolder, plan.runFolder, plan.rendersFolder};
}

bool hasTheNineClasses(const RunConfig& config) {
    for (const StrokeClassInfo& info : strokeClassTable()) {
        if (std::find(config.classes.begin(), config.classes.end(), info.stroke) ==
            config.classes.end()) {
            return false;
        }
    }
    return true;
}

// The texts of the characters step that refine, and so are split into refinement tasks.
std::vector<CharacterText> refinedTexts(const RunConfig& config) {
    if (!config.characters.enabled || !hasTheNineClasses(config)) {
        return {};
    }
    std::vector<CharacterText> texts = {CharacterText::ShowcaseRefined};
    if (config.characters.refine) {
        texts.push_back(CharacterText::Benchmark);
    }
    return texts;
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
                   config.learning.population * config.learning.islands * config.learning.samples;
        case MainJobTaskKind::Render:
            return kSecondsPerRenderedPixel * config.render.width * config.render.height;
        case MainJobTaskKind::Refinement: {
            const TextJob text = characterTextJob(job, task.text);
            std::size_t strokes = 0;
            for (std::uint32_t i = task.first; i < task.first + task.count; ++i) {
                strokes += job.dataset->characters().at(text.characters.at(i)).strokes.size();
            }
            const double side = text.refinement.pixels / 128.0;
            return kSecondsPerRefinementEvaluation * side * side * static_cast<double>(strokes) *
                   text.refinement.population * (text.refinement.generations + 1);
        }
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
        case MainJobTaskKind::Render:
            return "render";
        case MainJobTaskKind::Refinement:
            return "refinement";
    }
    return "?";
}

std::string MainJobTask::name() const {
    const std::string kindName = mainJobTaskKindName(kind);
    switch (kind) {
        case MainJobTaskKind::Classifier:
            return kindName;
        case MainJobTaskKind::Refinement:
            return kindName + " " + characterTextFolder(text) + " " + std::to_string(first + 1) +
                   "-" + std::to_string(first + count);
        default:
            return kindName + " " + strokeClassId(stroke);
    }
}

bool MainJobTask::needs(const MainJobTask& other) const {
    switch (kind) {
        case MainJobTaskKind::Learning:
            return other.kind == MainJobTaskKind::Classifier ||
                   (other.kind == MainJobTaskKind::Evaluator && other.stroke == stroke);
        case MainJobTaskKind::Render:
            return other.kind == MainJobTaskKind::Learning && other.stroke == stroke;
        case MainJobTaskKind::Refinement:
            return other.kind == MainJobTaskKind::Learning;
        default:
            return false;
    }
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
    plan.runFolder = RunFolderLayout(options.out).learnFolders();
    plan.rendersFolder = RunFolderLayout(options.out).renders();
    if (!findCachedStrokeTypeClassifier(plan.cacheFolder, classifierTrainingOptions(config))) {
        plan.tasks.push_back({MainJobTaskKind::Classifier});
    }
    for (const StrokeClass stroke : config.classes) {
        if (!job.cache->find(stroke)) {
            plan.tasks.push_back({MainJobTaskKind::Evaluator, stroke});
        }
        const fs::path folder = learningClassFolder(plan.runFolder, stroke);
        if (!(options.resume && isFinishedLearningFolder(folder))) {
            plan.tasks.push_back({MainJobTaskKind::Learning, stroke});
        }
        if (config.render.enabled) {
            plan.tasks.push_back({MainJobTaskKind::Render, stroke});
        }
    }
    for (const CharacterText text : refinedTexts(config)) {
        const auto characters =
            static_cast<std::uint32_t>(characterTextJob(job, text).characters.size());
        for (std::uint32_t first = 0; first < characters; first += kCharactersPerRefinementTask) {
            MainJobTask task{MainJobTaskKind::Refinement};
            task.text = text;
            task.first = first;
            task.count = std::min(kCharactersPerRefinementTask, characters - first);
            plan.tasks.push_back(task);
        }
    }
    for (MainJobTask& task : plan.tasks) {
        task.expectedSeconds = expectedSeconds(job, task);
    }
    // Longest first along the dependencies: a task's priority is its cost and that of the
    // longest task waiting on it, so an evaluator whose class learns long starts early. (Worked
    // out before sorting: the sort moves the tasks it would look at.)
    std::vector<std::pair<double, MainJobTask>> prioritised;
    for (const MainJobTask& task : plan.tasks) {
        double waiting = 0;
        for (const MainJobTask& other : plan.tasks) {
            if (other.needs(task)) {
                waiting = std::max(waiting, other.expectedSeconds);
            }
        }
        prioritised.emplace_back(task.expectedSeconds + waiting, task);
    }
    std::stable_sort(prioritised.begin(), prioritised.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    for (std::size_t i = 0; i < prioritised.size(); ++i) {
        plan.tasks[i] = prioritised[i].second;
    }
    return plan;
}

FileBundle mainJobTaskInputs(const MainJobTaskPlan& plan, const MainJobTask& task) {
    FileBundle inputs;
    const auto addModel = [&](StrokeClass stroke) {
        const std::string name =
            fs::relative(learnedModelPath(plan.runFolder, stroke), plan.runFolder).generic_string();
        if (fs::exists(plan.runFolder / name)) {
            bundleFile(inputs, plan.runFolder, name);
            inputs.back().path = "run/" + name;
        }
    };
    if (task.kind == MainJobTaskKind::Render) {
        addModel(task.stroke);
    }
    if (task.kind == MainJobTaskKind::Refinement) {
        for (const StrokeClassInfo& info : strokeTypeTable()) {
            addModel(info.stroke);
        }
    }
    if (task.kind != MainJobTaskKind::Learning) {
        return inputs;
    }
    const std::string names[] = {
        fs::relative(evaluatorPath(plan.cacheFolder, task.stroke), plan.cacheFolder)
            .generic_string(),
        fs::relative(evaluatorCacheKeyFile(plan.cacheFolder), plan.cacheFolder).generic_string(),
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
        const RunFolderLayout layout(options.out);
        const fs::path runFolder = layout.learnFolders();
        const std::string classFolder =
            fs::relative(learningClassFolder(runFolder, task.stroke), options.out).generic_string();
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
        placeFiles(inputs, {job.cache->folder(), runFolder, layout.renders()});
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
                    for (const fs::path& file : {job.cache->modelPath(task.stroke),
                                                 evaluatorCacheKeyFile(job.cache->folder())}) {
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
                LearningTimings timings(layout.timings());
                timings.load();
                result.learningSeconds = timings.get(strokeClassId(task.stroke));
                if (!completed) {
                    return result;  // stopped: the files are its checkpoint
                }
                break;
            }
            case MainJobTaskKind::Render: {
                renderClassesStep(job);
                if (!job.results.renderNote.empty()) {
                    result.failure = job.results.renderNote;
                    return result;
                }
                if (failure.empty()) {
                    result.files = bundleFolder(
                        options.out, fs::relative(layout.renders(), options.out).generic_string());
                }
                break;
            }
            case MainJobTaskKind::Refinement:
                result.refinedCharacters = encodeRefinedCharacters(refineTextCharacters(
                    *job.dataset, characterTextJob(job, task.text), task.first, task.count));
                break;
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
    placeFiles(files, foldersOf(plan));
}

void placeMainJobTaskResult(const MainJobTaskPlan& plan, const MainJobOptions& options,
                            const MainJobTask& task, const MainJobTaskResult& result) {
    // quality.json marks a finished class folder: it lands after everything it vouches for.
    placeFiles(result.files, foldersOf(plan), LearnFolderLayout({}).quality().string());
    if (task.kind == MainJobTaskKind::Learning && result.learningSeconds > 0) {
        LearningTimings timings(RunFolderLayout(options.out).timings());
        timings.load();
        timings.add(strokeClassId(task.stroke), result.learningSeconds);
    }
}

std::string encodeMainJobTask(const MainJobTask& task) {
    ByteWriter out;
    out.u32(kTaskMagic);
    out.u8(static_cast<std::uint8_t>(task.kind));
    out.varint(static_cast<std::uint64_t>(task.stroke));
    out.u8(static_cast<std::uint8_t>(task.text));
    out.varint(task.first);
    out.varint(task.count);
    out.f64(task.expectedSeconds);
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
    if (kind > static_cast<std::uint8_t>(MainJobTaskKind::Refinement)) {
        throw InputError("a task message names the unknown kind " + std::to_string(kind));
    }
    task.kind = static_cast<MainJobTaskKind>(kind);
    task.stroke = static_cast<StrokeClass>(
        in.bounded(static_cast<std::uint64_t>(kStrokeTypeCount - 1), "stroke type"));
    const std::uint8_t text = in.u8();
    if (text > static_cast<std::uint8_t>(CharacterText::Benchmark)) {
        throw InputError("a task message names the unknown character text " + std::to_string(text));
    }
    task.text = static_cast<CharacterText>(text);
    task.first = static_cast<std::uint32_t>(in.bounded(UINT32_MAX, "first character"));
    task.count = static_cast<std::uint32_t>(in.bounded(UINT32_MAX, "character count"));
    task.expectedSeconds = in.f64();
    if (in.remaining() != 0) {
        throw InputError("a task message has bytes after its end");
    }
    return task;
}

}  // namespace calligraphy
