// SPDX-License-Identifier: Apache-2.0
// Prints the rows of docs/configuration.md's settings table, one Markdown row per setting of
// engine/core/settings_table.h. Run by cmake/GenerateDocs.cmake (the calligraphy_update_docs
// target writes them into the manual; docs_generated_test checks the manual holds them).

#include <iostream>

#include "core/settings_table.h"

int main() {
    std::cout << calligraphy::settings::markdownRows();
    return std::cout ? 0 : 1;
}
