#include "session/project_file.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <filesystem>
#include <string>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "evaluation/model_file.h"
#include "learning/learn_checkpoint.h"

namespace calligraphy::ui {

namespace {

const QString kFormat = QStringLiteral("calligraphy-studio-project");
constexpr int kVersion = 1;

QString classId(StrokeClass stroke) {
    const std::string_view id = strokeClassInfo(stroke).id;
    return QString::fromUtf8(id.data(), static_cast<int>(id.size()));
}

std::filesystem::path pathOf(const QString& folder, const QString& relative) {
    return std::filesystem::path(QDir(folder).filePath(relative).toStdString());
}

QJsonObject learnSettingsJson(const LearnSettings& settings) {
    return {
        {QStringLiteral("class"), classId(settings.stroke)},
        {QStringLiteral("generations"), settings.generations},
        {QStringLiteral("population"), settings.populationSize},
        {QStringLiteral("samples"), settings.samples},
        {QStringLiteral("points"), settings.points},
        {QStringLiteral("F"), settings.F},
        {QStringLiteral("Cr"), settings.Cr},
        // JSON numbers are doubles: a 64-bit seed travels as text.
        {QStringLiteral("seed"), QString::number(settings.seed)},
        {QStringLiteral("order"), QString::fromLatin1(pointOrderName(settings.order))},
        {QStringLiteral("writer"), QString::fromLatin1(writerKindName(settings.writer))},
    };
}

StrokeClass classFrom(const QJsonValue& value, const std::string& where) {
    const auto stroke = strokeClassFromId(value.toString().toStdString());
    if (!stroke) {
        throw InputError(where + ": unknown stroke class \"" + value.toString().toStdString() +
                         "\"");
    }
    return *stroke;
}

LearnSettings learnSettingsFrom(const QJsonObject& json, const std::string& where) {
    LearnSettings settings;
    settings.fitness = FitnessKind::Paper;  // the studio's (evolution_panel.cpp)
    settings.stroke = classFrom(json.value(QStringLiteral("class")), where);
    settings.generations = json.value(QStringLiteral("generations")).toInt(settings.generations);
    settings.populationSize =
        json.value(QStringLiteral("population")).toInt(settings.populationSize);
    settings.samples = json.value(QStringLiteral("samples")).toInt(settings.samples);
    settings.points = json.value(QStringLiteral("points")).toInt(settings.points);
    settings.F = json.value(QStringLiteral("F")).toDouble(settings.F);
    settings.Cr = json.value(QStringLiteral("Cr")).toDouble(settings.Cr);
    bool ok = false;
    settings.seed = json.value(QStringLiteral("seed")).toString().toULongLong(&ok);
    if (!ok) {
        throw InputError(where + ": \"seed\" is not a whole number");
    }
    settings.order =
        pointOrderFromName(json.value(QStringLiteral("order")).toString().toStdString());
    settings.writer =
        writerKindFromName(json.value(QStringLiteral("writer")).toString().toStdString());
    checkLearnSettings(settings);
    return settings;
}

}  // namespace

void writeProject(const QString& folder, const ProjectContents& contents) {
    if (!QDir().mkpath(QDir(folder).filePath(QStringLiteral("models"))) ||
        !QDir().mkpath(QDir(folder).filePath(QStringLiteral("runs")))) {
        throw InputError("project " + folder.toStdString() + ": cannot create the folder");
    }
    QJsonArray evaluators;
    for (const auto& [stroke, file] : contents.evaluators) {
        const QString relative = QStringLiteral("models/%1.cae").arg(classId(stroke));
        writeFileAtomically(pathOf(folder, relative), *file);
        evaluators.append(QJsonObject{{QStringLiteral("class"), classId(stroke)},
                                      {QStringLiteral("file"), relative}});
    }
    QJsonArray runs;
    for (std::size_t i = 0; i < contents.runs.size(); ++i) {
        const LearnState& state = contents.runs[i];
        const QString relative = QStringLiteral("runs/%1-%2.checkpoint")
                                     .arg(i + 1, 2, 10, QLatin1Char('0'))
                                     .arg(classId(state.settings.stroke));
        writeFileAtomically(pathOf(folder, relative), encodeCheckpoint(state));
        runs.append(QJsonObject{{QStringLiteral("class"), classId(state.settings.stroke)},
                                {QStringLiteral("file"), relative}});
    }
    const TrainingOptions& training = contents.trainingOptions;
    const QJsonObject project{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), kVersion},
        {QStringLiteral("dataset"), QStringLiteral("embedded")},
        {QStringLiteral("learn"), learnSettingsJson(contents.learnSettings)},
        {QStringLiteral("training"),
         QJsonObject{{QStringLiteral("maxEpochs"), training.maxEpochs},
                     {QStringLiteral("patience"), training.patience},
                     {QStringLiteral("seed"), QString::number(training.seed)}}},
        {QStringLiteral("evaluators"), evaluators},
        {QStringLiteral("runs"), runs},
    };
    writeFileAtomically(pathOf(folder, QStringLiteral("project.json")),
                        QJsonDocument(project).toJson().toStdString());
}

