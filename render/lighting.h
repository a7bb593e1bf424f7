#pragma once
// The scene's lights, shared by the fragment shader (as uniforms) and the CPU: a key light, a weak
// fill and an ambient term (Blinn-Phong; the specular term is in the shader).

#include <array>
#include <cmath>

namespace slidelab::render {

struct Lighting {
  // Unit vectors towards the lights, world frame (x along the motion, y across, z up).
  static constexpr std::array<float, 3> kKeyDirection{-0.3495f, -0.5493f, 0.7590f};
  static constexpr std::array<float, 3> kFillDirection{0.7171f, 0.5976f, 0.3586f};
  static constexpr float kAmbient = 0.32f, kKey = 0.62f, kFill = 0.18f, kSpecular = 0.22f, kShininess = 48.0f;

  // The diffuse colour of a surface of `color` facing `normal` (unit); what the shader gives it
  // away from a highlight. The level ground is drawn by clearing to LitColor(ground, up).
  static std::array<float, 3> LitColor(const std::array<float, 3>& color, const std::array<float, 3>& normal) {
    const auto dot = [&](const std::array<float, 3>& d) {
      return std::fmax(0.0f, d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2]);
    };
    const float light = kAmbient + kKey * dot(kKeyDirection) + kFill * dot(kFillDirection);
    return {std::fmin(1.0f, color[0] * light), std::fmin(1.0f, color[1] * light), std::fmin(1.0f, color[2] * light)};
  }
};

}  // namespace slidelab::render
