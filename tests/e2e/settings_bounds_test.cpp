// SPDX-License-Identifier: Apache-2.0
// Walks core/settings_table.h and checks that every batch command taking a row's flag accepts
// exactly the row's range, as the run configuration does (tests/pipeline/settings_table_test):
// a value outside it exits 2 naming the flag and the range, a value at either end passes the
// command line (and the command then fails further on, on the missing models or dataset this
// test gives it on purpose, so no work is done). Each refusal is its own process (a command
// stops at the first bad value); the accepted ends of all of a command's flags share one (each
// start of the studio costs half a second under the sanitizers, and a flag wrongly refused is
// still named).

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

// A command's flags, each at one value: accepted, or refused naming the flag and `range`.
class Commands {
  public:
    explicit Commands(std::string_view command)
        : command_(command), out_(freshFolder("settings-bounds")) {}

    // Every (flag, value) of `values` at once: the command gets past all of them.
    void expectAccepted(const std::vector<std::pair<const Setting*, std::string>>& values) const {
        std::string line;
        for (const auto& [setting, value] : values) {
            line += " " + std::string(setting->flag) + " " + value;
        }
        const auto result = run(line);
        EXPECT_EQ(result.status, 2) << what(line) << result.err;
        // Stopped on the missing input, or (Np = 100000) by the memory check, which the run
        // configuration's learning passes through too.
        EXPECT_TRUE(contains(result.err, kMissing) || contains(result.err, "needs about"))
            << what(line) << result.err;
        for (const auto& [setting, value] : values) {
            EXPECT_FALSE(contains(result.err, std::string(setting->flag) + " must"))
                << what(line) << result.err;
        }
    }
    void expectRefused(const Setting& setting, const std::string& value,
                       const std::string& range) const {
        const std::string line = " " + std::string(setting.flag) + " " + value;
        const auto result = run(line);
        EXPECT_EQ(result.status, 2) << what(line) << result.err;
        EXPECT_TRUE(contains(result.err, std::string(setting.flag) + " must"))
            << what(line) << result.err;
        EXPECT_TRUE(contains(result.err, range)) << what(line) << result.err;
    }

  private:
    calligraphy::testing::ProcessResult run(const std::string& flags) const {
        return runStudio(commandLine(command_, out_) + flags);
    }
    std::string what(const std::string& flags) const {
        return std::string(command_) + flags + ": ";
    }

    std::string_view command_;
    std::filesystem::path out_;
};

// The accepted value of `s` at its low end (end 0) or its high end (end 1): an Integer or Number
// row's bound (the default where the low bound itself is excluded), a Choice row's first or
// last choice. Empty for a row that has no such value.
std::string acceptedEnd(const Setting& s, int end) {
    switch (s.type) {
        case SettingType::Integer:
            return std::to_string(end == 0 ? s.integerMinimum : s.integerMaximum);
        case SettingType::Number:
            return text(end == 1            ? s.numberMaximum
                        : s.minimumExcluded ? s.numberDefault
                                            : s.numberMinimum);
        case SettingType::Choice:
            return end == 0 ? s.choiceList().front() : s.choiceList().back();
        case SettingType::Boolean:
            break;
    }
    return "";
}

}  // namespace

TEST(SettingsBounds, EveryCommandLineFlagTakesExactlyItsRowsRange) {
    int checked = 0;
    for (const std::string_view command : {"learn", "train-evaluator", "train-classifier"}) {
        SCOPED_TRACE(std::string(command));
        const Commands commands(command);
        std::vector<const Setting*> taken;
        for (const Setting* s : settings::allSettings()) {
            if (s->takenBy(command)) {
                taken.push_back(s);
            }
        }
        for (const int end : {0, 1}) {
            std::vector<std::pair<const Setting*, std::string>> values;
            for (const Setting* s : taken) {
                values.emplace_back(s, acceptedEnd(*s, end));
            }
            commands.expectAccepted(values);
        }
        for (const Setting* s : taken) {
            SCOPED_TRACE(std::string(s->key));
            ++checked;
            switch (s->type) {
                case SettingType::Integer: {
                    const std::string range = std::to_string(s->integerMinimum) + ", " +
                                              std::to_string(s->integerMaximum);
                    commands.expectRefused(*s, std::to_string(s->integerMinimum - 1), range);
                    commands.expectRefused(*s, std::to_string(s->integerMaximum + 1), range);
                    break;
                }
                case SettingType::Number:
                    if (s->minimumExcluded) {
                        commands.expectRefused(*s, text(s->numberMinimum), s->rangeText());
                    }
                    commands.expectRefused(*s, text(s->numberMinimum - 0.01), s->rangeText());
                    commands.expectRefused(*s, text(s->numberMaximum + 0.01), s->rangeText());
                    break;
                case SettingType::Choice:
                    // Two choices each: the accepted ends above are all of them.
                    EXPECT_EQ(s->choiceList().size(), 2u);
                    commands.expectRefused(*s, "bogus", s->rangeText());
                    break;
                case SettingType::Boolean:
                    ADD_FAILURE() << "no command takes a boolean setting's flag yet";
                    break;
            }
        }
    }
    EXPECT_GE(checked, 17);  // every row with a flag, seed on three commands
}
