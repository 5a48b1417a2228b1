// SPDX-License-Identifier: Apache-2.0
// Walks core/settings_table.h and checks that every batch command taking a row's flag accepts
// exactly the row's range, as the run configuration does (tests/pipeline/settings_table_test):
// a value outside it exits 2 naming the flag and the range, a value at either end passes the
// command line (and the command then fails further on, on the missing models or dataset this
// test gives it on purpose, so no work is done).

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "core/settings_table.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::freshFolder;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;

namespace {

const std::string kMissing = "/nonexistent/settings-bounds-test";

// A command line that gets past its options and then stops on `kMissing`.
std::string commandLine(std::string_view command, const std::filesystem::path& out) {
    if (command == "learn") {
        return "--batch learn --models " + kMissing + " --class heng --out " + quoted(out);
    }
    return "--batch " + std::string(command) + " --out " + quoted(out) + " --dataset " + kMissing +
           ".csds";
}

std::string text(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

class Commands {
  public:
    Commands(const Setting& setting, std::string_view command)
        : setting_(setting), command_(command), out_(freshFolder("settings-bounds")) {}

    void expectAccepted(const std::string& value) const {
        const auto result = run(value);
        EXPECT_EQ(result.status, 2) << what(value) << result.err;
        // Stopped on the missing input, or (Np = 100000) by the memory check, which the run
        // configuration's learning passes through too.
        EXPECT_TRUE(contains(result.err, kMissing) || contains(result.err, "needs about"))
            << what(value) << result.err;
        EXPECT_FALSE(contains(result.err, std::string(setting_.flag) + " must"))
            << what(value) << result.err;
    }
    void expectRefused(const std::string& value, const std::string& range) const {
        const auto result = run(value);
        EXPECT_EQ(result.status, 2) << what(value) << result.err;
        EXPECT_TRUE(contains(result.err, std::string(setting_.flag) + " must"))
            << what(value) << result.err;
        EXPECT_TRUE(contains(result.err, range)) << what(value) << result.err;
    }

  private:
    calligraphy::testing::ProcessResult run(const std::string& value) const {
        return runStudio(commandLine(command_, out_) + " " + std::string(setting_.flag) + " " +
                         value);
    }
    std::string what(const std::string& value) const {
        return std::string(command_) + " " + std::string(setting_.flag) + " " + value + ": ";
    }

    const Setting& setting_;
    std::string_view command_;
    std::filesystem::path out_;
};

}  // namespace

TEST(SettingsBounds, EveryCommandLineFlagTakesExactlyItsRowsRange) {
    int checked = 0;
    for (const Setting* s : settings::allSettings()) {
        for (const std::string_view command : {"learn", "train-evaluator", "train-classifier"}) {
            if (!s->takenBy(command)) {
                continue;
            }
            SCOPED_TRACE(std::string(s->key) + " on " + std::string(command));
            ++checked;
            const Commands commands(*s, command);
            switch (s->type) {
                case SettingType::Integer: {
                    const std::string range = std::to_string(s->integerMinimum) + ", " +
                                              std::to_string(s->integerMaximum);
                    commands.expectAccepted(std::to_string(s->integerMinimum));
                    commands.expectAccepted(std::to_string(s->integerMaximum));
                    commands.expectRefused(std::to_string(s->integerMinimum - 1), range);
                    commands.expectRefused(std::to_string(s->integerMaximum + 1), range);
                    break;
                }
                case SettingType::Number:
                    if (s->minimumExcluded) {
                        commands.expectRefused(text(s->numberMinimum), s->rangeText());
                    } else {
                        commands.expectAccepted(text(s->numberMinimum));
                    }
                    commands.expectAccepted(text(s->numberMaximum));
                    commands.expectRefused(text(s->numberMinimum - 0.01), s->rangeText());
                    commands.expectRefused(text(s->numberMaximum + 0.01), s->rangeText());
                    break;
                case SettingType::Choice:
                    for (const std::string& choice : s->choiceList()) {
                        commands.expectAccepted(choice);
                    }
                    commands.expectRefused("bogus", s->rangeText());
                    break;
                case SettingType::Boolean:
                    ADD_FAILURE() << "no command takes a boolean setting's flag yet";
                    break;
            }
        }
    }
    EXPECT_GE(checked, 17);  // every row with a flag, seed on three commands
}
