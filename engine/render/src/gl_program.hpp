#pragma once
// Shader programs from GLSL source, and the camera's matrices as uniforms: shared by the
// head's and the character meshes' renderers. Needs a current GL 3.3 context.
#include <glm/vec3.hpp>

#include "articula/render/camera.hpp"

namespace articula::render {

// Compiles and links a vertex and a fragment shader; throws std::runtime_error with the
// driver's log when either fails.
unsigned linkProgram(const char* vertexSource, const char* fragmentSource);
// The start of every renderer's draw: clears colour and depth to `background` when asked,
// and turns the depth test on (less or equal: lines drawn over their surface pass).
void beginDraw(bool clear, const glm::vec3& background);
// Makes `program` current and sets its uView and uProj from the camera.
void setCameraUniforms(unsigned program, const Camera& camera, float aspect);

}  // namespace articula::render
