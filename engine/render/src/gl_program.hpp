#pragma once
// Shader programs from GLSL source, and the camera's matrices as uniforms: shared by the
// head's and the character meshes' renderers. Needs a current GL 3.3 context.
#include "articula/render/camera.hpp"

namespace articula::render {

// Compiles and links a vertex and a fragment shader; throws std::runtime_error with the
// driver's log when either fails.
unsigned linkProgram(const char* vertexSource, const char* fragmentSource);
// Makes `program` current and sets its uView and uProj from the camera.
void setCameraUniforms(unsigned program, const Camera& camera, float aspect);

}  // namespace articula::render
