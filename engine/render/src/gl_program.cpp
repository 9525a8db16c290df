#include "gl_program.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <string>

#include "articula/render/gl.hpp"

namespace articula::render {
namespace {

unsigned compile(unsigned type, const char* source) {
    const unsigned s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    int ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        throw std::runtime_error(std::string("shader compilation failed: ") + log);
    }
    return s;
}

}  // namespace

unsigned linkProgram(const char* vs, const char* fs) {
    const unsigned v = compile(GL_VERTEX_SHADER, vs);
    unsigned f = 0;
    try {
        f = compile(GL_FRAGMENT_SHADER, fs);
    } catch (...) {
        glDeleteShader(v);
        throw;
    }
    const unsigned p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    int ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048];
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        throw std::runtime_error(std::string("shader link failed: ") + log);
    }
    return p;
}

void beginDraw(bool clear, const glm::vec3& background) {
    if (clear) {
        glClearColor(background.r, background.g, background.b, 1.0f);
        // The stencil too (unused): llvmpipe clears a whole depth-stencil buffer with a fill,
        // its depth alone by a read-modify-write of every pixel (~0.2 ms more at 640x480).
        glClearStencil(0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
}

void setCameraUniforms(unsigned program, const Camera& camera, float aspect) {
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "uView"), 1, GL_FALSE,
                       glm::value_ptr(camera.view()));
    glUniformMatrix4fv(glGetUniformLocation(program, "uProj"), 1, GL_FALSE,
                       glm::value_ptr(camera.projection(aspect)));
}

}  // namespace articula::render
