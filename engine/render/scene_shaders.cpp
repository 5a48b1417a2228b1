// SPDX-License-Identifier: Apache-2.0
#include "render/scene_shaders.h"

namespace calligraphy::render {

const char* const kSceneVertexShader = R"glsl(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uViewProjection;
uniform mat4 uLightViewProjection;
out vec3 vWorld;
out vec3 vNormal;
out vec3 vLocal;
out vec4 vLight;
void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vLocal = aPosition;
    vLight = uLightViewProjection * world;
    gl_Position = uViewProjection * world;
}
)glsl";

const char* const kSceneFragmentShader = R"glsl(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in vec3 vLocal;
in vec4 vLight;
out vec4 fragColor;

uniform vec3 uColor;
uniform vec3 uSecondColor;
uniform float uSpecular;
uniform float uShininess;
uniform int uSurface;          // 0 plain, 1 paper, 2 table, 3 hairs

uniform vec3 uEye;
uniform vec3 uKeyDirection;    // towards the light, unit
uniform vec3 uKeyColor;
uniform vec3 uFillDirection;
uniform vec3 uFillColor;
uniform vec3 uSkyColor;
uniform vec3 uGroundColor;

uniform sampler2DShadow uShadowMap;
uniform float uShadowTexel;    // 1 / shadow map size

uniform sampler2D uInk;        // coverage, row 0 = the board's far edge
uniform mat4 uBoardFromWorld;  // robot frame -> board frame (mm)
uniform vec2 uBoardSize;       // mm
uniform vec4 uGridBox;         // stroke box x, y, size (mm), and 1 to draw the grid
uniform vec2 uHairInk;         // hairs: local z where the ink starts, where it is full
uniform vec3 uBaseCentre;      // robot base on the table (contact darkening)
uniform float uBaseRadius;

const vec2 kPoisson[12] = vec2[](
    vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457), vec2(-0.203, 0.621),
    vec2(0.962, -0.195), vec2(0.473, -0.480), vec2(0.519, 0.767), vec2(0.185, -0.893),
    vec2(0.507, 0.064), vec2(0.896, 0.412), vec2(-0.322, -0.933), vec2(-0.792, -0.598));

float hash(vec2 p) {
    p = fract(p * vec2(123.34, 456.21));
    p += dot(p, p + 45.32);
    return fract(p.x * p.y);
}

float valueNoise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = fract(p);
    f = f * f * (3.0 - 2.0 * f);
    return mix(mix(hash(i), hash(i + vec2(1, 0)), f.x),
               mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), f.x), f.y);
}

float shadowFactor(vec3 n) {
    vec3 p = vLight.xyz / vLight.w * 0.5 + 0.5;
    if (p.z >= 1.0 || p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 1.0) {
        return 1.0;
    }
    float slope = 1.0 - clamp(dot(n, uKeyDirection), 0.0, 1.0);
    float bias = 0.0006 + 0.0020 * slope;
    float sum = 0.0;
    for (int i = 0; i < 12; ++i) {
        sum += texture(uShadowMap, vec3(p.xy + kPoisson[i] * uShadowTexel * 2.2, p.z - bias));
    }
    return sum / 12.0;
}

// Anti-aliased line of half-width w (mm) at distance d (mm).
float line(float d, float w) {
    float aa = max(fwidth(d), 1e-4);
    return 1.0 - smoothstep(w - aa, w + aa, abs(d));
}

// The 米字格 practice grid: a solid border, dashed centre lines and diagonals.
float gridCoverage(vec2 q) {
    vec2 box = uGridBox.xy;
    float size = uGridBox.z;
    vec2 s = (q - box) / size;  // 0..1 inside the box
    float margin = 0.6 / size;
    if (uGridBox.w < 0.5 || any(lessThan(s, vec2(-margin))) ||
        any(greaterThan(s, vec2(1.0 + margin)))) {
        return 0.0;
    }
    vec2 d = q - box;
    float border = max(max(line(d.x, 0.35), line(d.x - size, 0.35)),
                       max(line(d.y, 0.35), line(d.y - size, 0.35)));
    float dashX = step(0.45, fract(d.x / 2.5));
    float dashY = step(0.45, fract(d.y / 2.5));
    float centre = max(line(d.x - 0.5 * size, 0.18) * dashY, line(d.y - 0.5 * size, 0.18) * dashX);
    float diagonal = max(line((d.x - d.y) * 0.70711, 0.16), line((d.x + d.y - size) * 0.70711, 0.16));
    diagonal *= step(0.45, fract(d.x / 1.8));
    return max(border, 0.8 * max(centre, diagonal));
}

