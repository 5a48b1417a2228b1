// SPDX-License-Identifier: Apache-2.0
// A student's practice (learning/practice_log.h): practice.json printed and read back, its CSV
// export, every refusal naming the place, and a project folder keeping its practice — while a
// project saved before practice was kept still opens, with none.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "learning/practice_log.h"
#include "learning/studio_project.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;
using calligraphy::testing::freshFolder;

namespace {

std::vector<PracticeSession> someSessions() {
    PracticeAttempt first;
    first.character = "永";
    first.stroke = 1;
    first.type = "heng";
    first.problem = "backwards";
    first.readsAs = "heng";
    first.score = 0.8125;
    first.percentile = 42.5;
    first.brushPercentile = 61;
    first.startSeconds = 1.5;
    first.seconds = 0.75;
    first.points = {{100, 600, 0.25, 1.5}, {500, 610, 0.75, 2.25}};
    PracticeAttempt second = first;
    second.accepted = true;
    second.problem = "none";
    second.robotScore = 0.9;
    second.hinted = true;
    second.score.reset();
    PracticeSession session{"Li, \"Ming\"", "2026-12-22T09:30:00+08:00", {first, second}};
    return {session, PracticeSession{"Wang", "2026-12-23T10:00:00+08:00", {}}};
}

}  // namespace

TEST(PracticeLog, ReadsBackWhatItPrints) {
    const std::vector<PracticeSession> sessions = someSessions();
    const std::vector<PracticeSession> back =
        parsePracticeLogJson(practiceLogJson(sessions), "practice.json");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].student, sessions[0].student);
    EXPECT_EQ(back[0].date, sessions[0].date);
    ASSERT_EQ(back[0].attempts.size(), 2u);
    const PracticeAttempt& a = back[0].attempts[0];
    EXPECT_EQ(a.character, "永");
    EXPECT_EQ(a.stroke, 1);
    EXPECT_EQ(a.type, "heng");
    EXPECT_FALSE(a.accepted);
    EXPECT_EQ(a.problem, "backwards");
    EXPECT_EQ(a.score, 0.8125);
    EXPECT_EQ(a.percentile, 42.5);
    EXPECT_EQ(a.brushPercentile, 61);
    EXPECT_FALSE(a.robotScore.has_value());
    ASSERT_EQ(a.points.size(), 2u);
    EXPECT_EQ(a.points[1].pressure, 0.75);
    EXPECT_EQ(a.points[1].time, 2.25);
    EXPECT_FALSE(back[0].attempts[1].score.has_value());
    EXPECT_EQ(back[0].attempts[1].robotScore, 0.9);
    EXPECT_TRUE(back[0].attempts[1].hinted);
    EXPECT_TRUE(back[1].attempts.empty());
}

TEST(PracticeLog, ExportsOneCsvRowPerAttempt) {
    const std::string csv = practiceCsv(someSessions());
    EXPECT_EQ(csv.rfind("student,date,attempt,character,stroke,type,accepted,problem,", 0), 0u);
    EXPECT_TRUE(contains(csv,
                         "\"Li, \"\"Ming\"\"\",2026-12-22T09:30:00+08:00,1,永,2,heng,false,"
                         "backwards,heng,0.8125,42.5,61,,false,1.5,0.75,2\r\n"));
    EXPECT_TRUE(contains(csv, ",2,永,2,heng,true,none,heng,,42.5,61,0.9,true,"));
    std::size_t rows = 0;
    for (std::size_t at = csv.find("\r\n"); at != std::string::npos;
         at = csv.find("\r\n", at + 1)) {
        ++rows;
    }
    EXPECT_EQ(rows, 3u);  // the header and two attempts
}

TEST(PracticeLog, RefusesABadFileNamingThePlace) {
    nlohmann::json good = nlohmann::json::parse(practiceLogJson(someSessions()));
    const auto refusal = [](const nlohmann::json& document) {
        return errorMessage<InputError>(
            [&] { parsePracticeLogJson(document.dump(), "practice.json"); });
    };
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { parsePracticeLogJson("{", "p.json"); }), "p.json"));
    nlohmann::json bad = good;
    bad["format"] = "other";
    EXPECT_TRUE(contains(refusal(bad), "not a practice log"));
    bad = good;
    bad["version"] = 2;
    EXPECT_TRUE(contains(refusal(bad), "version 2"));
    bad = good;
    bad["sessions"][0]["attempts"][0]["stroke"] = 0;
    EXPECT_TRUE(contains(refusal(bad), "session 1 attempt 1: \"stroke\""));
    bad = good;
    bad["sessions"][0]["attempts"][1]["points"][0][2] = 1.5;
    EXPECT_TRUE(contains(refusal(bad), "attempt 2 point 1: pressure"));
    bad = good;
    bad["sessions"][0]["attempts"][0]["points"][0] = {1, 2, 3};
    EXPECT_TRUE(contains(refusal(bad), "[x, y, pressure, time]"));
    bad = good;
    bad["sessions"][0]["attempts"][0]["seconds"] = -1;
    EXPECT_TRUE(contains(refusal(bad), "\"seconds\" must not be negative"));
    bad = good;
    bad["sessions"][0].erase("student");
    EXPECT_TRUE(contains(refusal(bad), "session 1: missing \"student\""));
    bad = good;
    bad["sessions"][0]["attempts"][0]["score"] = "high";
    EXPECT_TRUE(contains(refusal(bad), "\"score\" must be a finite number"));
}

TEST(PracticeLog, AProjectKeepsItsPracticeAndAnOlderProjectHasNone) {
    const auto folder = freshFolder("practice_log_test");
    StudioProject project;
    project.practice = someSessions();
    writeStudioProject(folder / "with", project);
    const nlohmann::json manifest =
        readOutsideJson(folder / "with" / "project.json", "project.json");
    EXPECT_EQ(manifest.at("practice").at("file"), "practice.json");
    const StudioProject back = readStudioProject(folder / "with");
    ASSERT_EQ(back.practice.size(), 2u);
    EXPECT_EQ(back.practice[0].attempts.size(), 2u);

    // Without practice, project.json is as it was before practice was kept, and reads.
    writeStudioProject(folder / "without", StudioProject{});
    EXPECT_FALSE(
        readOutsideJson(folder / "without" / "project.json", "project.json").contains("practice"));
    EXPECT_TRUE(readStudioProject(folder / "without").practice.empty());

    // A practice file that is not one is named.
    writeFileAtomically(folder / "with" / "practice.json", std::string("[]"));
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { readStudioProject(folder / "with"); }),
                         "practice.json"));
}
