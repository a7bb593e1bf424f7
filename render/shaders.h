#pragma once
// GLSL 3.30 core sources: the lit scene (Blinn-Phong per vertex, one key light and a weak fill,
// lighting.h) and the flat or font-textured 2D overlay.

namespace slidelab::render::shaders {

// Blinn-Phong evaluated at the vertices and interpolated (Gouraud). The scene is flat faces under
// directional lights, whose diffuse term is constant over a face, and smooth rods and rims finely
// enough divided; lighting per fragment looked the same and cost about a quarter of a 4x
// multisampled frame on llvmpipe.
inline constexpr const char* kSceneVertex = R"(#version 330 core
in vec3 position;
in vec3 normal;
in vec3 color;
uniform mat4 view_projection;
uniform vec3 eye;
uniform vec3 key_direction;   // unit, towards the key light (lighting.h)
uniform vec3 fill_direction;
uniform vec4 light_weights;   // ambient, key, fill, specular
uniform float shininess;
out vec3 lit_color;
void main() {
  vec3 n = normalize(normal);
  vec3 v = normalize(eye - position);
  vec3 h = normalize(key_direction + v);
  float diffuse = max(dot(n, key_direction), 0.0);
  float fill = max(dot(n, fill_direction), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), shininess) : 0.0;
  lit_color = min(color * (light_weights.x + light_weights.y * diffuse + light_weights.z * fill) +
                  vec3(light_weights.w * specular), vec3(1.0));
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

inline constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 lit_color;
out vec4 frag_color;
void main() { frag_color = vec4(lit_color, 1.0); }
)";

inline constexpr const char* kOverlayVertex = R"(#version 330 core
in vec2 pixel;
in vec2 uv;
in vec4 color;
uniform vec2 viewport_size;
out vec2 atlas_uv;
out vec4 tint;
void main() {
  atlas_uv = uv;
  tint = color;
  gl_Position = vec4(pixel.x / viewport_size.x * 2.0 - 1.0, 1.0 - pixel.y / viewport_size.y * 2.0, 0.0, 1.0);
}
)";

inline constexpr const char* kOverlayFragment = R"(#version 330 core
in vec2 atlas_uv;
in vec4 tint;
uniform sampler2D font;
out vec4 frag_color;
void main() {
  float coverage = atlas_uv.x >= 0.0 ? texture(font, atlas_uv).r
                 : atlas_uv.x > -1.5 ? 1.0
                 : clamp(-atlas_uv.x - 1.5 - abs(atlas_uv.y), 0.0, 1.0);  // a line: half width + 0.5 - distance
  frag_color = vec4(tint.rgb, tint.a * coverage);
}
)";

}  // namespace slidelab::render::shaders