void main() {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) {
        n = -n;
    }
    vec3 view = normalize(uEye - vWorld);
    vec3 albedo = uColor;
    float specular = uSpecular;
    float shininess = uShininess;
    float occlusion = 1.0;

    if (uSurface == 1) {
        vec2 q = (uBoardFromWorld * vec4(vWorld, 1.0)).xy;
        vec2 uv = q / uBoardSize;
        // Rice paper: faint fibres.
        float fibre = valueNoise(q * 1.7) * 0.6 + valueNoise(q * 6.0) * 0.4;
        albedo *= 0.965 + 0.05 * fibre;
        float top = smoothstep(0.5, 0.9, n.z);
        // The paper lies on a pale wooden board: its edges show the wood.
        albedo = mix(vec3(0.50, 0.36, 0.22), albedo, top);
        vec3 grid = vec3(0.62, 0.10, 0.06);
        albedo = mix(albedo, grid, 0.55 * top * gridCoverage(q));
        // Seen at a slant the isotropic mip level blurs the stroke into grey: sample a finer
        // level (bias −0.75) and firm the coverage up, so the ink stays deep black.
        float coverage = texture(uInk, vec2(uv.x, 1.0 - uv.y), -0.75).r;
        float ink = top * smoothstep(0.04, 0.70, coverage);
        albedo = mix(albedo, vec3(0.0035, 0.0035, 0.0040), ink);
        // Fresh ink has a faint wet sheen.
        specular = mix(specular, 0.12, ink);
        shininess = mix(shininess, 40.0, ink);
    } else if (uSurface == 2) {
        vec2 p = vWorld.xy;
        float grain = valueNoise(vec2(p.x * 0.004, p.y * 0.11) + 3.0 * valueNoise(p * 0.006));
        float rings = 0.5 + 0.5 * sin(p.y * 0.16 + 7.0 * grain);
        albedo *= 0.80 + 0.16 * rings + 0.08 * valueNoise(p * vec2(0.02, 0.5));
        float r = length(vWorld.xy - uBaseCentre.xy);
        occlusion = mix(0.45, 1.0, smoothstep(uBaseRadius * 0.98, uBaseRadius * 1.7, r));
    } else if (uSurface == 3) {
        float t = smoothstep(uHairInk.x, uHairInk.y, vLocal.z);
        albedo = mix(uColor, uSecondColor, t);
        specular = mix(specular, 0.55, t);
        shininess = mix(shininess, 70.0, t);
    }

    float hemisphere = 0.5 + 0.5 * n.z;
    vec3 ambient = mix(uGroundColor, uSkyColor, hemisphere) * occlusion;
    float key = max(dot(n, uKeyDirection), 0.0);
    float shadow = key > 0.0 ? shadowFactor(n) : 0.0;
    float fill = max(dot(n, uFillDirection), 0.0);
    vec3 halfway = normalize(uKeyDirection + view);
    float highlight = pow(max(dot(n, halfway), 0.0), shininess) * specular * key * shadow;
    // A little rim light separates the arm from the backdrop.
    float rim = pow(1.0 - max(dot(n, view), 0.0), 3.0) * (uSurface == 1 ? 0.0 : 0.12);
    vec3 color = albedo * (ambient + uKeyColor * key * shadow * mix(1.0, occlusion, 0.5) +
                           uFillColor * fill) +
                 uKeyColor * highlight + rim * uSkyColor * occlusion;
    // Gentle highlight roll-off, then the display's gamma.
    color = color / (1.0 + 0.12 * color);
    fragColor = vec4(pow(clamp(color, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
)glsl";

const char* const kShadowVertexShader = R"glsl(#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uModel;
uniform mat4 uLightViewProjection;
void main() {
    gl_Position = uLightViewProjection * uModel * vec4(aPosition, 1.0);
}
)glsl";

const char* const kShadowFragmentShader = R"glsl(#version 330 core
void main() {
}
)glsl";

const char* const kBackdropVertexShader = R"glsl(#version 330 core
out vec2 vScreen;
void main() {
    vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
    vScreen = corner;
    gl_Position = vec4(corner * 2.0 - 1.0, 1.0, 1.0);
}
)glsl";

const char* const kBackdropFragmentShader = R"glsl(#version 330 core
in vec2 vScreen;
out vec4 fragColor;
uniform vec3 uTop;
uniform vec3 uBottom;
void main() {
    vec3 color = mix(uBottom, uTop, smoothstep(0.0, 1.0, vScreen.y));
    vec2 c = vScreen - 0.5;
    color *= 1.0 - 0.25 * dot(c, c);
    fragColor = vec4(color, 1.0);
}
)glsl";

}  // namespace calligraphy::render