ProjectContents readProject(const QString& folder) {
    const std::filesystem::path projectPath = pathOf(folder, QStringLiteral("project.json"));
    const std::string where = projectPath.string();
    if (!std::filesystem::exists(projectPath)) {
        throw InputError(where + ": no such file (not a studio project folder)");
    }
    const std::vector<std::uint8_t> bytes = readFileBytes(projectPath);
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(
        QByteArray(reinterpret_cast<const char*>(bytes.data()), static_cast<int>(bytes.size())),
        &error);
    if (document.isNull() || !document.isObject()) {
        throw InputError(where + ": not JSON (" + error.errorString().toStdString() + ")");
    }
    const QJsonObject project = document.object();
    if (project.value(QStringLiteral("format")).toString() != kFormat) {
        throw InputError(where + ": not a calligraphy studio project");
    }
    if (project.value(QStringLiteral("version")).toInt() != kVersion) {
        throw InputError(where + ": project version " +
                         std::to_string(project.value(QStringLiteral("version")).toInt()) +
                         " is not the supported version 1");
    }
    ProjectContents contents;
    contents.learnSettings =
        learnSettingsFrom(project.value(QStringLiteral("learn")).toObject(), where + " \"learn\"");
    const QJsonObject training = project.value(QStringLiteral("training")).toObject();
    contents.trainingOptions.maxEpochs =
        training.value(QStringLiteral("maxEpochs")).toInt(contents.trainingOptions.maxEpochs);
    contents.trainingOptions.patience =
        training.value(QStringLiteral("patience")).toInt(contents.trainingOptions.patience);
    contents.trainingOptions.seed = training.value(QStringLiteral("seed")).toString().toULongLong();
    for (const QJsonValue& entry : project.value(QStringLiteral("evaluators")).toArray()) {
        const QJsonObject object = entry.toObject();
        const StrokeClass stroke = classFrom(object.value(QStringLiteral("class")), where);
        const std::filesystem::path file =
            pathOf(folder, object.value(QStringLiteral("file")).toString());
        auto model = std::make_shared<const std::vector<std::uint8_t>>(readFileBytes(file));
        const StrokeEvaluator evaluator = decodeEvaluator(*model, file.string());  // validates
        if (evaluator.strokeClass() != stroke) {
            throw InputError(file.string() + ": holds the evaluator of another class");
        }
        contents.evaluators[stroke] = std::move(model);
    }
    for (const QJsonValue& entry : project.value(QStringLiteral("runs")).toArray()) {
        const std::filesystem::path file =
            pathOf(folder, entry.toObject().value(QStringLiteral("file")).toString());
        contents.runs.push_back(decodeCheckpoint(readFileBytes(file), file.string()));
    }
    return contents;
}

}  // namespace calligraphy::ui
