// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "render/gl_functions.h"
#include "render/headless_context.h"
#include "support/test_files.h"

using namespace calligraphy;
using namespace calligraphy::render;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

TEST(GlFunctions, LoadsEveryEntryPointFromOsmesa) {
    const GlFunctions gl = loadGlFunctions(HeadlessContext::procAddress);
    EXPECT_NE(gl.CreateShader, nullptr);
    EXPECT_NE(gl.BlitFramebuffer, nullptr);
    EXPECT_NE(gl.ReadPixels, nullptr);
}

TEST(GlFunctions, NamesEveryMissingEntryPoint) {
    const std::set<std::string> withheld{"glBlitFramebuffer", "glGenVertexArrays"};
    std::set<std::string> asked;
    const std::string message = errorMessage<GlError>([&] {
        loadGlFunctions([&](const char* name) -> void* {
            asked.insert(name);
            return withheld.count(name) ? nullptr : HeadlessContext::procAddress(name);
        });
    });
    EXPECT_TRUE(contains(message, "glBlitFramebuffer")) << message;
    EXPECT_TRUE(contains(message, "glGenVertexArrays")) << message;
    EXPECT_TRUE(contains(message, "OpenGL 3.3 core")) << message;
    EXPECT_FALSE(contains(message, "glCreateShader")) << message;
    // Every name asked for is a real GL entry point with its prefix.
    for (const std::string& name : asked) {
        EXPECT_EQ(name.rfind("gl", 0), 0u) << name;
    }
    EXPECT_GT(asked.size(), 60u);
}

TEST(GlFunctions, RefusesAnEmptyLoader) {
    EXPECT_TRUE(contains(errorMessage<GlError>([] { loadGlFunctions(GlProcLoader{}); }),
                         "no function loader"));
}

TEST(GlFunctions, ALoaderThatGivesNothingFailsOnEveryName) {
    const std::string message = errorMessage<GlError>(
        [] { loadGlFunctions([](const char*) -> void* { return nullptr; }); });
    EXPECT_TRUE(contains(message, "glGetString")) << message;
    EXPECT_TRUE(contains(message, "glReadPixels")) << message;
}
