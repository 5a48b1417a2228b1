// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to engine/render: the GLSL 330 core sources of the scene's three programs.

namespace calligraphy::render {

/// The lit scene: hemisphere ambient, a key light with a soft (PCF) shadow, a fill light,
/// Blinn–Phong highlights; the paper (ink texture, practice grid, fibres), the table (wood
/// grain, contact darkening round the base) and the hairs (dry → inked) as special surfaces.
extern const char* const kSceneVertexShader;
extern const char* const kSceneFragmentShader;

/// Depth only, from the key light.
extern const char* const kShadowVertexShader;
extern const char* const kShadowFragmentShader;

/// The backdrop: a full-screen triangle with a soft vertical gradient and vignette.
extern const char* const kBackdropVertexShader;
extern const char* const kBackdropFragmentShader;

}  // namespace calligraphy::render
